// Writes the generated robustness inputs into the folder given as argv[1] (too big, or too regular,
// to commit): a 100 000-level node chain with a skinned, animated triangle at its end, and a file
// whose nodes x morph targets would be out of proportion to its size.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

using nlohmann::json;

constexpr int kChainDepth = 100000;

std::string data_uri(const std::vector<uint8_t>& bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out = "data:application/octet-stream;base64,";
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const uint32_t n = uint32_t(bytes[i]) << 16 | (i + 1 < bytes.size() ? uint32_t(bytes[i + 1]) << 8 : 0) |
                       (i + 2 < bytes.size() ? bytes[i + 2] : 0);
    out += kAlphabet[n >> 18 & 63];
    out += kAlphabet[n >> 12 & 63];
    out += i + 1 < bytes.size() ? kAlphabet[n >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[n & 63] : '=';
  }
  return out;
}

template <typename T>
void append(std::vector<uint8_t>& bin, const std::vector<T>& values) {
  const size_t at = bin.size();
  bin.resize(at + values.size() * sizeof(T));
  std::memcpy(bin.data() + at, values.data(), values.size() * sizeof(T));
}

// Node 0 holds the mesh and skin; nodes 1..kChainDepth form one chain (each the only child of the one
// before), each 1/kChainDepth up +Y, so the last node, the skin's only joint, sits at y = 1 at rest.
// Animation 0 turns node 1 by 90 degrees about +Z over one second: every world matrix depends on it.
json deep_chain() {
  std::vector<uint8_t> bin;
  append(bin, std::vector<float>{0, 0, 0, 0.1f, 0, 0, 0, 0.1f, 0});             // 0: positions, 36 bytes
  append(bin, std::vector<uint8_t>{0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});        // 36: joints, 12 bytes
  append(bin, std::vector<float>{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0});          // 48: weights, 48 bytes
  append(bin, std::vector<float>{0, 1});                                        // 96: times, 8 bytes
  append(bin, std::vector<float>{0, 0, 0, 1, 0, 0, 0.70710678f, 0.70710678f});  // 104: rotations, 32
  auto view = [](int offset, int length) {
    return json{{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}};
  };
  auto accessor = [](int view, int type, int count, const char* shape) {
    return json{{"bufferView", view}, {"componentType", type}, {"count", count}, {"type", shape}};
  };
  json doc;
  doc["asset"] = {{"version", "2.0"}};
  doc["buffers"] = json::array({{{"byteLength", bin.size()}, {"uri", data_uri(bin)}}});
  doc["bufferViews"] = json::array({view(0, 36), view(36, 12), view(48, 48), view(96, 8), view(104, 32)});
  doc["accessors"] =
      json::array({accessor(0, 5126, 3, "VEC3"), accessor(1, 5121, 3, "VEC4"), accessor(2, 5126, 3, "VEC4"),
                   accessor(3, 5126, 2, "SCALAR"), accessor(4, 5126, 2, "VEC4")});
  doc["meshes"] = json::array(
      {{{"primitives",
         json::array({{{"attributes", {{"POSITION", 0}, {"JOINTS_0", 1}, {"WEIGHTS_0", 2}}}}})}}});
  doc["skins"] = json::array({{{"joints", {kChainDepth}}}});
  json nodes = json::array({{{"mesh", 0}, {"skin", 0}}});
  for (int n = 1; n <= kChainDepth; ++n) {
    json node = {{"translation", {0.0, n == 1 ? 0.0 : 1.0 / kChainDepth, 0.0}}};
    if (n < kChainDepth) node["children"] = {n + 1};
    nodes.push_back(std::move(node));
  }
  // Node 1 sits at the origin, so the chain above it spans (kChainDepth - 1) steps: make the last
  // node land exactly on y = 1 by giving node 2 the remaining step.
  nodes[2]["translation"] = {0.0, 2.0 / kChainDepth, 0.0};
  doc["nodes"] = std::move(nodes);
  doc["scenes"] = json::array({{{"nodes", {0, 1}}}});
  doc["scene"] = 0;
  doc["animations"] = json::array(
      {{{"name", "turn"},
        {"samplers", json::array({{{"input", 3}, {"output", 4}}})},
        {"channels", json::array({{{"sampler", 0}, {"target", {{"node", 1}, {"path", "rotation"}}}}})}}});
  return doc;
}

// One mesh with kWide morph targets instanced by kWide nodes: 130 kB of JSON whose pose would hold
// kWide x kWide morph weights (100 MB). The loader must refuse it, not the evaluator allocate it.
constexpr int kWide = 5000;

json wide_morph() {
  json doc;
  doc["asset"] = {{"version", "2.0"}};
  const std::vector<uint8_t> bin(12, 0);
  doc["buffers"] = json::array({{{"byteLength", 12}, {"uri", data_uri(bin)}}});
  doc["bufferViews"] = json::array({{{"buffer", 0}, {"byteLength", 12}}});
  doc["accessors"] =
      json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", 1}, {"type", "VEC3"}}});
  json targets = json::array();
  for (int t = 0; t < kWide; ++t) targets.push_back({{"POSITION", 0}});
  doc["meshes"] = json::array(
      {{{"primitives", json::array({{{"attributes", {{"POSITION", 0}}}, {"targets", targets}}})}}});
  json nodes = json::array();
  for (int n = 0; n < kWide; ++n) nodes.push_back({{"mesh", 0}});
  doc["nodes"] = std::move(nodes);
  return doc;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_robustness_cases DIR\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "deep_chain.gltf") << deep_chain().dump();
  std::ofstream(dir / "wide_morph.gltf") << wide_morph().dump();
  return 0;
}

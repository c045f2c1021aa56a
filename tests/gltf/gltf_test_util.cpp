#include "gltf_test_util.hpp"

#include <unistd.h>
#include <fstream>

namespace glskin::gltf::test {

std::string base64(const std::vector<uint8_t>& bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const uint32_t v = uint32_t(bytes[i]) << 16 | uint32_t(bytes[i + 1]) << 8 | bytes[i + 2];
    for (int s = 18; s >= 0; s -= 6) out += kAlphabet[(v >> s) & 63];
  }
  if (i + 1 == bytes.size()) {
    const uint32_t v = uint32_t(bytes[i]) << 16;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const uint32_t v = uint32_t(bytes[i]) << 16 | uint32_t(bytes[i + 1]) << 8;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += "=";
  }
  return out;
}

std::string data_uri(const std::vector<uint8_t>& bytes) {
  return "data:application/octet-stream;base64," + base64(bytes);
}

namespace {
void put_u32(std::vector<uint8_t>& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(uint8_t(v >> (8 * i)));
}
}  // namespace

std::vector<uint8_t> make_glb(const std::string& json_text, const std::vector<uint8_t>* bin) {
  std::string text = json_text;
  while (text.size() % 4 != 0) text += ' ';
  std::vector<uint8_t> binary;
  if (bin) {
    binary = *bin;
    while (binary.size() % 4 != 0) binary.push_back(0);
  }
  std::vector<uint8_t> out;
  const uint32_t total = uint32_t(12 + 8 + text.size() + (bin ? 8 + binary.size() : 0));
  put_u32(out, 0x46546C67);  // "glTF"
  put_u32(out, 2);
  put_u32(out, total);
  put_u32(out, uint32_t(text.size()));
  put_u32(out, 0x4E4F534A);
  out.insert(out.end(), text.begin(), text.end());
  if (bin) {
    put_u32(out, uint32_t(binary.size()));
    put_u32(out, 0x004E4942);
    out.insert(out.end(), binary.begin(), binary.end());
  }
  return out;
}

Loaded load_json(const json& doc, const std::string& base_dir, const LoadOptions& options) {
  const std::string text = doc.dump();
  Loaded loaded;
  loaded.error = load_from_memory("test.gltf", std::vector<uint8_t>(text.begin(), text.end()), base_dir,
                                  loaded.asset, options);
  return loaded;
}

Loaded load_bytes(const std::vector<uint8_t>& bytes, const std::string& name, const std::string& base_dir) {
  Loaded loaded;
  loaded.error = load_from_memory(name, bytes, base_dir, loaded.asset);
  return loaded;
}

std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("glskin_gltf_test_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

void write_file(const std::filesystem::path& path, const std::vector<uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

json empty_document() {
  return json{{"asset", {{"version", "2.0"}}}};
}

json skinned_triangle() {
  Bin bin;
  const size_t pos = bin.add(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});
  const size_t idx = bin.add(std::vector<uint16_t>{0, 1, 2});
  const size_t jnt = bin.add(std::vector<uint8_t>{0, 1, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0});
  const size_t wgt = bin.add(std::vector<float>{0.5f, 0.5f, 0, 0, 1, 0, 0, 0, 0.25f, 0.75f, 0, 0});
  std::vector<float> ibm;
  for (int m = 0; m < 2; ++m)
    for (int i = 0; i < 16; ++i) ibm.push_back(i % 5 == 0 ? 1.0f : (i == 13 ? -float(m) : 0.0f));
  const size_t ibo = bin.add(ibm);
  const size_t tim = bin.add(std::vector<float>{0.0f, 0.5f, 1.0f});
  const size_t tra = bin.add(std::vector<float>{0, 0, 0, 0, 1, 0, 0, 2, 0});
  const size_t rot = bin.add(std::vector<float>{0, 0, 0, 1, 0, 0, 0.70710678f, 0.70710678f, 0, 0, 1, 0});
  bin.pad();
  auto view = [](size_t offset, size_t length) {
    return json{{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}};
  };
  json doc = empty_document();
  doc["buffers"] = json::array({{{"byteLength", bin.bytes.size()}, {"uri", data_uri(bin.bytes)}}});
  doc["bufferViews"] = json::array({view(pos, 36), view(idx, 6), view(jnt, 12), view(wgt, 48), view(ibo, 128),
                                    view(tim, 12), view(tra, 36), view(rot, 48)});
  auto acc = [](int bv, int ct, int count, const char* type) {
    return json{{"bufferView", bv}, {"componentType", ct}, {"count", count}, {"type", type}};
  };
  doc["accessors"] = json::array({acc(0, 5126, 3, "VEC3"), acc(1, 5123, 3, "SCALAR"), acc(2, 5121, 3, "VEC4"),
                                  acc(3, 5126, 3, "VEC4"), acc(4, 5126, 2, "MAT4"), acc(5, 5126, 3, "SCALAR"),
                                  acc(6, 5126, 3, "VEC3"), acc(7, 5126, 3, "VEC4")});
  doc["meshes"] = json::array(
      {{{"primitives", json::array({{{"attributes", {{"POSITION", 0}, {"JOINTS_0", 2}, {"WEIGHTS_0", 3}}},
                                     {"indices", 1}}})}}});
  doc["skins"] = json::array({{{"joints", {1, 2}}, {"inverseBindMatrices", 4}}});
  doc["nodes"] = json::array({{{"mesh", 0}, {"skin", 0}},
                              {{"name", "root"}, {"children", {2}}},
                              {{"name", "tip"}, {"translation", {0, 1, 0}}}});
  doc["scenes"] = json::array({{{"nodes", {0, 1}}}});
  doc["scene"] = 0;
  doc["animations"] = json::array(
      {{{"samplers", json::array({{{"input", 5}, {"output", 6}}, {{"input", 5}, {"output", 7}}})},
        {"channels", json::array({{{"sampler", 0}, {"target", {{"node", 2}, {"path", "translation"}}}},
                                  {{"sampler", 1}, {"target", {{"node", 1}, {"path", "rotation"}}}}})}}});
  return doc;
}

}  // namespace glskin::gltf::test

// Writes fuzz seeds into the folder given as argv[1]: the loader tests' skinned triangle as .gltf
// (data URI) and as .glb (BIN chunk), plus variants that reach code the base file does not (STEP and
// CUBICSPLINE samplers, matrix nodes, sparse accessors, morph targets, a material with a texture).
// The corpus is generated in the build folder, never committed.
#include "gltf_test_util.hpp"

#include <cstdio>
#include <filesystem>
#include <string>

namespace {

using glskin::gltf::test::json;
namespace t = glskin::gltf::test;

// The bytes behind the document's data URI buffer 0 (the test util encodes with standard base64).
std::vector<uint8_t> buffer_bytes(const json& doc) {
  const std::string uri = doc["buffers"][0]["uri"].get<std::string>();
  const std::string payload = uri.substr(uri.find(',') + 1);
  std::vector<uint8_t> out;
  uint32_t acc = 0;
  int bits = 0;
  for (char c : payload) {
    int v = c >= 'A' && c <= 'Z'   ? c - 'A'
            : c >= 'a' && c <= 'z' ? c - 'a' + 26
            : c >= '0' && c <= '9' ? c - '0' + 52
            : c == '+'             ? 62
            : c == '/'             ? 63
                                   : -1;
    if (v < 0) continue;
    acc = acc << 6 | uint32_t(v);
    bits += 6;
    if (bits >= 8) out.push_back(uint8_t(acc >> (bits -= 8)));
  }
  return out;
}

void write(const std::filesystem::path& dir, const std::string& name, const json& doc) {
  t::write_file(dir / (name + ".gltf"), doc.dump());
  json glb = doc;
  const std::vector<uint8_t> bin = buffer_bytes(doc);
  glb["buffers"][0].erase("uri");
  t::write_file(dir / (name + ".glb"), t::make_glb(glb.dump(), &bin));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_make_seeds DIR\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  const json base = t::skinned_triangle();
  write(dir, "skinned_triangle", base);

  json step = base;
  step["animations"][0]["samplers"][0]["interpolation"] = "STEP";
  write(dir, "step", step);

  // CUBICSPLINE stores 3 elements per key (in-tangent, value, out-tangent): 2 keys of the times
  // accessor's view, 6 VEC3 outputs read from the inverse-bind view (any finite floats will do).
  json cubic = base;
  cubic["accessors"].push_back(
      {{"bufferView", 5}, {"componentType", 5126}, {"count", 2}, {"type", "SCALAR"}});
  cubic["accessors"].push_back({{"bufferView", 4}, {"componentType", 5126}, {"count", 6}, {"type", "VEC3"}});
  cubic["animations"][0]["samplers"][0] = {{"input", 8}, {"output", 9}, {"interpolation", "CUBICSPLINE"}};
  write(dir, "cubic", cubic);

  json matrix = base;
  matrix["nodes"][2].erase("translation");
  matrix["nodes"][2]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 1, 0, 1};
  write(dir, "matrix_node", matrix);

  // Sparse: accessor 0's positions with vertex 2 replaced through the index buffer view (u16) and the
  // translation outputs as values.
  json sparse = base;
  sparse["accessors"][0]["sparse"] = {{"count", 1},
                                      {"indices", {{"bufferView", 1}, {"componentType", 5123}}},
                                      {"values", {{"bufferView", 6}}}};
  sparse["meshes"][0]["primitives"][0].erase("indices");
  write(dir, "sparse", sparse);

  json morph = base;
  morph["meshes"][0]["primitives"][0]["targets"] = json::array({{{"POSITION", 0}}});
  morph["meshes"][0]["weights"] = {0.5};
  write(dir, "morph", morph);

  json eight = base;
  eight["meshes"][0]["primitives"][0]["attributes"]["JOINTS_1"] = 2;
  eight["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_1"] = 3;
  write(dir, "eight_influences", eight);

  json material = base;
  material["materials"] = json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
  material["textures"] = json::array({{{"sampler", 0}, {"source", 0}}});
  material["samplers"] = json::array({{{"magFilter", 9728}}});
  material["images"] = json::array({{{"uri", "missing.png"}}});
  material["meshes"][0]["primitives"][0]["material"] = 0;
  write(dir, "material", material);

  t::write_file(dir / "empty.gltf", t::empty_document().dump());
  std::printf("wrote seeds to %s\n", dir.c_str());
  return 0;
}

// Helpers for the glTF loader tests: byte buffers built from typed values, base64 data URIs, GLB
// containers, temp folders, and loading a JSON document straight from memory.
#pragma once

#include "gltf/load.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace glskin::gltf::test {

using nlohmann::json;

// A growing binary buffer; add() appends values (4-byte aligned) and returns their byte offset.
struct Bin {
  std::vector<uint8_t> bytes;

  template <typename T>
  size_t add(const std::vector<T>& values) {
    while (bytes.size() % 4 != 0) bytes.push_back(0);
    const size_t offset = bytes.size();
    bytes.resize(offset + values.size() * sizeof(T));
    if (!values.empty()) std::memcpy(bytes.data() + offset, values.data(), values.size() * sizeof(T));
    return offset;
  }
  void pad() {
    while (bytes.size() % 4 != 0) bytes.push_back(0);
  }
};

std::string base64(const std::vector<uint8_t>& bytes);
std::string data_uri(const std::vector<uint8_t>& bytes);

// A GLB file: header, JSON chunk (space padded), optional BIN chunk (zero padded).
std::vector<uint8_t> make_glb(const std::string& json_text, const std::vector<uint8_t>* bin);

struct Loaded {
  std::string error;
  scene::Asset asset;
};

// load_from_memory("test.gltf", ...) on the JSON text.
Loaded load_json(const json& doc, const std::string& base_dir = "", const LoadOptions& options = {});
Loaded load_bytes(const std::vector<uint8_t>& bytes, const std::string& name = "test.glb",
                  const std::string& base_dir = "");

// A fresh empty folder under the system temp dir, unique to this process and `name`.
std::filesystem::path temp_dir(const std::string& name);
void write_file(const std::filesystem::path& path, const std::vector<uint8_t>& bytes);
void write_file(const std::filesystem::path& path, const std::string& text);

// The smallest complete document: asset.version only.
json empty_document();

// A valid skinned, animated triangle used as the base of the malformed-file tests:
//   buffer 0 (data URI): positions (3 x VEC3 float), indices (u16 x 3), joints (VEC4 u8),
//   weights (VEC4 float), IBMs (2 x MAT4), times (3 floats), translations (3 x VEC3), rotations (3 x VEC4)
//   accessors 0 POSITION, 1 indices, 2 JOINTS_0, 3 WEIGHTS_0, 4 IBM, 5 times, 6 translation out, 7 rotation
//   out nodes 0 (mesh 0, skin 0), 1 root joint with child 2; skin 0 joints [1, 2]; animation 0 with 2
//   channels.
json skinned_triangle();

}  // namespace glskin::gltf::test

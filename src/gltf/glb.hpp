// Binary glTF (glTF 2.0, 4.4 "GLB File Format Specification"): a 12-byte header, a JSON chunk and an
// optional BIN chunk. Every length is checked here, before any other code sees the bytes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace glskin::gltf::detail {

struct GlbParts {
  std::string_view json;
  const uint8_t* bin = nullptr;  // the BIN chunk's payload, or nullptr when there is none
  size_t bin_size = 0;
};

// True when the bytes start with the GLB magic "glTF", or are too short to hold it and either are a
// prefix of it or come from a file named *.glb: those are truncated GLB headers, not invalid JSON.
bool is_glb(const std::vector<uint8_t>& bytes, const std::string& display_name = "");

// Splits a GLB into its chunks; fails (LoadFailure with an empty pointer) on a truncated or
// inconsistent header or chunk. The views point into `bytes`.
GlbParts split_glb(const std::vector<uint8_t>& bytes);

}  // namespace glskin::gltf::detail

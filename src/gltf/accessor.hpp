// Reading accessors (glTF 2.0, 3.6.2) out of validated buffers: strided or packed views, accessors
// without a bufferView (zeros), sparse substitution, and the normalized-integer → float rules of 3.11.
// Byte ranges were checked by validate_document() against buffers whose sizes load_buffers() checked.
#pragma once

#include <tiny_gltf.h>

#include <cstdint>
#include <string>
#include <vector>

namespace glskin::gltf::detail {

struct Document {
  const tinygltf::Model& model;
  const std::vector<std::vector<uint8_t>>& buffers;
};

struct AccessorInfo {
  int component_type = 0;
  int components = 0;  // per element
  bool normalized = false;
  size_t count = 0;
  std::string type;  // "SCALAR", "VEC3", ...
};

AccessorInfo accessor_info(const Document& doc, int accessor);

// count × components floats. Normalized integers map to [0, 1] / [-1, 1] (3.11); other integers
// convert as they are.
std::vector<float> read_floats(const Document& doc, int accessor);

// count × components unsigned integers (indices, joints). Only for integer component types.
std::vector<uint32_t> read_uints(const Document& doc, int accessor);

}  // namespace glskin::gltf::detail

// Accessor element layout (glTF 2.0, 3.6.2 "Accessors"): component sizes, component counts, and the
// byte size of one element including the column padding of small matrix types (3.6.2.4).
#pragma once

#include <cstdint>
#include <string>

namespace glskin::gltf::detail {

constexpr int kByte = 5120, kUnsignedByte = 5121, kShort = 5122, kUnsignedShort = 5123, kUnsignedInt = 5125,
              kFloat = 5126;

inline int component_size(int component_type) {
  switch (component_type) {
    case kByte:
    case kUnsignedByte:
      return 1;
    case kShort:
    case kUnsignedShort:
      return 2;
    case kUnsignedInt:
    case kFloat:
      return 4;
    default:
      return 0;
  }
}

inline const char* component_name(int component_type) {
  switch (component_type) {
    case kByte:
      return "BYTE";
    case kUnsignedByte:
      return "UNSIGNED_BYTE";
    case kShort:
      return "SHORT";
    case kUnsignedShort:
      return "UNSIGNED_SHORT";
    case kUnsignedInt:
      return "UNSIGNED_INT";
    case kFloat:
      return "FLOAT";
    default:
      return "unknown";
  }
}

// Components per element of an accessor `type` string; 0 when unknown.
inline int type_components(const std::string& type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4" || type == "MAT2") return 4;
  if (type == "MAT3") return 9;
  if (type == "MAT4") return 16;
  return 0;
}

// Rows of a matrix type (columns are padded to 4 bytes), or 0 for scalars and vectors.
inline int matrix_rows(const std::string& type) {
  if (type == "MAT2") return 2;
  if (type == "MAT3") return 3;
  if (type == "MAT4") return 4;
  return 0;
}

// Byte offset of component `c` inside an element, and the element's size.
inline uint64_t component_offset(const std::string& type, int component_type, int c) {
  const int size = component_size(component_type);
  const int rows = matrix_rows(type);
  if (rows == 0) return uint64_t(c) * size;
  const int column_bytes = (rows * size + 3) / 4 * 4;
  return uint64_t(c / rows) * column_bytes + uint64_t(c % rows) * size;
}

inline uint64_t element_size(const std::string& type, int component_type) {
  const int rows = matrix_rows(type);
  const int size = component_size(component_type);
  if (rows == 0) return uint64_t(type_components(type)) * size;
  return uint64_t(rows) * ((rows * size + 3) / 4 * 4);
}

}  // namespace glskin::gltf::detail

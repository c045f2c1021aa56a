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
  // Every read_*() charges what it allocates against this budget and fails past it: accessors
  // without a bufferView (zeros) and accessors read by many primitives cost memory no byte of the
  // file pays for, so a 1 kB file could otherwise ask for gigabytes. See decode_budget().
  uint64_t max_decoded_bytes = UINT64_MAX;
  mutable uint64_t decoded_bytes = 0;
};

// The budget for a file of `input_bytes` (the file plus its external buffers): a fixed 64 MiB plus 32
// bytes per input byte, far above any real file's ratio (quantized data expands 4x to floats, and each
// attribute is decoded about twice), far below what a forged count asks for.
uint64_t decode_budget(uint64_t input_bytes);

// Charges `bytes` against doc's budget; fails at `at` when they do not fit.
void charge_decoded(const Document& doc, const std::string& at, uint64_t bytes);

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

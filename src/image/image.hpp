// An RGBA8 image in memory, as glskin writes, reads and compares it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace glskin::image {

// Rows top to bottom, 4 bytes per pixel (R, G, B, A); rgba.size() == width × height × 4.
struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;
};

// True when the dimensions are non-negative and rgba holds exactly width × height × 4 bytes.
bool is_consistent(const Image& img);

// Reverses the row order in place. GL reads pixels back bottom row first; PNG stores top row first.
void flip_rows(Image& img);

}  // namespace glskin::image

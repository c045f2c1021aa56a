// Radiance HDR (.hdr, RGBE) reading through Debian's stb_image, with the checks glskin puts in front of
// every decoder: the file size, the header's image size and the 2:1 shape of an equirectangular map are
// checked before any pixel is decoded, so a hostile file costs bounded memory.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace glskin::image {

struct HdrImage {
  int width = 0;
  int height = 0;
  std::vector<float> rgb;  // linear, row 0 at the top
};

constexpr uintmax_t kMaxHdrFileBytes = 64u << 20;
constexpr int kMaxHdrWidth = 4096;  // x 2048: 100 MB of float RGB at most

// Reads an equirectangular (width = 2 x height) Radiance HDR file. Returns "" or the reason (one line,
// without the path).
std::string read_equirect_hdr(const std::string& path, HdrImage& out);

}  // namespace glskin::image

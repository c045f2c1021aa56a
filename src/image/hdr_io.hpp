// Radiance HDR (.hdr, RGBE) reading, a small reader of its own rather than stb_image's: it can tell a
// truncated or malformed file from a dark one (stb fills missing bytes with zeros), and it checks the file
// size, the header's image size and the 2:1 shape of an equirectangular map before it allocates the
// pixels, so a hostile file costs bounded memory.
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

// Decodes RGBE bytes: header ("#?RADIANCE" or "#?RGBE", FORMAT=32-bit_rle_rgbe), the resolution line
// "-Y H +X W" (rows top to bottom), then flat or run-length encoded scanlines. An RGBE texel (r, g, b, e)
// is (r, g, b) x 2^(e - 136), zero for e = 0 (as stb_image and Greg Ward's reader without the +0.5).
// Returns "" or the reason (one line).
std::string decode_equirect_hdr(const std::vector<uint8_t>& bytes, HdrImage& out);
// Reads the file (at most kMaxHdrFileBytes) and decodes it. Returns "" or the reason, without the path.
std::string read_equirect_hdr(const std::string& path, HdrImage& out);

}  // namespace glskin::image

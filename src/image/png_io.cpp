#include "image/png_io.hpp"

#include "image/atomic_file.hpp"

#include <stb_image.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

namespace glskin::image {

namespace {

void put_u32(std::vector<uint8_t>& out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<uint8_t>(v >> shift));
}

// length, type, data, CRC-32 of type + data (PNG spec 5.3).
void put_chunk(std::vector<uint8_t>& out, const char type[4], const uint8_t* data, size_t size) {
  put_u32(out, static_cast<uint32_t>(size));
  const size_t type_at = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data, data + size);
  put_u32(out, static_cast<uint32_t>(crc32(0L, out.data() + type_at, static_cast<uInt>(size + 4))));
}

}  // namespace

// PNG with zlib rather than stb_image_write: the same pixels in 3 ms instead of 14-21 ms for a 512x512
// frame (measured here), which was most of `glskin render`'s time per frame. Every row uses the Up
// filter (row 0: the row above is zeros, so Up is None) and zlib's run-length strategy: rendered frames
// are large flat areas, where this compresses as well as trying every filter and far faster.
// `rows`: height rows of `stride` bytes, already in PNG's sample order (16-bit samples big-endian).
// Fills `file` with the whole PNG; returns "" or the reason.
static std::string encode_rows(int width, int height, uint8_t bit_depth, uint8_t colour, const uint8_t* rows,
                               size_t stride, std::vector<uint8_t>& file) {
  std::vector<uint8_t> filtered(static_cast<size_t>(height) * (stride + 1));
  for (size_t y = 0; y < static_cast<size_t>(height); ++y) {
    uint8_t* dst = &filtered[y * (stride + 1)];
    const uint8_t* row = rows + y * stride;
    dst[0] = 2;  // Up
    if (y == 0)
      std::copy(row, row + stride, dst + 1);
    else
      for (size_t x = 0; x < stride; ++x) dst[1 + x] = static_cast<uint8_t>(row[x] - row[x - stride]);
  }
  z_stream z{};
  if (deflateInit2(&z, 6, Z_DEFLATED, 15, 8, Z_RLE) != Z_OK) return "zlib failed";
  std::vector<uint8_t> compressed(deflateBound(&z, static_cast<uLong>(filtered.size())));
  z.next_in = filtered.data();
  z.avail_in = static_cast<uInt>(filtered.size());
  z.next_out = compressed.data();
  z.avail_out = static_cast<uInt>(compressed.size());
  const int status = deflate(&z, Z_FINISH);
  compressed.resize(z.total_out);
  deflateEnd(&z);
  if (status != Z_STREAM_END) return "zlib failed";

  file = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<uint8_t> header;
  put_u32(header, static_cast<uint32_t>(width));
  put_u32(header, static_cast<uint32_t>(height));
  header.insert(header.end(), {bit_depth, colour, 0, 0, 0});  // deflate, adaptive filtering, no interlace
  put_chunk(file, "IHDR", header.data(), header.size());
  put_chunk(file, "IDAT", compressed.data(), compressed.size());
  put_chunk(file, "IEND", nullptr, 0);
  return "";
}

// Whole or absent (atomic_file.hpp): a frame interrupted mid-write never appears under its name.
std::string write_encoded_png(const std::string& path, const std::vector<uint8_t>& file) {
  if (std::string e = write_file_atomic(path, file.data(), file.size()); !e.empty())
    return path + ": cannot write PNG:" + e.substr(e.find(": cannot write:") + 15);
  return "";
}

std::string encode_png(const Image& img, std::vector<uint8_t>& file) {
  if (!is_consistent(img)) {
    return std::to_string(img.rgba.size()) + " bytes for a " + std::to_string(img.width) + "x" +
           std::to_string(img.height) + " RGBA image";
  }
  if (img.width == 0 || img.height == 0) return "the image is empty";
  return encode_rows(img.width, img.height, 8, 6, img.rgba.data(), static_cast<size_t>(img.width) * 4, file);
}

std::string write_png(const std::string& path, const Image& img) {
  std::vector<uint8_t> file;
  if (std::string e = encode_png(img, file); !e.empty()) return path + ": cannot write PNG: " + e;
  return write_encoded_png(path, file);
}

std::string write_png_gray16(const std::string& path, int width, int height,
                             const std::vector<uint16_t>& values) {
  if (width <= 0 || height <= 0 || values.size() != static_cast<size_t>(width) * height)
    return path + ": cannot write PNG: " + std::to_string(values.size()) + " values for " +
           std::to_string(width) + "x" + std::to_string(height);
  std::vector<uint8_t> bytes(values.size() * 2);
  for (size_t i = 0; i < values.size(); ++i) {
    bytes[2 * i] = static_cast<uint8_t>(values[i] >> 8);  // PNG samples are big-endian
    bytes[2 * i + 1] = static_cast<uint8_t>(values[i] & 255);
  }
  std::vector<uint8_t> file;
  if (std::string e = encode_rows(width, height, 16, 0, bytes.data(), static_cast<size_t>(width) * 2, file);
      !e.empty())
    return path + ": cannot write PNG: " + e;
  return write_encoded_png(path, file);
}

std::string read_png(const std::string& path, Image& out) {
  int width = 0, height = 0, channels = 0;
  // Asking for 4 channels makes stb expand grey, grey+alpha and RGB to RGBA (alpha 255).
  std::unique_ptr<stbi_uc, void (*)(void*)> pixels(stbi_load(path.c_str(), &width, &height, &channels, 4),
                                                   &stbi_image_free);
  if (!pixels) {
    const char* reason = stbi_failure_reason();
    return path + ": cannot read image: " + (reason ? reason : "unknown stb_image error");
  }
  out.width = width;
  out.height = height;
  out.rgba.assign(pixels.get(), pixels.get() + static_cast<size_t>(width) * static_cast<size_t>(height) * 4);
  return "";
}

}  // namespace glskin::image

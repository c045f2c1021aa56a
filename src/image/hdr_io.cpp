#include "image/hdr_io.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

namespace glskin::image {
namespace {

struct Reader {
  const std::vector<uint8_t>& bytes;
  size_t at = 0;
  bool line(std::string& out) {  // up to '\n', at most 256 bytes
    out.clear();
    while (at < bytes.size() && bytes[at] != '\n') {
      if (out.size() >= 256) return false;
      out.push_back(static_cast<char>(bytes[at++]));
    }
    if (at >= bytes.size()) return false;
    ++at;
    return true;
  }
  bool take(uint8_t* out, size_t n) {
    if (bytes.size() - at < n) return false;
    std::copy(bytes.begin() + static_cast<std::ptrdiff_t>(at),
              bytes.begin() + static_cast<std::ptrdiff_t>(at + n), out);
    at += n;
    return true;
  }
};

std::string size_text(int w, int h) {
  return std::to_string(w) + "x" + std::to_string(h);
}

// One run-length encoded scanline (the "new" RLE: four planes of runs and literals). `rgbe` holds
// width x 4 bytes.
std::string read_rle_scanline(Reader& in, int width, uint8_t* rgbe) {
  for (int channel = 0; channel < 4; ++channel) {
    int x = 0;
    while (x < width) {
      uint8_t count = 0;
      if (!in.take(&count, 1)) return "truncated pixel data";
      if (count > 128) {
        const int run = count - 128;
        uint8_t value = 0;
        if (run > width - x) return "a run passes the end of its scanline";
        if (!in.take(&value, 1)) return "truncated pixel data";
        for (int i = 0; i < run; ++i) rgbe[4 * (x++) + channel] = value;
      } else {
        if (count == 0 || count > width - x) return "a literal passes the end of its scanline";
        for (int i = 0; i < count; ++i)
          if (!in.take(&rgbe[4 * (x++) + channel], 1)) return "truncated pixel data";
      }
    }
  }
  return "";
}

}  // namespace

std::string decode_equirect_hdr(const std::vector<uint8_t>& bytes, HdrImage& out) {
  Reader in{bytes};
  std::string line;
  if (!in.line(line) || (line != "#?RADIANCE" && line != "#?RGBE"))
    return "not a Radiance HDR file (expected a #?RADIANCE or #?RGBE first line)";
  bool format = false;
  while (true) {
    if (!in.line(line)) return "the header does not end (no empty line before the resolution)";
    if (line.empty()) break;
    if (line.rfind("FORMAT=", 0) == 0) {
      if (line != "FORMAT=32-bit_rle_rgbe") return "unsupported " + line + " (expected 32-bit_rle_rgbe)";
      format = true;
    }
  }
  if (!format) return "the header has no FORMAT=32-bit_rle_rgbe line";
  int width = 0, height = 0;
  char tail = 0;
  if (!in.line(line) || std::sscanf(line.c_str(), "-Y %d +X %d%c", &height, &width, &tail) != 2)
    return "unsupported resolution line '" + line.substr(0, 40) + "' (expected -Y H +X W)";
  if (width <= 0 || height <= 0) return "the image size " + size_text(width, height) + " is empty";
  if (width != 2 * height)
    return "the image is " + size_text(width, height) + ": an equirectangular map is twice as wide as high";
  if (width > kMaxHdrWidth)
    return "the image is " + size_text(width, height) + ", larger than the " +
           size_text(kMaxHdrWidth, kMaxHdrWidth / 2) + " glskin reads";
  // Even run-length encoded, a texel takes at least 4 / 128 bytes: a header promising far more texels
  // than the file can hold is refused before the pixels are allocated.
  if (static_cast<uint64_t>(width) * height / 32 > bytes.size())
    return "the file is too short for a " + size_text(width, height) + " image";

  out.width = width;
  out.height = height;
  out.rgb.assign(static_cast<size_t>(width) * height * 3, 0.0f);
  std::vector<uint8_t> rgbe(static_cast<size_t>(width) * 4);
  for (int y = 0; y < height; ++y) {
    uint8_t head[4];
    if (!in.take(head, 4)) return "truncated pixel data (scanline " + std::to_string(y) + ")";
    if (width >= 8 && width < 32768 && head[0] == 2 && head[1] == 2 && (head[2] & 0x80) == 0) {
      if (((head[2] << 8) | head[3]) != width) return "a scanline's length is not the image width";
      if (std::string e = read_rle_scanline(in, width, rgbe.data()); !e.empty())
        return e + " (scanline " + std::to_string(y) + ")";
    } else {
      if (head[0] == 1 && head[1] == 1 && head[2] == 1)
        return "old-style run-length encoding is not supported";
      std::copy(head, head + 4, rgbe.begin());
      if (!in.take(rgbe.data() + 4, rgbe.size() - 4))
        return "truncated pixel data (scanline " + std::to_string(y) + ")";
    }
    float* row = out.rgb.data() + static_cast<size_t>(y) * width * 3;
    for (int x = 0; x < width; ++x) {
      const uint8_t* t = &rgbe[4 * static_cast<size_t>(x)];
      const float scale = t[3] == 0 ? 0.0f : std::ldexp(1.0f, static_cast<int>(t[3]) - 136);
      row[3 * x] = t[0] * scale;
      row[3 * x + 1] = t[1] * scale;
      row[3 * x + 2] = t[2] * scale;
    }
  }
  return "";
}

std::string read_equirect_hdr(const std::string& path, HdrImage& out) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return "no such file";
  const uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return "cannot read the file size";
  if (size > kMaxHdrFileBytes)
    return "the file is " + std::to_string(size >> 20) + " MiB, more than the " +
           std::to_string(kMaxHdrFileBytes >> 20) + " MiB glskin reads";
  std::vector<uint8_t> bytes(static_cast<size_t>(size));
  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file || std::fread(bytes.data(), 1, bytes.size(), file.get()) != bytes.size())
    return "cannot read the file";
  return decode_equirect_hdr(bytes, out);
}

}  // namespace glskin::image

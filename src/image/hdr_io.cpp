#include "image/hdr_io.hpp"

#include <stb_image.h>

#include <cstdio>
#include <filesystem>
#include <memory>

namespace glskin::image {

std::string read_equirect_hdr(const std::string& path, HdrImage& out) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return "no such file";
  const uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return "cannot read the file size";
  if (size > kMaxHdrFileBytes)
    return "the file is " + std::to_string(size >> 20) + " MiB, more than the " +
           std::to_string(kMaxHdrFileBytes >> 20) + " MiB glskin reads";
  std::vector<unsigned char> bytes(static_cast<size_t>(size));
  {
    std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!file || std::fread(bytes.data(), 1, bytes.size(), file.get()) != bytes.size())
      return "cannot read the file";
  }
  const int length = static_cast<int>(bytes.size());
  if (length < 11 || !stbi_is_hdr_from_memory(bytes.data(), length))
    return "not a Radiance HDR file (expected a #?RADIANCE or #?RGBE header)";
  int width = 0, height = 0, channels = 0;
  if (!stbi_info_from_memory(bytes.data(), length, &width, &height, &channels))
    return std::string("unreadable HDR header: ") + (stbi_failure_reason() ? stbi_failure_reason() : "?");
  if (width != 2 * height)
    return "the image is " + std::to_string(width) + "x" + std::to_string(height) +
           ": an equirectangular map is twice as wide as high";
  if (width > kMaxHdrWidth)
    return "the image is " + std::to_string(width) + "x" + std::to_string(height) + ", larger than the " +
           std::to_string(kMaxHdrWidth) + "x" + std::to_string(kMaxHdrWidth / 2) + " glskin reads";
  float* pixels = stbi_loadf_from_memory(bytes.data(), length, &width, &height, &channels, 3);
  if (pixels == nullptr)
    return std::string("corrupt HDR pixel data: ") + (stbi_failure_reason() ? stbi_failure_reason() : "?");
  out.width = width;
  out.height = height;
  out.rgb.assign(pixels, pixels + static_cast<size_t>(width) * height * 3);
  stbi_image_free(pixels);
  return "";
}

}  // namespace glskin::image

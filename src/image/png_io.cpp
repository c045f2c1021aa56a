#include "image/png_io.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <cerrno>
#include <cstring>
#include <memory>

namespace glskin::image {

std::string write_png(const std::string& path, const Image& img) {
  if (!is_consistent(img)) {
    return path + ": cannot write PNG: " + std::to_string(img.rgba.size()) + " bytes for a " +
           std::to_string(img.width) + "x" + std::to_string(img.height) + " RGBA image";
  }
  if (img.width == 0 || img.height == 0) return path + ": cannot write PNG: the image is empty";
  errno = 0;  // stb reports only failure; fopen's errno says why
  if (!stbi_write_png(path.c_str(), img.width, img.height, 4, img.rgba.data(), img.width * 4)) {
    return path + ": cannot write PNG: " + (errno ? std::strerror(errno) : "stb_image_write failed");
  }
  return "";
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

// PNG files: written with zlib (png_io.cpp says why), read through stb_image.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "image/image.hpp"

namespace glskin::image {

// Writes img as an 8-bit RGBA PNG. Returns "" on success, else a one-line reason naming the path.
std::string write_png(const std::string& path, const Image& img);
// The same PNG bytes in memory (for data URIs). Returns "" or the reason.
std::string encode_png(const Image& img, std::vector<uint8_t>& file);
// Writes bytes encode_png made as the file `path`, whole or absent (atomic_file.hpp): write_png is
// encode_png + this, for callers that time or thread the two apart. Returns "" or the reason.
std::string write_encoded_png(const std::string& path, const std::vector<uint8_t>& file);

// Writes width x height 16-bit greyscale samples (rows top to bottom) as a PNG: depth images.
std::string write_png_gray16(const std::string& path, int width, int height,
                             const std::vector<uint16_t>& values);

// Reads any file stb_image can decode (PNG, JPEG, BMP, TGA, ...) into RGBA8, top row first.
// Returns "" on success, else a one-line reason naming the path; `out` is left untouched on error.
std::string read_png(const std::string& path, Image& out);

}  // namespace glskin::image

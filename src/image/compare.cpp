#include "image/compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace glskin::image {
namespace {

std::string size_text(const Image& img) {
  return std::to_string(img.width) + "x" + std::to_string(img.height);
}

}  // namespace

std::string compare(const Image& a, const Image& b, int threshold, Metrics& out) {
  if (!is_consistent(a) || !is_consistent(b)) {
    return "compare: an image's pixel data does not match its size (" + size_text(a) + ", " + size_text(b) +
           ")";
  }
  if (a.width != b.width || a.height != b.height) {
    return "compare: image sizes differ: " + size_text(a) + " vs " + size_text(b);
  }
  Metrics m;
  m.threshold = threshold;
  uint64_t sum_abs = 0, sum_sq = 0;
  for (size_t p = 0; p < a.rgba.size(); p += 4) {
    int pixel_max = 0;
    for (size_t c = p; c < p + 4; ++c) {
      const int d = std::abs(int(a.rgba[c]) - int(b.rgba[c]));
      pixel_max = std::max(pixel_max, d);
      sum_abs += d;
      sum_sq += static_cast<uint64_t>(d) * d;
    }
    m.max_channel_diff = std::max(m.max_channel_diff, pixel_max);
    if (pixel_max > threshold) ++m.pixels_over;
  }
  const size_t samples = a.rgba.size();
  const size_t pixels = samples / 4;
  m.mean_abs_diff = samples ? double(sum_abs) / double(samples) : 0.0;
  const double mse = samples ? double(sum_sq) / double(samples) : 0.0;
  m.psnr_db = mse > 0.0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : std::numeric_limits<double>::infinity();
  m.fraction_over_threshold = pixels ? double(m.pixels_over) / double(pixels) : 0.0;
  out = m;
  return "";
}

Image diff_image(const Image& a, const Image& b, int amplify) {
  if (!is_consistent(a) || !is_consistent(b) || a.width != b.width || a.height != b.height) return {};
  Image d;
  d.width = a.width;
  d.height = a.height;
  d.rgba.resize(a.rgba.size());
  const long gain = std::max(amplify, 0);
  for (size_t p = 0; p < a.rgba.size(); p += 4) {
    for (size_t c = p; c < p + 3; ++c) {
      const long diff = std::abs(int(a.rgba[c]) - int(b.rgba[c]));
      d.rgba[c] = static_cast<uint8_t>(std::min(255L, diff * gain));
    }
    d.rgba[p + 3] = 255;
  }
  return d;
}

}  // namespace glskin::image

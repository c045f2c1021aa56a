// Image metrics and diff images, for golden-image tests.
#pragma once

#include <string>

#include "image/image.hpp"

namespace glskin::image {

struct Metrics {
  int max_channel_diff = 0;    // max |a − b| over every channel of every pixel (alpha included)
  double mean_abs_diff = 0.0;  // Σ|a − b| / (width × height × 4)
  double psnr_db = 0.0;        // 10 · log10(255² / MSE), MSE over all channels; +inf when identical
  double fraction_over_threshold = 0.0;  // pixels_over / (width × height); 0 for empty images
  int threshold = 0;                     // the threshold the call used
  long pixels_over = 0;                  // pixels where any channel differs by more than threshold
};

// Compares two images of equal size. Returns "" and fills `out`, or a one-line reason (sizes
// differ, or an image's byte count does not match its size) and leaves `out` untouched.
std::string compare(const Image& a, const Image& b, int threshold, Metrics& out);

// Per channel min(255, |a − b| × amplify) in R, G and B, alpha 255, so small differences show.
// Returns an empty image (0×0) when the sizes differ.
Image diff_image(const Image& a, const Image& b, int amplify = 8);

}  // namespace glskin::image

#include "image/image.hpp"

#include <algorithm>

namespace glskin::image {

bool is_consistent(const Image& img) {
  return img.width >= 0 && img.height >= 0 &&
         img.rgba.size() == static_cast<size_t>(img.width) * static_cast<size_t>(img.height) * 4;
}

void flip_rows(Image& img) {
  if (!is_consistent(img)) return;
  const size_t stride = static_cast<size_t>(img.width) * 4;
  for (int top = 0, bottom = img.height - 1; top < bottom; ++top, --bottom) {
    std::swap_ranges(img.rgba.begin() + top * stride, img.rgba.begin() + (top + 1) * stride,
                     img.rgba.begin() + bottom * stride);
  }
}

}  // namespace glskin::image

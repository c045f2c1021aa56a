#include "math/interpolation.hpp"

#include <algorithm>

namespace glskin::math {

glm::vec3 lerp_keys(std::span<const float> times, std::span<const glm::vec3> values, float t) {
  if (t <= times.front()) return values.front();
  if (t >= times.back()) return values.back();
  // First key strictly after t; the segment is [k-1, k].
  const auto k = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin());
  const float f = (t - times[k - 1]) / (times[k] - times[k - 1]);
  return (1.0f - f) * values[k - 1] + f * values[k];
}

}  // namespace glskin::math

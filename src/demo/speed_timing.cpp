#include "demo/speed_timing.hpp"

#include "math/hermite.hpp"

namespace glskin::demo {
namespace {

math::Curve catmull_rom_through_keys() {
  const std::vector<glm::vec3>& keys = SpeedTiming::keys();
  return math::hermite_spline_curve(keys, math::symmetric_tangents(math::catmull_rom_tangents(keys)));
}

}  // namespace

SpeedTiming::SpeedTiming() : table_(catmull_rom_through_keys(), 128), velocity_(kEaseIn, kEaseOut) {}

const std::vector<glm::vec3>& SpeedTiming::keys() {
  static const std::vector<glm::vec3> kKeys = {
      {0.0f, 0.0f, 0.0f},  {0.45f, 0.35f, 0.0f}, {0.9f, 0.05f, 0.0f},
      {1.5f, -0.3f, 0.0f}, {4.2f, 0.35f, 0.0f},  {8.0f, -0.1f, 0.0f},
  };
  return kKeys;
}

float SpeedTiming::parameter(Timing timing, float t) const {
  const math::Curve& c = table_.curve();
  switch (timing) {
    case Timing::kRawParameter:
      return c.u_begin + t * (c.u_end - c.u_begin);
    case Timing::kArcLength:
      return table_.parameter_at(t * table_.length());
    case Timing::kEased:
      break;
  }
  return table_.parameter_at_time(t, velocity_);
}

float SpeedTiming::distance_fraction(Timing timing, float t) const {
  return static_cast<float>(table_.arc_length(parameter(timing, t)) / table_.length());
}

}  // namespace glskin::demo

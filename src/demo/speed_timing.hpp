// The speed demo's curve and its three timings: where on the curve the object is at normalized time
// t in [0, 1] by the raw parameter, by arc length, and by an ease-in/ease-out velocity curve.
#pragma once

#include "math/arc_length.hpp"
#include "math/curve.hpp"
#include "math/easing.hpp"

#include <glm/vec3.hpp>

#include <vector>

namespace glskin::demo {

enum class Timing { kRawParameter, kArcLength, kEased };

class SpeedTiming {
 public:
  // Ease in over the first 30 % of the time, cruise, ease out over the last 30 %.
  static constexpr float kEaseIn = 0.3f, kEaseOut = 0.7f;

  SpeedTiming();

  // Catmull-Rom through keys with short intervals on the left and long ones on the right.
  static const std::vector<glm::vec3>& keys();
  const math::Curve& curve() const { return table_.curve(); }
  const math::ArcLengthTable& table() const { return table_; }

  // The curve parameter u at time t: t · u_end (raw), u(t · L) (arc length), u(V(t) · L) (eased).
  float parameter(Timing timing, float t) const;
  // The distance travelled at time t over the whole length, s / L in [0, 1].
  float distance_fraction(Timing timing, float t) const;

 private:
  math::ArcLengthTable table_;
  math::VelocityCurve velocity_;
};

}  // namespace glskin::demo

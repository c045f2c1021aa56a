#pragma once
// Arc-length parametrization (lecture: "Bogenlänge"): s(u) = ∫ ‖r'(u)‖ du, its inverse u(s), and the
// constant-speed and time-controlled curves built on them.
#include <functional>
#include <vector>

#include <glm/vec3.hpp>

#include "math/curve.hpp"
#include "math/easing.hpp"

namespace glskin::math {

// ∫_a^b f by adaptive Simpson's rule: an interval is halved until the two halves' Simpson sum differs
// from the whole's by at most 15 · tolerance (Richardson's error estimate), or max_depth is reached.
double adaptive_simpson(const std::function<double(double)>& f, double a, double b, double tolerance,
                        int max_depth = 16);

class ArcLengthTable {
 public:
  // Tabulates s(u) at intervals + 1 equally spaced parameters over the curve's domain.
  // tolerance is the absolute error allowed in the total length; the curve is evaluated in float, so
  // much below 1e-7 of the length is noise.
  explicit ArcLengthTable(Curve curve, int intervals = 64, double tolerance = 1e-6);

  const Curve& curve() const { return curve_; }
  double length() const { return s_.back(); }

  // s(u): the table entry below u plus Simpson's rule over the rest.
  double arc_length(float u) const;

  // u(s) for s in [0, length]: bisection on the table finds the interval, then Newton-Raphson on
  // f(u) = s(u) - s with f'(u) = ‖r'(u)‖ (kept inside the interval, bisecting where a step would leave it)
  // until |f(u)| <= tolerance · max(1, length), or the bracket is down to float resolution.
  float parameter_at(double s, double tolerance = 1e-7) const;

  // r_arc(s) = r(u(s)): the curve at unit speed.
  glm::vec3 position_at_arc_length(double s) const;
  glm::vec3 unit_tangent_at_arc_length(double s) const;

  // count >= 2 parameters u(s) at equal arc-length steps from 0 to L: for evenly spaced polylines and frames.
  std::vector<float> parameters_at_equal_arc_length(int count) const;

  // r_time(t) = r(u(V(t) · L)) for normalized time t in [0,1]: the speed along the curve follows the
  // velocity curve.
  glm::vec3 position_at_time(float t, const VelocityCurve& velocity) const;
  float parameter_at_time(float t, const VelocityCurve& velocity) const;

 private:
  double speed(double u) const;

  Curve curve_;
  std::vector<double> u_;  // table parameters
  std::vector<double> s_;  // s(u_) ascending, s_[0] = 0
  double tolerance_;
};

}  // namespace glskin::math

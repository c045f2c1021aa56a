#include "math/arc_length.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace glskin::math {
namespace {

double simpson(double fa, double fm, double fb, double a, double b) {
  return (b - a) / 6.0 * (fa + 4.0 * fm + fb);
}

double adaptive_step(const std::function<double(double)>& f, double a, double b, double fa, double fm,
                     double fb, double whole, double tolerance, int depth) {
  const double m = 0.5 * (a + b);
  const double lm = 0.5 * (a + m), rm = 0.5 * (m + b);
  const double flm = f(lm), frm = f(rm);
  const double left = simpson(fa, flm, fm, a, m);
  const double right = simpson(fm, frm, fb, m, b);
  const double delta = left + right - whole;
  if (depth <= 0 || std::abs(delta) <= 15.0 * tolerance) return left + right + delta / 15.0;
  return adaptive_step(f, a, m, fa, flm, fm, left, tolerance / 2.0, depth - 1) +
         adaptive_step(f, m, b, fm, frm, fb, right, tolerance / 2.0, depth - 1);
}

}  // namespace

double adaptive_simpson(const std::function<double(double)>& f, double a, double b, double tolerance,
                        int max_depth) {
  if (a == b) return 0.0;
  const double fa = f(a), fb = f(b), fm = f(0.5 * (a + b));
  return adaptive_step(f, a, b, fa, fm, fb, simpson(fa, fm, fb, a, b), tolerance, max_depth);
}

ArcLengthTable::ArcLengthTable(Curve curve, int intervals, double tolerance)
    : curve_(std::move(curve)), tolerance_(tolerance) {
  intervals = std::max(intervals, 1);
  const double a = curve_.u_begin, b = curve_.u_end;
  u_.push_back(a);
  s_.push_back(0.0);
  auto f = [this](double u) { return speed(u); };
  for (int i = 1; i <= intervals; ++i) {
    const double u = a + (b - a) * i / intervals;
    s_.push_back(s_.back() + adaptive_simpson(f, u_.back(), u, tolerance_ / intervals));
    u_.push_back(u);
  }
}

double ArcLengthTable::speed(double u) const {
  return glm::length(curve_.derivative(static_cast<float>(u)));
}

double ArcLengthTable::arc_length(float u) const {
  const double uc = std::clamp<double>(u, u_.front(), u_.back());
  const auto k = static_cast<std::size_t>(std::upper_bound(u_.begin(), u_.end(), uc) - u_.begin());
  const std::size_t i = std::min(k, u_.size() - 1) - 1;
  auto f = [this](double x) { return speed(x); };
  return s_[i] + adaptive_simpson(f, u_[i], uc, tolerance_ / static_cast<double>(u_.size()));
}

float ArcLengthTable::parameter_at(double s, double tolerance) const {
  s = std::clamp(s, 0.0, length());
  // Bisection on the table: the interval [i, i+1] with s_[i] <= s <= s_[i+1].
  std::size_t lo = 0, hi = s_.size() - 1;
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    (s_[mid] <= s ? lo : hi) = mid;
  }
  double a = u_[lo], b = u_[hi];
  // Start from the linear interpolation inside the interval.
  const double span = s_[hi] - s_[lo];
  double u = span > 0.0 ? a + (b - a) * (s - s_[lo]) / span : a;
  const double tolerance_s = tolerance * std::max(1.0, length());
  const double resolution = 4.0 * 1.2e-7 * std::max({1.0, std::abs(a), std::abs(b)});  // a few float ulps
  for (int iteration = 0; iteration < 50; ++iteration) {
    const double f = arc_length(static_cast<float>(u)) - s;
    if (std::abs(f) <= tolerance_s || b - a <= resolution) break;
    // Keep a bracket [a, b] around the root for the bisection fallback.
    (f < 0.0 ? a : b) = u;
    const double df = speed(u);
    double next = df > 0.0 ? u - f / df : 0.5 * (a + b);
    if (!(next > a && next < b)) next = 0.5 * (a + b);
    if (next == u) break;
    u = next;
  }
  return static_cast<float>(u);
}

glm::vec3 ArcLengthTable::position_at_arc_length(double s) const {
  return curve_.position(parameter_at(s));
}

glm::vec3 ArcLengthTable::unit_tangent_at_arc_length(double s) const {
  return glm::normalize(curve_.derivative(parameter_at(s)));
}

std::vector<float> ArcLengthTable::parameters_at_equal_arc_length(int count) const {
  count = std::max(count, 2);
  std::vector<float> u(count);
  for (int i = 0; i < count; ++i) u[i] = parameter_at(length() * i / (count - 1));
  return u;
}

float ArcLengthTable::parameter_at_time(float t, const VelocityCurve& velocity) const {
  return parameter_at(static_cast<double>(velocity.distance(t)) * length());
}

glm::vec3 ArcLengthTable::position_at_time(float t, const VelocityCurve& velocity) const {
  return curve_.position(parameter_at_time(t, velocity));
}

}  // namespace glskin::math

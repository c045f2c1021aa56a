// Arc length s(u), its inverse u(s), constant-speed r_arc(s) and time-controlled r_time(t).
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include "math/arc_length.hpp"
#include "math/bezier_spline.hpp"

namespace glskin::math {
namespace {

constexpr float kTwoPi = glm::two_pi<float>();

Curve circle(float radius) {
  return Curve{
      [=](float u) { return radius * glm::vec3(std::cos(kTwoPi * u), 0.0f, std::sin(kTwoPi * u)); },
      [=](float u) { return radius * kTwoPi * glm::vec3(-std::sin(kTwoPi * u), 0.0f, std::cos(kTwoPi * u)); },
      {},
      0.0f,
      1.0f};
}

// Helix of radius a, pitch 2πc per turn, `turns` turns over u in [0, 1].
Curve helix(float a, float c, float turns) {
  const float w = kTwoPi * turns;
  return Curve{[=](float u) { return glm::vec3(a * std::cos(w * u), c * w * u, a * std::sin(w * u)); },
               [=](float u) { return w * glm::vec3(-a * std::sin(w * u), c, a * std::cos(w * u)); },
               {},
               0.0f,
               1.0f};
}

// A non-uniform cubic Bézier spline: its speed ‖r'(u)‖ varies by a factor of more than 3.
Curve test_spline() {
  static const CubicBezierSpline s{
      {{0, 0, 0}, {0.1f, 0.3f, 0}, {3, 2, 1}, {3, 0, 1}, {3, -2, 1}, {6, -1, 0}, {6, 1, -2}}};
  return to_curve(s);
}

TEST(Curve, SampledPolylineAndFiniteDifferenceSecondDerivative) {
  const Curve c = circle(2.0f);  // has no second_derivative function
  const auto points = sample_polyline(c, 5);
  ASSERT_EQ(points.size(), 5u);
  EXPECT_NEAR(points[1].z, 2.0f, 1e-6f);  // u = 1/4: (0, 0, R)
  EXPECT_NEAR(points[4].x, 2.0f, 1e-5f);
  // r'' = -R (2π)² (cos 2πu, 0, sin 2πu).
  const glm::vec3 dd = second_derivative_at(c, 0.125f);
  const float expected = -2.0f * kTwoPi * kTwoPi * std::sqrt(0.5f);
  EXPECT_NEAR(dd.x, expected, 1e-3f * std::abs(expected));
  EXPECT_NEAR(dd.z, expected, 1e-3f * std::abs(expected));
}

TEST(ArcLength, CircleLength) {
  const ArcLengthTable t(circle(1.5f), 32);
  EXPECT_NEAR(t.length(), 2.0 * glm::pi<double>() * 1.5, 1e-5);
  EXPECT_NEAR(t.arc_length(0.25f), 2.0 * glm::pi<double>() * 1.5 / 4.0, 1e-5);
}

TEST(ArcLength, HelixLength) {
  // L = 2π n sqrt(a² + c²).
  const ArcLengthTable t(helix(2.0f, 0.5f, 3.0f), 64);
  EXPECT_NEAR(t.length(), 2.0 * glm::pi<double>() * 3.0 * std::sqrt(4.25), 1e-4);
}

TEST(ArcLength, InversionError) {
  const ArcLengthTable t(test_spline(), 64);
  double worst = 0.0;
  for (int i = 0; i <= 200; ++i) {
    const double s = t.length() * i / 200.0;
    worst = std::max(worst, std::abs(t.arc_length(t.parameter_at(s)) - s));
  }
  std::printf("arc-length inversion: worst |s(u(s)) - s| = %.3g (length %.4f)\n", worst, t.length());
  EXPECT_LT(worst, 1e-6 * t.length());
  EXPECT_EQ(t.parameter_at(0.0), 0.0f);
  EXPECT_NEAR(t.parameter_at(t.length()), 2.0f, 1e-6f);
}

TEST(ArcLength, InverseOnCircleIsLinear) {
  // On a circle s(u) = L u exactly, so u(s) = s / L.
  const ArcLengthTable t(circle(1.0f), 16);
  for (double f : {0.1, 0.37, 0.5, 0.92}) EXPECT_NEAR(t.parameter_at(f * t.length()), f, 1e-6);
}

// Speed of r_arc, two ways, at `steps` equally spaced s. (a) Chord: ‖r_arc(s + ds/2) - r_arc(s - ds/2)‖ / ds;
// on a bend of curvature κ the chord is shorter than the arc by κ² ds² / 24, which bounds how fine this can
// see. (b) Chain rule: ‖dr_arc/ds‖ = ‖r'(u)‖ · du/ds with du/ds by a central difference of u(s); this
// measures the arc-length parametrization itself.
struct SpeedErrors {
  double chord = 0.0;
  double chain_rule = 0.0;
};

SpeedErrors worst_speed_errors(const ArcLengthTable& t, int steps) {
  const double ds = t.length() / steps;
  SpeedErrors worst;
  for (int i = 1; i < steps; ++i) {
    const double s = i * ds;
    const double chord =
        glm::length(t.position_at_arc_length(s + ds / 2) - t.position_at_arc_length(s - ds / 2)) / ds;
    const double h = 2e-4 * t.length();  // truncation error O(h²) against float resolution of u
    const double du_ds = (static_cast<double>(t.parameter_at(s + h)) - t.parameter_at(s - h)) / (2 * h);
    const double chain = glm::length(t.curve().derivative(t.parameter_at(s))) * du_ds;
    worst.chord = std::max(worst.chord, std::abs(chord - 1.0));
    worst.chain_rule = std::max(worst.chain_rule, std::abs(chain - 1.0));
  }
  return worst;
}

TEST(ArcLength, ConstantSpeedCurveHasUnitSpeed) {
  const ArcLengthTable t(test_spline(), 64);
  const int steps = 1000;
  const SpeedErrors error = worst_speed_errors(t, steps);
  // For contrast: the plain parametrization's speed.
  double lo = 1e9, hi = 0.0;
  for (int i = 0; i <= steps; ++i) {
    const double v = glm::length(t.curve().derivative(2.0f * i / steps));
    lo = std::min(lo, v), hi = std::max(hi, v);
  }
  std::printf(
      "r_arc speed error over %d steps: chord %.3g%%, chain rule %.3g%%; r(u) speed ranges %.3f..%.3f\n",
      steps, 100.0 * error.chord, 100.0 * error.chain_rule, lo, hi);
  EXPECT_LT(error.chord, 1e-3);  // goal: under 0.1%
  EXPECT_LT(error.chain_rule, 1e-3);
  EXPECT_GT(hi / lo, 3.0);  // the test curve is really non-uniform
}

TEST(ArcLength, EqualArcLengthParameters) {
  const ArcLengthTable t(test_spline(), 64);
  const auto u = t.parameters_at_equal_arc_length(11);
  ASSERT_EQ(u.size(), 11u);
  EXPECT_EQ(u.front(), 0.0f);
  EXPECT_NEAR(u.back(), 2.0f, 1e-6f);
  for (std::size_t i = 0; i < u.size(); ++i)
    EXPECT_NEAR(t.arc_length(u[i]), t.length() * i / 10.0, 1e-5 * t.length());
}

TEST(ArcLength, TimeControlledFollowsTheVelocityCurve) {
  const ArcLengthTable t(test_spline(), 64);
  const VelocityCurve v(0.25f, 0.75f);
  // Distance covered along the curve at time t is V(t) · L.
  for (float time : {0.1f, 0.25f, 0.5f, 0.8f, 1.0f}) {
    const float u = t.parameter_at_time(time, v);
    EXPECT_NEAR(t.arc_length(u), v.distance(time) * t.length(), 1e-5 * t.length());
  }
  // Speed along the curve at mid-time is the cruise speed v0 · L.
  const float h = 1e-3f;
  const double speed =
      glm::length(t.position_at_time(0.5f + h, v) - t.position_at_time(0.5f - h, v)) / (2 * h);
  EXPECT_NEAR(speed, v.max_speed() * t.length(), 1e-3 * v.max_speed() * t.length());
  EXPECT_EQ(t.position_at_time(0.0f, v), t.curve().position(0.0f));
}

}  // namespace
}  // namespace glskin::math

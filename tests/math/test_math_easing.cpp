// Ease functions and the lecture's velocity curve.
#include <cmath>

#include <gtest/gtest.h>
#include <glm/gtc/constants.hpp>

#include "math/arc_length.hpp"
#include "math/easing.hpp"

namespace glskin::math {
namespace {

TEST(Ease, EndpointsMidpointAndSymmetry) {
  for (auto f : {smoothstep, smootherstep, ease_sine}) {
    EXPECT_NEAR(f(0.0f), 0.0f, 1e-7f);
    EXPECT_NEAR(f(1.0f), 1.0f, 1e-7f);
    EXPECT_NEAR(f(0.5f), 0.5f, 1e-7f);
    for (float t : {0.1f, 0.3f, 0.45f}) EXPECT_NEAR(f(t) + f(1.0f - t), 1.0f, 1e-6f);
  }
  EXPECT_NEAR(smoothstep(0.25f), 0.15625f, 1e-7f);  // 3/16 - 2/64
  // (sin(π/4 - π/2) + 1) / 2 = (1 - √2/2) / 2.
  EXPECT_NEAR(ease_sine(0.25f), (1.0f - std::sqrt(2.0f) / 2.0f) / 2.0f, 1e-6f);
}

TEST(Ease, ZeroSlopeAtEnds) {
  const float h = 1e-3f;
  for (auto f : {smoothstep, smootherstep, ease_sine}) {
    EXPECT_LT(f(h) / h, 1e-2f);
    EXPECT_LT((1.0f - f(1.0f - h)) / h, 1e-2f);
  }
}

TEST(VelocityCurve, SpeedShapeAndPeak) {
  const VelocityCurve v(0.2f, 0.7f);
  EXPECT_FLOAT_EQ(v.max_speed(), 2.0f / 1.5f);
  EXPECT_FLOAT_EQ(v.speed(0.0f), 0.0f);
  EXPECT_FLOAT_EQ(v.speed(0.1f), v.max_speed() / 2.0f);
  EXPECT_FLOAT_EQ(v.speed(0.5f), v.max_speed());
  EXPECT_NEAR(v.speed(0.85f), v.max_speed() / 2.0f, 1e-6f);
  EXPECT_FLOAT_EQ(v.speed(1.0f), 0.0f);
}

TEST(VelocityCurve, DistanceIsTheIntegralOfSpeed) {
  for (auto [t1, t2] :
       {std::pair{0.2f, 0.7f}, std::pair{0.0f, 1.0f}, std::pair{0.5f, 0.5f}, std::pair{0.1f, 0.95f}}) {
    const VelocityCurve v(t1, t2);
    EXPECT_NEAR(v.distance(1.0f), 1.0f, 1e-6f);
    EXPECT_EQ(v.distance(0.0f), 0.0f);
    for (float t : {0.05f, 0.2f, 0.33f, 0.5f, 0.71f, 0.9f, 1.0f}) {
      const double numeric =
          adaptive_simpson([&](double x) { return v.speed(static_cast<float>(x)); }, 0.0, t, 1e-9);
      EXPECT_NEAR(v.distance(t), numeric, 2e-6) << "t1=" << t1 << " t2=" << t2 << " t=" << t;
    }
  }
}

TEST(VelocityCurve, ConstantSpeedIsIdentity) {
  const VelocityCurve v(0.0f, 1.0f);
  for (float t : {0.0f, 0.3f, 0.8f}) EXPECT_NEAR(v.distance(t), t, 1e-7f);
}

TEST(AdaptiveSimpson, KnownIntegrals) {
  EXPECT_NEAR(adaptive_simpson([](double x) { return std::sin(x); }, 0.0, glm::pi<double>(), 1e-12), 2.0,
              1e-10);
  EXPECT_NEAR(adaptive_simpson([](double x) { return std::sqrt(x); }, 0.0, 1.0, 1e-10), 2.0 / 3.0, 1e-8);
}

}  // namespace
}  // namespace glskin::math

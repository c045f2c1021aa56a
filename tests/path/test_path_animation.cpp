// PathAnimation: arc-length timing and the four orientation modes.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include "anim/path/frames.hpp"
#include "anim/path/path_animation.hpp"
#include "anim/path/torus_knot.hpp"

namespace glskin::anim::path {
namespace {

void expect_near(const glm::vec3& a, const glm::vec3& b, float tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

void expect_orthonormal(const Frame& f, float tolerance) {
  EXPECT_NEAR(glm::length(f.tangent), 1.0f, tolerance);
  EXPECT_NEAR(glm::dot(f.tangent, f.normal), 0.0f, tolerance);
  expect_near(glm::cross(f.tangent, f.normal), f.binormal, tolerance);
  expect_near(math::quat_rotate(f.orientation, {0, 0, 1}), f.tangent, 10 * tolerance);
  expect_near(math::quat_rotate(f.orientation, {1, 0, 0}), f.normal, 10 * tolerance);
}

TEST(PathAnimation, TimingFollowsTheVelocityCurveAlongArcLength) {
  const math::VelocityCurve v(0.3f, 0.6f);
  const PathAnimation p(torus_knot(), 4.0f, v);
  const double length = p.arc_length().length();
  for (float time : {0.0f, 0.5f, 1.2f, 2.0f, 3.1f, 4.0f}) {
    const float u = p.parameter_at(time);
    EXPECT_NEAR(p.arc_length().arc_length(u), v.distance(time / 4.0f) * length, 1e-5 * length) << time;
  }
  // Clamped outside [0, duration].
  EXPECT_EQ(p.parameter_at(-1.0f), 0.0f);
  EXPECT_NEAR(p.parameter_at(10.0f), 1.0f, 1e-6f);
}

TEST(PathAnimation, FrenetModeIsTheCurvesFrenetFrame) {
  const PathAnimation p(torus_knot(), 2.0f);
  EXPECT_EQ(p.mode(), OrientationMode::kFrenet);
  for (float time : {0.3f, 1.0f, 1.7f}) {
    const Frame f = p.frame_at(time), g = frenet_frame(torus_knot(), p.parameter_at(time));
    expect_near(f.position, g.position, 1e-6f);
    expect_near(f.normal, g.normal, 1e-6f);
    expect_orthonormal(f, 1e-5f);
  }
}

TEST(PathAnimation, CentreOfInterestLooksAtThePoint) {
  PathAnimation p(torus_knot(), 2.0f);
  const glm::vec3 centre(0.5f, 3.0f, -1.0f);
  p.orient_towards(centre);
  for (float time : {0.0f, 0.4f, 1.3f}) {
    const Frame f = p.frame_at(time);
    expect_near(f.tangent, glm::normalize(centre - f.position), 1e-5f);
    // +X stays horizontal (up is +Y): no roll.
    EXPECT_NEAR(f.normal.y, 0.0f, 1e-5f);
    expect_orthonormal(f, 1e-5f);
  }
  // On the point itself it looks along the path instead of failing.
  p.orient_towards(torus_knot().position(0.0f));
  const Frame on_point = p.frame_at(0.0f);
  expect_near(on_point.tangent, glm::normalize(torus_knot().derivative(0.0f)), 1e-5f);
  // A moving point.
  p.orient_towards([](float t) { return glm::vec3(t, 0.0f, 0.0f); });
  const Frame f = p.frame_at(1.5f);
  expect_near(f.tangent, glm::normalize(glm::vec3(1.5f, 0, 0) - f.position), 1e-5f);
}

TEST(PathAnimation, KeyframedOrientationHitsTheKeys) {
  PathAnimation p(torus_knot(), 3.0f);
  const std::vector<glm::quat> keys = {math::quat_from_axis_angle({0, 1, 0}, 0.0f),
                                       math::quat_from_axis_angle({0, 1, 0}, 1.5f),
                                       math::quat_from_axis_angle({1, 0, 0}, 1.0f)};
  p.orient_by_keys({0.0f, 1.0f, 3.0f}, keys);
  EXPECT_EQ(p.mode(), OrientationMode::kKeyframed);
  const std::vector<float> times = {0.0f, 1.0f, 3.0f};
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const Frame f = p.frame_at(times[i]);
    EXPECT_NEAR(std::abs(math::quat_dot(f.orientation, keys[i])), 1.0f, 1e-6f);
    expect_near(f.tangent, math::quat_rotate(keys[i], {0, 0, 1}), 1e-5f);
  }
  // Time 2.0 is halfway between the keys at 1.0 and 3.0: squad(q1, q2, s1, s2, 1/2) with Shoemake's s1.
  const glm::quat s1 = math::squad_control_point(keys[0], keys[1], keys[2]);
  const glm::quat expected = math::squad(keys[1], keys[2], s1, keys[2], 0.5f);
  const Frame mid = p.frame_at(2.0f);
  EXPECT_NEAR(std::abs(math::quat_dot(mid.orientation, expected)), 1.0f, 1e-6f);
  expect_orthonormal(mid, 1e-5f);
}

TEST(PathAnimation, RotationMinimizingModeAndSampling) {
  PathAnimation p(torus_knot(2, 3), 5.0f, math::VelocityCurve(0.2f, 0.8f));
  p.orient_rotation_minimizing({0, 1, 0});
  const auto frames = p.sample_frames(300);
  ASSERT_EQ(frames.size(), 300u);
  expect_near(frames.front().position, torus_knot().position(0.0f), 1e-5f);
  expect_near(frames.back().position, torus_knot().position(1.0f), 1e-4f);
  float worst_turn = 0.0f;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    expect_orthonormal(frames[i], 1e-5f);
    if (i > 0)
      worst_turn =
          std::max(worst_turn, std::acos(std::min(1.0f, glm::dot(frames[i - 1].normal, frames[i].normal))));
  }
  EXPECT_LT(worst_turn, 0.2f);  // smooth: no flips between samples
  // Agrees with a directly propagated RMF at the same parameter (both start from the same normal).
  const float u = p.parameter_at(2.5f);
  const math::Curve k = torus_knot(2, 3);
  std::vector<float> params;
  for (int i = 0; i <= 4000; ++i) params.push_back(u * i / 4000.0f);
  const auto direct = rotation_minimizing_frames(k, params, {0, 1, 0});
  expect_near(p.frame_at(2.5f).normal, direct.back().normal, 2e-3f);
}

}  // namespace
}  // namespace glskin::anim::path

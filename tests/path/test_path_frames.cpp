// Frenet and rotation-minimizing frames, and the torus knot.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include "anim/path/frames.hpp"
#include "anim/path/torus_knot.hpp"
#include "math/bezier_spline.hpp"
#include "math/quaternion.hpp"

namespace glskin::anim::path {
namespace {

constexpr float kPi = glm::pi<float>();

void expect_near(const glm::vec3& a, const glm::vec3& b, float tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

void expect_orthonormal_right_handed(const Frame& f, float tolerance) {
  EXPECT_NEAR(glm::length(f.tangent), 1.0f, tolerance);
  EXPECT_NEAR(glm::length(f.normal), 1.0f, tolerance);
  EXPECT_NEAR(glm::length(f.binormal), 1.0f, tolerance);
  EXPECT_NEAR(glm::dot(f.tangent, f.normal), 0.0f, tolerance);
  EXPECT_NEAR(glm::dot(f.tangent, f.binormal), 0.0f, tolerance);
  expect_near(glm::cross(f.tangent, f.normal), f.binormal, tolerance);
  // orientation maps local +X, +Y, +Z onto normal, binormal, tangent.
  expect_near(math::quat_rotate(f.orientation, {1, 0, 0}), f.normal, 10 * tolerance);
  expect_near(math::quat_rotate(f.orientation, {0, 1, 0}), f.binormal, 10 * tolerance);
  expect_near(math::quat_rotate(f.orientation, {0, 0, 1}), f.tangent, 10 * tolerance);
}

// Helix about +Y: r(φ) = (a cos φ, c φ, a sin φ), u = φ.
math::Curve helix(float a, float c, float turns) {
  return math::Curve{[=](float u) { return glm::vec3(a * std::cos(u), c * u, a * std::sin(u)); },
                     [=](float u) { return glm::vec3(-a * std::sin(u), c, a * std::cos(u)); },
                     [=](float u) { return glm::vec3(-a * std::cos(u), 0.0f, -a * std::sin(u)); }, 0.0f,
                     2.0f * kPi * turns};
}

// Planar S-curve in the XY plane with an inflection at u = 0: y = u³ - u... r(u) = (u, u³, 0).
math::Curve s_curve() {
  return math::Curve{[](float u) { return glm::vec3(u, u * u * u, 0.0f); },
                     [](float u) { return glm::vec3(1.0f, 3.0f * u * u, 0.0f); },
                     [](float u) { return glm::vec3(0.0f, 6.0f * u, 0.0f); }, -1.0f, 1.0f};
}

TEST(Frenet, HelixMatchesAnalyticFrame) {
  const float a = 2.0f, c = 0.5f, k = std::sqrt(a * a + c * c);
  const math::Curve h = helix(a, c, 2.0f);
  for (float phi : {0.0f, 0.7f, 2.0f, 4.5f}) {
    bool defined = false;
    const Frame f = frenet_frame(h, phi, {0, 1, 0}, &defined);
    EXPECT_TRUE(defined);
    const float s = std::sin(phi), co = std::cos(phi);
    // T = (-a sin, c, a cos)/k, N = (-cos, 0, -sin) (towards the axis), B = T × N = (-c sin, -a, c cos)/k.
    expect_near(f.tangent, glm::vec3(-a * s, c, a * co) / k, 1e-5f);
    expect_near(f.normal, {-co, 0.0f, -s}, 1e-5f);
    expect_near(f.binormal, glm::vec3(-c * s, -a, c * co) / k, 1e-5f);
    expect_orthonormal_right_handed(f, 1e-5f);
  }
}

TEST(Frenet, UndefinedOnAStraightLine) {
  const math::Curve line{[](float u) { return glm::vec3(u, 2 * u, 0); },
                         [](float) { return glm::vec3(1, 2, 0); }, [](float) { return glm::vec3(0); }, 0.0f,
                         1.0f};
  bool defined = true;
  const Frame f = frenet_frame(line, 0.5f, {0, 1, 0}, &defined);
  EXPECT_FALSE(defined);
  expect_orthonormal_right_handed(f, 1e-5f);
  // Fallback: the normal lies in the plane of T and up.
  EXPECT_NEAR(glm::dot(f.normal, glm::vec3(0, 0, 1)), 0.0f, 1e-6f);
}

TEST(Frenet, FlipsAtAnInflection) {
  // Either side of u = 0 the S-curve bends the other way: B = ±Z, N flips.
  const Frame before = frenet_frame(s_curve(), -0.1f), after = frenet_frame(s_curve(), 0.1f);
  expect_near(before.binormal, {0, 0, -1}, 1e-5f);
  expect_near(after.binormal, {0, 0, 1}, 1e-5f);
  EXPECT_LT(glm::dot(before.normal, after.normal), -0.9f);
}

TEST(RotationMinimizing, NoTwistJumpAtTheInflection) {
  const math::Curve c = s_curve();
  const auto u = uniform_parameters(c, 201);
  const auto rmf = rotation_minimizing_frames(c, u, {0, 0, 1});
  const auto frenet = frenet_frames(c, u);
  float worst_rmf = 0.0f, worst_frenet = 0.0f;
  for (std::size_t i = 0; i < rmf.size(); ++i) {
    expect_orthonormal_right_handed(rmf[i], 1e-5f);
    // A planar curve's RMF keeps the plane normal as its normal (analytic: n' = 0 solves n' ∥ T).
    expect_near(rmf[i].normal, {0, 0, 1}, 1e-5f);
    if (i == 0) continue;
    worst_rmf = std::max(worst_rmf, std::acos(std::min(1.0f, glm::dot(rmf[i - 1].normal, rmf[i].normal))));
    worst_frenet = std::max(
        worst_frenet, std::acos(std::clamp(glm::dot(frenet[i - 1].normal, frenet[i].normal), -1.0f, 1.0f)));
  }
  EXPECT_LT(worst_rmf, 1e-3f);
  EXPECT_GT(worst_frenet, 3.0f);  // Frenet's normal turns by π in one step
}

TEST(RotationMinimizing, HelixTwistEqualsMinusTorsionTimesArcLength) {
  // With the RMF normal n = cos θ N + sin θ B in the Frenet frame, n' ∥ T forces θ'(s) = -τ. This helix
  // turns from +X towards +Z, clockwise about +Y, so it is left-handed: τ = (r' × r'')·r''' / ‖r' × r''‖²
  // = -c / (a² + c²). And s = φ sqrt(a² + c²).
  const float a = 1.0f, c = 0.5f;
  const math::Curve h = helix(a, c, 2.0f);
  const auto u = uniform_parameters(h, 2001);
  const Frame start = frenet_frame(h, 0.0f);
  const auto rmf = rotation_minimizing_frames(h, u, start.normal);
  const float tau = -c / (a * a + c * c), speed = std::sqrt(a * a + c * c);
  float unwrapped = 0.0f, previous = 0.0f;
  for (std::size_t i = 0; i < u.size(); ++i) {
    const Frame f = frenet_frame(h, u[i]);
    const float angle = std::atan2(glm::dot(rmf[i].normal, f.binormal), glm::dot(rmf[i].normal, f.normal));
    float step = angle - previous;
    if (step > kPi) step -= 2 * kPi;
    if (step < -kPi) step += 2 * kPi;
    unwrapped += i == 0 ? angle : step;
    previous = angle;
    if (i % 250 == 0) {
      EXPECT_NEAR(unwrapped, -tau * speed * u[i], 1e-3f) << "u = " << u[i];
    }
    expect_orthonormal_right_handed(rmf[i], 1e-5f);
  }
  EXPECT_NEAR(unwrapped, -tau * speed * 4.0f * kPi, 1e-3f);  // +5.62 rad over two turns
}

TEST(RotationMinimizing, DefinedAlongAStraightSegment) {
  // A C1 spline: a straight first segment (collinear control points), then a bend.
  const math::CubicBezierSpline s{
      {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}, {5, 1, 1}, {5, 3, 2}}};
  const math::Curve c = math::to_curve(s);
  const auto u = uniform_parameters(c, 101);
  const auto rmf = rotation_minimizing_frames(c, u, {0, 1, 0});
  for (std::size_t i = 0; i < u.size(); ++i) {
    expect_orthonormal_right_handed(rmf[i], 1e-5f);
    if (u[i] <= 1.0f) expect_near(rmf[i].normal, {0, 1, 0}, 1e-6f);  // no rotation while straight
  }
  bool defined = true;
  frenet_frame(c, 0.5f, {0, 1, 0}, &defined);
  EXPECT_FALSE(defined);
}

TEST(RotationMinimizing, DoubleReflectionOfAPureTurnIsTheRotationBetweenTangents) {
  // From x = 0 with T = +X to a point on the unit circle: a planar step keeps N = +Z.
  Frame f;
  f.position = {0, 0, 0};
  f.tangent = {1, 0, 0};
  f.normal = {0, 0, 1};
  f.binormal = {0, -1, 0};
  const Frame g =
      double_reflection_step(f, {std::sin(0.3f), 1 - std::cos(0.3f), 0}, {std::cos(0.3f), std::sin(0.3f), 0});
  expect_near(g.normal, {0, 0, 1}, 1e-6f);
  expect_near(g.binormal, glm::cross(g.tangent, g.normal), 1e-6f);
}

TEST(TorusKnot, ClosedWithAnalyticDerivatives) {
  const math::Curve k = torus_knot(2, 3, 2.0f, 0.8f);
  expect_near(k.position(0.0f), k.position(1.0f), 1e-5f);
  expect_near(k.position(0.0f), {2.8f, 0.0f, 0.0f}, 1e-6f);  // ρ = R + r at φ = 0
  const float h = 1e-3f;
  for (float u : {0.1f, 0.37f, 0.8f}) {
    expect_near(k.derivative(u), (k.position(u + h) - k.position(u - h)) / (2 * h), 2e-2f);
    expect_near(k.second_derivative(u), (k.derivative(u + h) - k.derivative(u - h)) / (2 * h), 0.2f);
    // On the torus: distance to the core circle is r.
    const glm::vec3 p = k.position(u);
    EXPECT_NEAR(std::hypot(std::hypot(p.x, p.z) - 2.0f, p.y), 0.8f, 1e-5f);
  }
}

}  // namespace
}  // namespace glskin::anim::path

// Bézier, composite splines, B-splines, Hermite, Catmull-Rom, Kochanek-Bartels, piecewise-linear keys.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "math/bezier.hpp"
#include "math/bezier_spline.hpp"
#include "math/bspline.hpp"
#include "math/hermite.hpp"
#include "math/interpolation.hpp"

namespace glskin::math {
namespace {

void expect_near(const glm::vec3& a, const glm::vec3& b, float tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

const std::vector<glm::vec3> kQuintic = {{0, 0, 0}, {1, 2, 0}, {2, -1, 1}, {3, 3, 2}, {4, 0, -1}, {5, 1, 0}};

TEST(LerpKeys, InterpolatesAndClamps) {
  const std::vector<float> t = {0.0f, 1.0f, 3.0f};
  const std::vector<glm::vec3> v = {{0, 0, 0}, {2, 4, 0}, {2, 0, 8}};
  expect_near(lerp_keys(t, v, 0.5f), {1, 2, 0}, 1e-6f);
  expect_near(lerp_keys(t, v, 2.0f), {2, 2, 4}, 1e-6f);  // halfway through the second key interval
  expect_near(lerp_keys(t, v, 1.0f), v[1], 1e-6f);
  expect_near(lerp_keys(t, v, -1.0f), v[0], 0.0f);
  expect_near(lerp_keys(t, v, 9.0f), v[2], 0.0f);
}

TEST(Bezier, BinomialAndBernsteinPartitionOfUnity) {
  EXPECT_DOUBLE_EQ(binomial(5, 2), 10.0);
  EXPECT_DOUBLE_EQ(binomial(6, 3), 20.0);
  EXPECT_FLOAT_EQ(bernstein(3, 1, 0.5f), 3.0f / 8.0f);  // 3 · 0.5 · 0.25
  for (float t : {0.0f, 0.3f, 0.77f, 1.0f}) {
    float sum = 0.0f;
    for (int i = 0; i <= 7; ++i) sum += bernstein(7, i, t);
    EXPECT_NEAR(sum, 1.0f, 1e-6f);
  }
}

TEST(Bezier, BernsteinAndDeCasteljauAgree) {
  for (int i = 0; i <= 20; ++i) {
    const float t = i / 20.0f;
    expect_near(bezier_bernstein(kQuintic, t), bezier_de_casteljau(kQuintic, t), 1e-5f);
  }
}

TEST(Bezier, QuadraticByHand) {
  const std::vector<glm::vec3> p = {{0, 0, 0}, {1, 2, 0}, {2, 0, 0}};
  // (1-t)² P0 + 2t(1-t) P1 + t² P2 at t = 0.5: 0.5 P1 + 0.25 P2 = (1, 1, 0); r'(t) = 2(1-t)(P1-P0) +
  // 2t(P2-P1).
  expect_near(bezier_de_casteljau(p, 0.5f), {1, 1, 0}, 1e-6f);
  expect_near(bezier_derivative(p, 0.5f), {2, 0, 0}, 1e-6f);
  expect_near(bezier_derivative(p, 0.25f), {2, 2, 0}, 1e-6f);  // 1.5 (1,2,0) + 0.5 (1,-2,0)
}

TEST(Bezier, EndpointsAndEndDerivatives) {
  const float n = 5.0f;
  expect_near(bezier_de_casteljau(kQuintic, 0.0f), kQuintic.front(), 1e-6f);
  expect_near(bezier_de_casteljau(kQuintic, 1.0f), kQuintic.back(), 1e-6f);
  expect_near(bezier_derivative(kQuintic, 0.0f), n * (kQuintic[1] - kQuintic[0]), 1e-5f);
  expect_near(bezier_derivative(kQuintic, 1.0f), n * (kQuintic[5] - kQuintic[4]), 1e-5f);
}

TEST(Bezier, DerivativeMatchesCentralDifference) {
  const float h = 1e-3f;
  for (float t : {0.2f, 0.5f, 0.8f}) {
    const glm::vec3 numeric =
        (bezier_de_casteljau(kQuintic, t + h) - bezier_de_casteljau(kQuintic, t - h)) / (2 * h);
    expect_near(bezier_derivative(kQuintic, t), numeric, 2e-2f);
  }
}

TEST(Bezier, AsCurveWithSecondDerivative) {
  const Curve c = bezier_curve(kQuintic);
  expect_near(c.position(0.4f), bezier_bernstein(kQuintic, 0.4f), 1e-5f);
  // r''(0) = n (n-1) (P2 - 2 P1 + P0) = 20 (0, -5, 1).
  expect_near(c.second_derivative(0.0f), {0, -100, 20}, 1e-3f);
  const float h = 1e-3f;
  expect_near(c.second_derivative(0.6f), (c.derivative(0.6f + h) - c.derivative(0.6f - h)) / (2 * h), 0.1f);
}

CubicBezierSpline three_segments() {
  // Joins at points 3 and 6.
  return CubicBezierSpline{{{0, 0, 0},
                            {1, 1, 0},
                            {2, 1, 0},
                            {3, 0, 0},
                            {4, -1, 0},
                            {5, 0, 0},
                            {6, 0, 0},
                            {7, 0, 0},
                            {8, 2, 0},
                            {9, 1, 0}}};
}

TEST(BezierSpline, ReportsC0G1C1C2OnBuiltExamples) {
  CubicBezierSpline s = three_segments();
  // Join 1: 3 (P3 - P2) = (3,-3,0), 3 (P4 - P3) = (3,-3,0): C1; r'' differs: 6 (P1 - 2P2 + P3) = (0,-6,0),
  // 6 (P3 - 2P4 + P5) = (0,12,0). Join 2: (3,0,0) vs (3,0,0): C1, r'' 6(P4-2P5+P6) = (0,-6,0) vs (0,12,0).
  auto c = join_continuity(s);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0], Continuity::kC1);
  EXPECT_EQ(c[1], Continuity::kC1);
  // Same direction, double length after the join: G1.
  s.points[4] = s.points[3] + 2.0f * (s.points[3] - s.points[2]);
  // A kink at the second join: only C0.
  s.points[7] = {7, 1, 0};
  c = join_continuity(s);
  EXPECT_EQ(c[0], Continuity::kG1);
  EXPECT_EQ(c[1], Continuity::kC0);
  // Mirroring makes both C1.
  make_joins_c1(s);
  c = join_continuity(s);
  EXPECT_EQ(c[0], Continuity::kC1);
  EXPECT_EQ(c[1], Continuity::kC1);
  EXPECT_STREQ(to_string(Continuity::kG1), "G1");
}

TEST(BezierSpline, C1JoinIsNumericallyC1ButNotC2) {
  const CubicBezierSpline s = three_segments();
  const float h = 1e-3f;
  const glm::vec3 left = (spline_position(s, 1.0f) - spline_position(s, 1.0f - h)) / h;
  const glm::vec3 right = (spline_position(s, 1.0f + h) - spline_position(s, 1.0f)) / h;
  expect_near(left, right, 2e-2f);
  expect_near(left, {3, -3, 0}, 2e-2f);
  const glm::vec3 dd_left = spline_second_derivative(s, 1.0f - 1e-4f);
  const glm::vec3 dd_right = spline_second_derivative(s, 1.0f + 1e-4f);
  EXPECT_GT(glm::length(dd_left - dd_right), 10.0f);
}

const std::vector<glm::vec3> kDeBoor = {{0, 0, 0}, {1, 3, 0}, {3, 3, 1}, {4, 0, 2}, {6, -1, 0}, {7, 2, -1}};

TEST(BSpline, ABezierConversionGivesTheSamePoints) {
  const CubicBezierSpline b = bspline_to_bezier(kDeBoor);
  ASSERT_EQ(b.segment_count(), 3);
  // First join point by hand: (d0 + 4 d1 + d2) / 6.
  expect_near(b.points[0], (kDeBoor[0] + 4.0f * kDeBoor[1] + kDeBoor[2]) / 6.0f, 1e-6f);
  expect_near(b.points[1], (2.0f * kDeBoor[1] + kDeBoor[2]) / 3.0f, 1e-6f);
  for (int i = 0; i <= 30; ++i) {
    const float u = 3.0f * i / 30.0f;
    expect_near(bspline_position(kDeBoor, u), spline_position(b, u), 1e-5f);
    expect_near(bspline_derivative(kDeBoor, u), spline_derivative(b, u), 1e-4f);
  }
}

TEST(BSpline, ConvertedSplineIsC2AtEveryJoin) {
  const CubicBezierSpline b = bspline_to_bezier(kDeBoor);
  for (Continuity c : join_continuity(b)) EXPECT_EQ(c, Continuity::kC2);
  // And numerically: second differences either side of the join at u = 1 agree.
  const float h = 1e-2f;
  auto second = [&](float u) {
    return (spline_position(b, u + h) - 2.0f * spline_position(b, u) + spline_position(b, u - h)) / (h * h);
  };
  expect_near(second(1.0f - 2 * h), second(1.0f + 2 * h), 0.5f);  // O(h) apart for a C2 curve
  expect_near(spline_second_derivative(b, 1.0f - 1e-5f), spline_second_derivative(b, 1.0f + 1e-5f), 1e-3f);
}

TEST(BSpline, BasisSumsToOne) {
  for (float t : {0.0f, 0.25f, 0.6f, 1.0f}) {
    const glm::vec4 b = uniform_bspline_basis(t);
    EXPECT_NEAR(b.x + b.y + b.z + b.w, 1.0f, 1e-6f);
  }
  const glm::vec4 b0 = uniform_bspline_basis(0.0f);
  EXPECT_NEAR(b0.x, 1.0f / 6.0f, 1e-7f);
  EXPECT_NEAR(b0.y, 4.0f / 6.0f, 1e-7f);
}

TEST(Hermite, BasisEndConditions) {
  const glm::vec4 h0 = hermite_basis(0.0f), h1 = hermite_basis(1.0f);
  expect_near(glm::vec3(h0), {1, 0, 0}, 0.0f);
  EXPECT_EQ(h0.w, 0.0f);
  expect_near(glm::vec3(h1), {0, 1, 0}, 0.0f);
  EXPECT_EQ(h1.w, 0.0f);
  const glm::vec4 d0 = hermite_basis_derivative(0.0f), d1 = hermite_basis_derivative(1.0f);
  EXPECT_EQ(d0, glm::vec4(0, 0, 1, 0));
  EXPECT_EQ(d1, glm::vec4(0, 0, 0, 1));
  // At t = 1/2: (1/2, 1/2, 1/8, -1/8).
  EXPECT_EQ(hermite_basis(0.5f), glm::vec4(0.5f, 0.5f, 0.125f, -0.125f));
}

TEST(Hermite, SegmentEndpointAndTangentConditions) {
  const glm::vec3 p0(0, 0, 0), p1(4, 1, 2), m0(1, 5, 0), m1(-2, 0, 3);
  expect_near(hermite_point(p0, p1, m0, m1, 0.0f), p0, 1e-6f);
  expect_near(hermite_point(p0, p1, m0, m1, 1.0f), p1, 1e-6f);
  expect_near(hermite_tangent(p0, p1, m0, m1, 0.0f), m0, 1e-6f);
  expect_near(hermite_tangent(p0, p1, m0, m1, 1.0f), m1, 1e-6f);
  // The Hermite segment equals the Bézier segment (P0, P0 + m0/3, P1 - m1/3, P1).
  const std::vector<glm::vec3> bez = {p0, p0 + m0 / 3.0f, p1 - m1 / 3.0f, p1};
  expect_near(hermite_point(p0, p1, m0, m1, 0.3f), bezier_de_casteljau(bez, 0.3f), 1e-5f);
}

const std::vector<glm::vec3> kKeys = {{0, 0, 0}, {1, 2, 0}, {3, 3, 1}, {4, 1, 1}, {6, 0, 0}};

TEST(Tangents, CatmullRomByHand) {
  const auto m = catmull_rom_tangents(kKeys);
  expect_near(m[1], (kKeys[2] - kKeys[0]) / 2.0f, 1e-6f);
  expect_near(m[2], {1.5f, -0.5f, 0.5f}, 1e-6f);
  expect_near(m[0], kKeys[1] - kKeys[0], 1e-6f);
  expect_near(m[4], kKeys[4] - kKeys[3], 1e-6f);
}

TEST(Tangents, KochanekBartelsZeroEqualsCatmullRom) {
  const auto cr = catmull_rom_tangents(kKeys);
  const auto kb = kochanek_bartels_tangents(kKeys, Tcb{});
  for (std::size_t i = 0; i < kKeys.size(); ++i) {
    expect_near(kb[i].incoming, cr[i], 1e-6f);
    expect_near(kb[i].outgoing, cr[i], 1e-6f);
  }
}

TEST(Tangents, KochanekBartelsParameters) {
  const glm::vec3 a = kKeys[2] - kKeys[1], b = kKeys[3] - kKeys[2];
  // Tension 1: zero tangents. Bias 1: all weight on the incoming chord a. Continuity 1: outgoing = a,
  // incoming = b.
  EXPECT_EQ(kochanek_bartels_tangents(kKeys, {1, 0, 0})[2].outgoing, glm::vec3(0.0f));
  expect_near(kochanek_bartels_tangents(kKeys, {0, 0, 1})[2].outgoing, a, 1e-6f);
  const auto c = kochanek_bartels_tangents(kKeys, {0, 1, 0})[2];
  expect_near(c.outgoing, a, 1e-6f);
  expect_near(c.incoming, b, 1e-6f);
}

TEST(Tangents, CatmullRomSplinePassesThroughKeysC1) {
  const auto m = symmetric_tangents(catmull_rom_tangents(kKeys));
  for (std::size_t i = 0; i < kKeys.size(); ++i)
    expect_near(hermite_spline_position(kKeys, m, static_cast<float>(i)), kKeys[i], 1e-6f);
  const float h = 1e-3f;
  for (float u : {1.0f, 2.0f, 3.0f}) {
    const glm::vec3 left =
        (hermite_spline_position(kKeys, m, u) - hermite_spline_position(kKeys, m, u - h)) / h;
    const glm::vec3 right =
        (hermite_spline_position(kKeys, m, u + h) - hermite_spline_position(kKeys, m, u)) / h;
    expect_near(left, right, 2e-2f);
  }
  // As Bézier segments the joins report C1 (C2 is not expected from Catmull-Rom).
  std::vector<glm::vec3> t;
  for (const auto& k : m) t.push_back(k.outgoing);
  for (Continuity c : join_continuity(spline_from_hermite(kKeys, t))) EXPECT_GE(c, Continuity::kC1);
}

}  // namespace
}  // namespace glskin::math

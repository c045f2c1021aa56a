#pragma once
// Composite cubic Bézier spline: segment k uses points[3k .. 3k+3], neighbours share the join point
// points[3k]. The global parameter u runs over [0, segment_count]; segment k covers [k, k+1].
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "math/curve.hpp"

namespace glskin::math {

struct CubicBezierSpline {
  std::vector<glm::vec3> points;  // 3 * segment_count + 1
  int segment_count() const { return points.size() < 4 ? 0 : static_cast<int>((points.size() - 1) / 3); }
};

glm::vec3 spline_position(const CubicBezierSpline& spline, float u);
glm::vec3 spline_derivative(const CubicBezierSpline& spline, float u);         // dr/du
glm::vec3 spline_second_derivative(const CubicBezierSpline& spline, float u);  // d²r/du²
Curve to_curve(const CubicBezierSpline& spline);

// A C1 spline through anchors with the given tangents dr/du (the Hermite form of each segment):
// inner control points P0 + m0/3 and P1 - m1/3.
CubicBezierSpline spline_from_hermite(std::span<const glm::vec3> anchors,
                                      std::span<const glm::vec3> tangents);

// Makes every join C1 by mirroring: the control point after a join becomes 2 P_join - P_before.
void make_joins_c1(CubicBezierSpline& spline);

// The strongest continuity of a join, weakest first: C0 (shared point only), G1 (tangents parallel, same
// direction, lengths differ), C1 (first derivatives equal), C2 (second derivatives equal too).
enum class Continuity { kC0, kG1, kC1, kC2 };

// One entry per inner join (segment_count - 1). Vectors count as equal when they differ by at most
// relative_tolerance times the larger length (or absolutely when both are shorter than 1).
std::vector<Continuity> join_continuity(const CubicBezierSpline& spline, float relative_tolerance = 1e-4f);

const char* to_string(Continuity continuity);

}  // namespace glskin::math

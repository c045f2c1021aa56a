#include "math/bezier_spline.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "math/bezier.hpp"

namespace glskin::math {
namespace {

// The segment that holds u (clamped) and the local parameter in it.
std::span<const glm::vec3> locate(const CubicBezierSpline& spline, float u, float& local) {
  const int n = spline.segment_count();
  const float clamped = std::clamp(u, 0.0f, static_cast<float>(n));
  const int k = std::min(static_cast<int>(std::floor(clamped)), n - 1);
  local = clamped - static_cast<float>(k);
  return std::span<const glm::vec3>(spline.points).subspan(3 * k, 4);
}

bool nearly_equal(const glm::vec3& a, const glm::vec3& b, float relative_tolerance) {
  const float scale = std::max({1.0f, glm::length(a), glm::length(b)});
  return glm::length(a - b) <= relative_tolerance * scale;
}

}  // namespace

glm::vec3 spline_position(const CubicBezierSpline& spline, float u) {
  float t = 0.0f;
  const auto segment = locate(spline, u, t);
  return bezier_de_casteljau(segment, t);
}

glm::vec3 spline_derivative(const CubicBezierSpline& spline, float u) {
  float t = 0.0f;
  const auto segment = locate(spline, u, t);
  return bezier_derivative(segment, t);
}

glm::vec3 spline_second_derivative(const CubicBezierSpline& spline, float u) {
  float t = 0.0f;
  const auto p = locate(spline, u, t);
  // Cubic: r'' = 6 ((1-t)(P0 - 2 P1 + P2) + t (P1 - 2 P2 + P3)).
  return 6.0f * ((1.0f - t) * (p[0] - 2.0f * p[1] + p[2]) + t * (p[1] - 2.0f * p[2] + p[3]));
}

Curve to_curve(const CubicBezierSpline& spline) {
  return Curve{[spline](float u) { return spline_position(spline, u); },
               [spline](float u) { return spline_derivative(spline, u); },
               [spline](float u) { return spline_second_derivative(spline, u); }, 0.0f,
               static_cast<float>(spline.segment_count())};
}

CubicBezierSpline spline_from_hermite(std::span<const glm::vec3> anchors,
                                      std::span<const glm::vec3> tangents) {
  CubicBezierSpline spline;
  for (std::size_t i = 0; i + 1 < anchors.size(); ++i) {
    spline.points.push_back(anchors[i]);
    spline.points.push_back(anchors[i] + tangents[i] / 3.0f);
    spline.points.push_back(anchors[i + 1] - tangents[i + 1] / 3.0f);
  }
  if (!anchors.empty()) spline.points.push_back(anchors.back());
  return spline;
}

void make_joins_c1(CubicBezierSpline& spline) {
  for (int k = 1; k < spline.segment_count(); ++k) {
    const glm::vec3 join = spline.points[3 * k];
    spline.points[3 * k + 1] = 2.0f * join - spline.points[3 * k - 1];
  }
}

std::vector<Continuity> join_continuity(const CubicBezierSpline& spline, float relative_tolerance) {
  std::vector<Continuity> result;
  const auto& p = spline.points;
  for (int k = 1; k < spline.segment_count(); ++k) {
    const int j = 3 * k;
    // End of segment k-1 and start of segment k: r' = 3 (P3 - P2) and 3 (P1 - P0),
    // r'' = 6 (P1 - 2 P2 + P3) and 6 (P0 - 2 P1 + P2).
    const glm::vec3 d_left = 3.0f * (p[j] - p[j - 1]);
    const glm::vec3 d_right = 3.0f * (p[j + 1] - p[j]);
    const glm::vec3 dd_left = 6.0f * (p[j - 2] - 2.0f * p[j - 1] + p[j]);
    const glm::vec3 dd_right = 6.0f * (p[j] - 2.0f * p[j + 1] + p[j + 2]);
    Continuity c = Continuity::kC0;
    if (nearly_equal(d_left, d_right, relative_tolerance)) {
      c = nearly_equal(dd_left, dd_right, relative_tolerance) ? Continuity::kC2 : Continuity::kC1;
    } else {
      const float l = glm::length(d_left), r = glm::length(d_right);
      if (l > 0.0f && r > 0.0f && nearly_equal(d_left / l, d_right / r, relative_tolerance))
        c = Continuity::kG1;
    }
    result.push_back(c);
  }
  return result;
}

const char* to_string(Continuity continuity) {
  switch (continuity) {
    case Continuity::kC0:
      return "C0";
    case Continuity::kG1:
      return "G1";
    case Continuity::kC1:
      return "C1";
    case Continuity::kC2:
      return "C2";
  }
  return "?";
}

}  // namespace glskin::math

#include "math/bezier.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace glskin::math {

double binomial(int n, int k) {
  if (k < 0 || k > n) return 0.0;
  double c = 1.0;
  for (int j = 1; j <= k; ++j) c = c * (n - k + j) / j;
  return c;
}

float bernstein(int n, int i, float t) {
  return static_cast<float>(binomial(n, i) * std::pow(t, i) * std::pow(1.0 - t, n - i));
}

glm::vec3 bezier_bernstein(std::span<const glm::vec3> points, float t) {
  const int n = static_cast<int>(points.size()) - 1;
  glm::vec3 r(0.0f);
  for (int i = 0; i <= n; ++i) r += bernstein(n, i, t) * points[i];
  return r;
}

namespace {

// Control polygons up to this size are worked on the stack, so evaluating a curve allocates nothing.
constexpr std::size_t kStackPoints = 16;

// de Casteljau on b[0..n): level k replaces b_i by (1-t) b_i + t b_{i+1}; after n-1 levels b_0 is the point.
glm::vec3 de_casteljau_in_place(glm::vec3* b, std::size_t n, float t) {
  for (std::size_t level = 1; level < n; ++level)
    for (std::size_t i = 0; i + level < n; ++i) b[i] = (1.0f - t) * b[i] + t * b[i + 1];
  return b[0];
}

}  // namespace

glm::vec3 bezier_de_casteljau(std::span<const glm::vec3> points, float t) {
  if (points.size() <= kStackPoints) {
    std::array<glm::vec3, kStackPoints> b;
    std::copy(points.begin(), points.end(), b.begin());
    return de_casteljau_in_place(b.data(), points.size(), t);
  }
  std::vector<glm::vec3> b(points.begin(), points.end());
  return de_casteljau_in_place(b.data(), b.size(), t);
}

std::vector<glm::vec3> bezier_derivative_points(std::span<const glm::vec3> points) {
  std::vector<glm::vec3> d;
  const float n = static_cast<float>(points.size()) - 1.0f;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) d.push_back(n * (points[i + 1] - points[i]));
  return d;
}

glm::vec3 bezier_derivative(std::span<const glm::vec3> points, float t) {
  if (points.size() < 2) return glm::vec3(0.0f);
  const std::size_t n = points.size() - 1;
  if (n <= kStackPoints) {
    std::array<glm::vec3, kStackPoints> d;
    for (std::size_t i = 0; i < n; ++i) d[i] = static_cast<float>(n) * (points[i + 1] - points[i]);
    return de_casteljau_in_place(d.data(), n, t);
  }
  std::vector<glm::vec3> d = bezier_derivative_points(points);
  return de_casteljau_in_place(d.data(), d.size(), t);
}

Curve bezier_curve(std::vector<glm::vec3> points) {
  // r'' is the derivative curve's derivative: its control points are computed once here.
  std::vector<glm::vec3> first = bezier_derivative_points(points);
  return Curve{[points](float t) { return bezier_de_casteljau(points, t); },
               [points](float t) { return bezier_derivative(points, t); },
               [first](float t) { return bezier_derivative(first, t); }, 0.0f, 1.0f};
}

}  // namespace glskin::math

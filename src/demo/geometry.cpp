#include "demo/geometry.hpp"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

namespace glskin::demo {
namespace {

constexpr float kTwoPi = glm::two_pi<float>();

// Any unit vector perpendicular to the unit vector d.
glm::vec3 any_perpendicular(const glm::vec3& d) {
  const glm::vec3 hint = std::abs(d.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  return glm::normalize(glm::cross(d, hint));
}

void add_triangle(scene::Primitive& p, uint32_t a, uint32_t b, uint32_t c) {
  p.indices.push_back(a);
  p.indices.push_back(b);
  p.indices.push_back(c);
}

void add_vertex(scene::Primitive& p, const glm::vec3& position, const glm::vec3& normal) {
  p.positions.push_back(position);
  p.normals.push_back(normal);
}

// A disc of `sides` around centre facing `normal`, its rim at centre + radius (cos a · u + sin a · v).
void add_disc(scene::Primitive& p, const glm::vec3& centre, const glm::vec3& normal, const glm::vec3& u,
              const glm::vec3& v, float radius, int sides) {
  const auto base = static_cast<uint32_t>(p.positions.size());
  add_vertex(p, centre, normal);
  for (int s = 0; s < sides; ++s) {
    const float a = kTwoPi * static_cast<float>(s) / static_cast<float>(sides);
    add_vertex(p, centre + radius * (std::cos(a) * u + std::sin(a) * v), normal);
  }
  // Counter-clockwise seen from the side the normal points to.
  const bool flip = glm::dot(glm::cross(u, v), normal) < 0.0f;
  for (int s = 0; s < sides; ++s) {
    const uint32_t r0 = base + 1 + static_cast<uint32_t>(s);
    const uint32_t r1 = base + 1 + static_cast<uint32_t>((s + 1) % sides);
    if (flip) {
      add_triangle(p, base, r1, r0);
    } else {
      add_triangle(p, base, r0, r1);
    }
  }
}

}  // namespace

scene::Primitive tube(std::span<const glm::vec3> input, const TubeOptions& options) {
  scene::Primitive p;
  // Coincident neighbours have no direction: drop them.
  std::vector<glm::vec3> points;
  for (const glm::vec3& q : input)
    if (points.empty() || glm::distance(points.back(), q) > 1e-6f) points.push_back(q);
  if (options.closed && points.size() > 2 && glm::distance(points.front(), points.back()) < 1e-6f)
    points.pop_back();
  const size_t n = points.size();
  if (n < 2 || options.sides < 3) return p;
  const bool closed = options.closed && n > 2;
  const int sides = options.sides;

  // Direction at each point: the mean of the adjacent segments' directions.
  std::vector<glm::vec3> direction(n);
  for (size_t i = 0; i < n; ++i) {
    const bool has_prev = i > 0 || closed;
    const bool has_next = i + 1 < n || closed;
    glm::vec3 d(0.0f);
    if (has_prev) d += glm::normalize(points[i] - points[(i + n - 1) % n]);
    if (has_next) d += glm::normalize(points[(i + 1) % n] - points[i]);
    direction[i] =
        glm::length(d) > 1e-6f ? glm::normalize(d) : glm::normalize(points[(i + 1) % n] - points[i]);
  }

  // Parallel transport: each ring's u is the previous u made perpendicular to the new direction.
  glm::vec3 u = any_perpendicular(direction[0]);
  std::vector<glm::vec3> us(n);
  for (size_t i = 0; i < n; ++i) {
    const glm::vec3 projected = u - glm::dot(u, direction[i]) * direction[i];
    u = glm::length(projected) > 1e-6f ? glm::normalize(projected) : any_perpendicular(direction[i]);
    us[i] = u;
  }

  p.positions.reserve(n * static_cast<size_t>(sides) + 2 * static_cast<size_t>(sides + 1));
  for (size_t i = 0; i < n; ++i) {
    const glm::vec3 v = glm::cross(direction[i], us[i]);
    for (int s = 0; s < sides; ++s) {
      const float a = kTwoPi * static_cast<float>(s) / static_cast<float>(sides);
      const glm::vec3 radial = std::cos(a) * us[i] + std::sin(a) * v;
      add_vertex(p, points[i] + options.radius * radial, radial);
    }
  }
  const size_t segments = closed ? n : n - 1;
  for (size_t i = 0; i < segments; ++i) {
    const auto r0 = static_cast<uint32_t>(i * sides);
    const auto r1 = static_cast<uint32_t>(((i + 1) % n) * sides);
    for (int s = 0; s < sides; ++s) {
      const auto s0 = static_cast<uint32_t>(s);
      const auto s1 = static_cast<uint32_t>((s + 1) % sides);
      // radial(a) = cos a u + sin a v with v = d × u turns counter-clockwise about d; seen from
      // outside, (ring i, s) → (ring i, s+1) → (ring i+1, s) is counter-clockwise.
      add_triangle(p, r0 + s0, r0 + s1, r1 + s0);
      add_triangle(p, r0 + s1, r1 + s1, r1 + s0);
    }
  }
  if (!closed && options.caps) {
    add_disc(p, points[0], -direction[0], us[0], glm::cross(direction[0], us[0]), options.radius, sides);
    add_disc(p, points[n - 1], direction[n - 1], us[n - 1], glm::cross(direction[n - 1], us[n - 1]),
             options.radius, sides);
  }
  return p;
}

scene::Primitive ribbon(std::span<const glm::vec3> points, std::span<const glm::vec3> side, bool back) {
  scene::Primitive p;
  const size_t n = std::min(points.size(), side.size());
  if (n < 2) return p;
  for (size_t i = 0; i < n; ++i) {
    const glm::vec3 tangent = points[std::min(i + 1, n - 1)] - points[i > 0 ? i - 1 : 0];
    glm::vec3 normal = glm::cross(tangent, side[i]);
    normal = glm::length(normal) > 1e-9f ? glm::normalize(normal) : glm::vec3(0, 0, 1);
    if (back) normal = -normal;
    add_vertex(p, points[i] - side[i], normal);
    add_vertex(p, points[i] + side[i], normal);
  }
  for (size_t i = 0; i + 1 < n; ++i) {
    const auto a = static_cast<uint32_t>(2 * i);  // a: -side at i, a+1: +side at i, a+2, a+3 at i+1
    // Front (normal = tangent × side): (−side_i, −side_i+1, +side_i) is counter-clockwise about it.
    if (back) {
      add_triangle(p, a, a + 1, a + 2);
      add_triangle(p, a + 1, a + 3, a + 2);
    } else {
      add_triangle(p, a, a + 2, a + 1);
      add_triangle(p, a + 1, a + 2, a + 3);
    }
  }
  return p;
}

scene::Primitive sphere(const glm::vec3& centre, float radius, int slices, int stacks) {
  scene::Primitive p;
  slices = std::max(slices, 3);
  stacks = std::max(stacks, 2);
  for (int j = 0; j <= stacks; ++j) {
    const float polar = glm::pi<float>() * static_cast<float>(j) / static_cast<float>(stacks);
    for (int i = 0; i <= slices; ++i) {
      const float azimuth = kTwoPi * static_cast<float>(i) / static_cast<float>(slices);
      const glm::vec3 n(std::sin(polar) * std::cos(azimuth), std::cos(polar),
                        -std::sin(polar) * std::sin(azimuth));
      add_vertex(p, centre + radius * n, n);
    }
  }
  const auto row = static_cast<uint32_t>(slices + 1);
  for (int j = 0; j < stacks; ++j)
    for (int i = 0; i < slices; ++i) {
      const auto a = static_cast<uint32_t>(j) * row + static_cast<uint32_t>(i);
      // Azimuth runs counter-clockwise seen from above (+Y), polar downwards: outside is CCW as below.
      // The pole rows are single points: their quads are one triangle each.
      if (j > 0) add_triangle(p, a, a + row, a + 1);
      if (j + 1 < stacks) add_triangle(p, a + 1, a + row, a + row + 1);
    }
  return p;
}

scene::Primitive arrow(const glm::vec3& from, const glm::vec3& to, float shaft_radius, float head_length,
                       int sides) {
  scene::Primitive p;
  const float length = glm::distance(from, to);
  if (length < 1e-6f) return p;
  sides = std::max(sides, 3);
  const glm::vec3 d = (to - from) / length;
  head_length = std::min(head_length, length);
  const glm::vec3 head_base = to - head_length * d;
  if (length - head_length > 1e-6f) {
    const glm::vec3 shaft[2] = {from, head_base};
    p = tube(shaft, {shaft_radius, sides, false, true});
  }
  // Cone: a ring at the head's base, each side with its own tip vertex so normals are smooth around
  // and the tip does not average to a single direction.
  const float head_radius = 2.2f * shaft_radius;
  const glm::vec3 u = any_perpendicular(d);
  const glm::vec3 v = glm::cross(d, u);
  const float slope = head_radius / head_length;  // the cone normal leans forward by this much
  const auto base = static_cast<uint32_t>(p.positions.size());
  for (int s = 0; s < sides; ++s) {
    const float a = kTwoPi * static_cast<float>(s) / static_cast<float>(sides);
    const float a_mid = kTwoPi * (static_cast<float>(s) + 0.5f) / static_cast<float>(sides);
    const glm::vec3 radial = std::cos(a) * u + std::sin(a) * v;
    const glm::vec3 radial_mid = std::cos(a_mid) * u + std::sin(a_mid) * v;
    add_vertex(p, head_base + head_radius * radial, glm::normalize(radial + slope * d));
    add_vertex(p, to, glm::normalize(radial_mid + slope * d));
  }
  for (int s = 0; s < sides; ++s) {
    const uint32_t r0 = base + 2 * static_cast<uint32_t>(s);
    const uint32_t r1 = base + 2 * static_cast<uint32_t>((s + 1) % sides);
    add_triangle(p, r0, r1, r0 + 1);
  }
  add_disc(p, head_base, -d, u, v, head_radius, sides);
  return p;
}

scene::Primitive panel(const glm::vec2& min, const glm::vec2& max, float z) {
  scene::Primitive p;
  const glm::vec3 n(0, 0, 1);
  add_vertex(p, {min.x, min.y, z}, n);
  add_vertex(p, {max.x, min.y, z}, n);
  add_vertex(p, {max.x, max.y, z}, n);
  add_vertex(p, {min.x, max.y, z}, n);
  add_triangle(p, 0, 1, 2);
  add_triangle(p, 0, 2, 3);
  return p;
}

scene::Primitive paper_plane() {
  scene::Primitive p;
  const auto flat = [&p](const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    const auto base = static_cast<uint32_t>(p.positions.size());
    add_vertex(p, a, n);
    add_vertex(p, b, n);
    add_vertex(p, c, n);
    add_triangle(p, base, base + 1, base + 2);
  };
  const glm::vec3 nose(0.0f, 0.0f, 0.55f);
  const glm::vec3 tail(0.0f, 0.0f, -0.45f);
  const glm::vec3 keel(0.0f, -0.12f, -0.35f);
  const glm::vec3 wing_left(-0.45f, 0.04f, -0.45f), wing_right(0.45f, 0.04f, -0.45f);
  const glm::vec3 fin_top(0.0f, 0.28f, -0.5f), fin_front(0.0f, 0.0f, -0.1f);
  flat(nose, wing_right, tail);    // right wing, top faces +Y
  flat(nose, tail, wing_left);     // left wing
  flat(nose, keel, tail);          // keel, a vertical fold under the body
  flat(fin_front, tail, fin_top);  // tail fin
  return p;
}

void append(scene::Primitive& a, const scene::Primitive& b) {
  const auto offset = static_cast<uint32_t>(a.positions.size());
  a.positions.insert(a.positions.end(), b.positions.begin(), b.positions.end());
  a.normals.insert(a.normals.end(), b.normals.begin(), b.normals.end());
  for (uint32_t i : b.indices) a.indices.push_back(offset + i);
}

void transform(scene::Primitive& primitive, const glm::mat4& matrix) {
  const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(matrix)));
  for (glm::vec3& q : primitive.positions) q = glm::vec3(matrix * glm::vec4(q, 1.0f));
  for (glm::vec3& n : primitive.normals) {
    const glm::vec3 m = normal_matrix * n;
    n = glm::length(m) > 0.0f ? glm::normalize(m) : m;
  }
}

}  // namespace glskin::demo

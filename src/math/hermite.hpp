#pragma once
// Cubic Hermite segments and the tangent rules for key sequences (Catmull-Rom, Kochanek-Bartels).
#include <span>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "math/curve.hpp"

namespace glskin::math {

// Hermite basis at t in [0,1], as (H0, H1, H2, H3) weighting (p0, p1, m0, m1):
// H0 = 2t³-3t²+1, H1 = -2t³+3t², H2 = t³-2t²+t, H3 = t³-t².
glm::vec4 hermite_basis(float t);
glm::vec4 hermite_basis_derivative(float t);         // dH/dt
glm::vec4 hermite_basis_second_derivative(float t);  // d²H/dt²

// r(t) = H0 p0 + H1 p1 + H2 m0 + H3 m1: r(0) = p0, r(1) = p1, r'(0) = m0, r'(1) = m1.
glm::vec3 hermite_point(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& m0, const glm::vec3& m1,
                        float t);
glm::vec3 hermite_tangent(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& m0, const glm::vec3& m1,
                          float t);

// The two tangents at a key: incoming ends the segment before the key, outgoing starts the one after.
// They differ only for Kochanek-Bartels with continuity != 0.
struct KeyTangents {
  glm::vec3 incoming{0.0f};
  glm::vec3 outgoing{0.0f};
};

// Catmull-Rom: m_i = (p_{i+1} - p_{i-1}) / 2 with keys at unit parameter spacing. At the ends the missing
// neighbour is the mirrored one (p_{-1} = 2 p_0 - p_1), which gives m_0 = p_1 - p_0.
std::vector<glm::vec3> catmull_rom_tangents(std::span<const glm::vec3> keys);

// Kochanek-Bartels tension, continuity, bias (all 0: Catmull-Rom).
struct Tcb {
  float tension = 0.0f;
  float continuity = 0.0f;
  float bias = 0.0f;
};

// Kochanek & Bartels 1984, with a = p_i - p_{i-1}, b = p_{i+1} - p_i:
// outgoing = (1-t)(1+b)(1+c)/2 a + (1-t)(1-b)(1-c)/2 b,
// incoming = (1-t)(1+b)(1-c)/2 a + (1-t)(1-b)(1+c)/2 b; the ends mirror as in Catmull-Rom.
std::vector<KeyTangents> kochanek_bartels_tangents(std::span<const glm::vec3> keys, const Tcb& tcb);

// The Hermite spline through keys (segment i from key i to i+1 over u in [i, i+1]).
glm::vec3 hermite_spline_position(std::span<const glm::vec3> keys, std::span<const KeyTangents> tangents,
                                  float u);
glm::vec3 hermite_spline_derivative(std::span<const glm::vec3> keys, std::span<const KeyTangents> tangents,
                                    float u);
Curve hermite_spline_curve(std::span<const glm::vec3> keys, std::span<const KeyTangents> tangents);

// Both tangents equal: the form of Catmull-Rom tangents.
std::vector<KeyTangents> symmetric_tangents(std::span<const glm::vec3> tangents);

}  // namespace glskin::math

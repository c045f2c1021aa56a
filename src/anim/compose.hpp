// Local and world matrix arithmetic for the evaluator, written out for speed.
#pragma once

#include "scene/asset.hpp"

#include <glm/glm.hpp>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace glskin::anim {

// T * R * S as one matrix without three mat4 products: the rotation's columns scaled by the scale,
// the translation in column 3. The rotation uses s = 2 / |q|², so a slightly non-unit quaternion
// still gives a pure rotation (the standard quaternion-to-matrix formula), products formed as
// (q_i q_j) s, as the SSE form below does too. The scalar form is the reference.
inline glm::mat4 compose_trs_scalar(const scene::Transform& t) {
  const glm::quat& q = t.rotation;
  const float n = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
  const float s = n > 0.0f ? 2.0f / n : 0.0f;
  const float xx = q.x * q.x * s, yy = q.y * q.y * s, zz = q.z * q.z * s;
  const float xy = q.x * q.y * s, xz = q.x * q.z * s, yz = q.y * q.z * s;
  const float wx = q.w * q.x * s, wy = q.w * q.y * s, wz = q.w * q.z * s;
  glm::mat4 m;
  m[0] = glm::vec4((1.0f - (yy + zz)) * t.scale.x, (xy + wz) * t.scale.x, (xz - wy) * t.scale.x, 0.0f);
  m[1] = glm::vec4((xy - wz) * t.scale.y, (1.0f - (xx + zz)) * t.scale.y, (yz + wx) * t.scale.y, 0.0f);
  m[2] = glm::vec4((xz + wy) * t.scale.z, (yz - wx) * t.scale.z, (1.0f - (xx + yy)) * t.scale.z, 0.0f);
  m[3] = glm::vec4(t.translation, 1.0f);
  return m;
}

#if defined(__SSE2__)
namespace detail {
template <int X, int Y, int Z, int W>
inline __m128 shuffle(__m128 v) {
  return _mm_shuffle_ps(v, v, _MM_SHUFFLE(W, Z, Y, X));
}
// Column c of the rotation: e_c − sign_c ⊙ (P + Q ⊙ sign_q) as in the scalar form, lane 3 zeroed.
inline __m128 rotation_column(__m128 p, __m128 q, __m128 q_sign, __m128 diag_sign, __m128 diag) {
  const __m128 sum = _mm_add_ps(p, _mm_xor_ps(q, q_sign));
  return _mm_add_ps(_mm_xor_ps(sum, diag_sign), diag);
}
}  // namespace detail

namespace detail {
// The three columns of R·S (lane 3 zero), as compose_trs_scalar computes them.
inline void trs_columns(const scene::Transform& t, __m128& c0, __m128& c1, __m128& c2) {
  const glm::quat& r = t.rotation;
  const float n = r.x * r.x + r.y * r.y + r.z * r.z + r.w * r.w;
  const float s = n > 0.0f ? 2.0f / n : 0.0f;
  const __m128 q = _mm_loadu_ps(&r.x);  // x y z w
  const __m128 ss = _mm_set1_ps(s);
  const __m128 neg0 = _mm_castsi128_ps(_mm_set_epi32(0, 0, 0, static_cast<int>(0x80000000u)));
  const __m128 neg1 = _mm_castsi128_ps(_mm_set_epi32(0, 0, static_cast<int>(0x80000000u), 0));
  const __m128 neg2 = _mm_castsi128_ps(_mm_set_epi32(0, static_cast<int>(0x80000000u), 0, 0));
  const __m128 xyz = _mm_castsi128_ps(_mm_set_epi32(0, -1, -1, -1));
  // col0 = (1 − (yy + zz), xy + wz, xz − wy): P = (yy, xy, xz), Q = (zz, wz, wy).
  c0 = rotation_column(_mm_mul_ps(_mm_mul_ps(shuffle<1, 0, 0, 3>(q), shuffle<1, 1, 2, 3>(q)), ss),
                       _mm_mul_ps(_mm_mul_ps(shuffle<2, 3, 3, 3>(q), shuffle<2, 2, 1, 3>(q)), ss), neg2, neg0,
                       _mm_set_ps(0, 0, 0, 1));
  // col1 = (xy − wz, 1 − (xx + zz), yz + wx): P = (xy, xx, yz), Q = (wz, zz, wx).
  c1 = rotation_column(_mm_mul_ps(_mm_mul_ps(shuffle<0, 0, 1, 3>(q), shuffle<1, 0, 2, 3>(q)), ss),
                       _mm_mul_ps(_mm_mul_ps(shuffle<3, 2, 3, 3>(q), shuffle<2, 2, 0, 3>(q)), ss), neg0, neg1,
                       _mm_set_ps(0, 0, 1, 0));
  // col2 = (xz + wy, yz − wx, 1 − (xx + yy)): P = (xz, yz, xx), Q = (wy, wx, yy).
  c2 = rotation_column(_mm_mul_ps(_mm_mul_ps(shuffle<0, 1, 0, 3>(q), shuffle<2, 2, 0, 3>(q)), ss),
                       _mm_mul_ps(_mm_mul_ps(shuffle<3, 3, 1, 3>(q), shuffle<1, 0, 1, 3>(q)), ss), neg1, neg2,
                       _mm_set_ps(0, 1, 0, 0));
  c0 = _mm_and_ps(_mm_mul_ps(c0, _mm_set1_ps(t.scale.x)), xyz);
  c1 = _mm_and_ps(_mm_mul_ps(c1, _mm_set1_ps(t.scale.y)), xyz);
  c2 = _mm_and_ps(_mm_mul_ps(c2, _mm_set1_ps(t.scale.z)), xyz);
}
}  // namespace detail

// The same with SSE: each rotation column from lane-shuffled products (q_i q_j) s. Equal to
// compose_trs_scalar up to the sign of zeros (tests/anim test_compose).
inline glm::mat4 compose_trs(const scene::Transform& t) {
  __m128 c0, c1, c2;
  detail::trs_columns(t, c0, c1, c2);
  glm::mat4 m;
  float* pm = &m[0][0];
  _mm_storeu_ps(pm, c0);
  _mm_storeu_ps(pm + 4, c1);
  _mm_storeu_ps(pm + 8, c2);
  m[3] = glm::vec4(t.translation, 1.0f);
  return m;
}
#else
inline glm::mat4 compose_trs(const scene::Transform& t) {
  return compose_trs_scalar(t);
}
#endif

// a × b for affine matrices (bottom row 0 0 0 1), as glTF node and inverse-bind matrices are
// (glTF 2.0, 5.25: a node matrix must be decomposable to TRS): 36 multiplies instead of 64. The
// bottom row of the result is set to 0 0 0 1 exactly. The scalar form is the reference.
inline glm::mat4 affine_mul_scalar(const glm::mat4& a, const glm::mat4& b) {
  const glm::vec3 a0(a[0]), a1(a[1]), a2(a[2]), a3(a[3]);
  glm::mat4 r;
  for (int c = 0; c < 3; ++c) r[c] = glm::vec4(a0 * b[c].x + a1 * b[c].y + a2 * b[c].z, 0.0f);
  r[3] = glm::vec4(a0 * b[3].x + a1 * b[3].y + a2 * b[3].z + a3, 1.0f);
  return r;
}

#if defined(__SSE2__)
// The same with one SSE register per column: the products and sums in the same order as the scalar
// form (x86-64 without -mfma has no fused multiply-add), so the results are bit for bit equal
// (tests/anim test_compose checks it); the w lane is masked to 0, and 1 for column 3.
inline glm::mat4 affine_mul(const glm::mat4& a, const glm::mat4& b) {
  const __m128 xyz = _mm_castsi128_ps(_mm_set_epi32(0, -1, -1, -1));
  const __m128 w_one = _mm_set_ps(1.0f, 0.0f, 0.0f, 0.0f);
  const float* pa = &a[0][0];
  const float* pb = &b[0][0];
  const __m128 a0 = _mm_loadu_ps(pa), a1 = _mm_loadu_ps(pa + 4), a2 = _mm_loadu_ps(pa + 8),
               a3 = _mm_loadu_ps(pa + 12);
  glm::mat4 r;
  float* pr = &r[0][0];
  for (int c = 0; c < 4; ++c) {
    const float* bc = pb + 4 * c;
    __m128 sum =
        _mm_add_ps(_mm_add_ps(_mm_mul_ps(a0, _mm_set1_ps(bc[0])), _mm_mul_ps(a1, _mm_set1_ps(bc[1]))),
                   _mm_mul_ps(a2, _mm_set1_ps(bc[2])));
    if (c == 3) sum = _mm_add_ps(sum, a3);
    sum = _mm_and_ps(sum, xyz);
    if (c == 3) sum = _mm_or_ps(sum, w_one);
    _mm_storeu_ps(pr + 4 * c, sum);
  }
  return r;
}

// parent × compose_trs(t) without storing the local matrix: its columns stay in registers and are
// broadcast from there. Equal to affine_mul(parent, compose_trs(t)) (same operations, same order).
inline void world_from_parent(const glm::mat4& parent, const scene::Transform& t, glm::mat4& out) {
  using detail::shuffle;
  const __m128 xyz = _mm_castsi128_ps(_mm_set_epi32(0, -1, -1, -1));
  __m128 c[3];
  detail::trs_columns(t, c[0], c[1], c[2]);
  const float* pa = &parent[0][0];
  const __m128 a0 = _mm_loadu_ps(pa), a1 = _mm_loadu_ps(pa + 4), a2 = _mm_loadu_ps(pa + 8),
               a3 = _mm_loadu_ps(pa + 12);
  float* po = &out[0][0];
  for (int k = 0; k < 3; ++k) {
    const __m128 sum = _mm_add_ps(
        _mm_add_ps(_mm_mul_ps(a0, shuffle<0, 0, 0, 0>(c[k])), _mm_mul_ps(a1, shuffle<1, 1, 1, 1>(c[k]))),
        _mm_mul_ps(a2, shuffle<2, 2, 2, 2>(c[k])));
    _mm_storeu_ps(po + 4 * k, _mm_and_ps(sum, xyz));
  }
  const __m128 sum = _mm_add_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(a0, _mm_set1_ps(t.translation.x)),
                                                      _mm_mul_ps(a1, _mm_set1_ps(t.translation.y))),
                                           _mm_mul_ps(a2, _mm_set1_ps(t.translation.z))),
                                a3);
  _mm_storeu_ps(po + 12, _mm_or_ps(_mm_and_ps(sum, xyz), _mm_set_ps(1.0f, 0.0f, 0.0f, 0.0f)));
}
#else
inline glm::mat4 affine_mul(const glm::mat4& a, const glm::mat4& b) {
  return affine_mul_scalar(a, b);
}
inline void world_from_parent(const glm::mat4& parent, const scene::Transform& t, glm::mat4& out) {
  out = affine_mul(parent, compose_trs(t));
}
#endif

}  // namespace glskin::anim

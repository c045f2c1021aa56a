// Small vector helpers shared by the CPU skinning kernels (lbs.cpp, dqs.cpp); internal to src/skin.
// The SSE versions perform the same IEEE operations in the same order as the glm code they stand
// for (no FMA), so the SIMD and scalar paths give the same results.
#pragma once

#include <glm/glm.hpp>

#include <cmath>
#include <limits>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace glskin::skin::detail {

// The inverse-transpose of m's upper 3×3 applied to n, up to a positive factor: the cofactor matrix
// (columns c1×c2, c2×c0, c0×c1 equal det · M⁻ᵀ), sign-corrected by det so mirrored joints keep
// normals outward, then normalized (a zero result stays zero).
inline glm::vec3 transform_normal(const glm::mat4& m, const glm::vec3& n) {
  const glm::vec3 c0(m[0]), c1(m[1]), c2(m[2]);
  const glm::vec3 x = glm::cross(c1, c2), y = glm::cross(c2, c0), z = glm::cross(c0, c1);
  glm::vec3 r = x * n.x + y * n.y + z * n.z;
  if (glm::dot(c0, x) < 0.0f) r = -r;
  const float len = glm::length(r);
  return len > 0.0f ? r / len : r;
}

#if defined(__SSE2__)
inline __m128 yzx(__m128 a) {
  return _mm_shuffle_ps(a, a, _MM_SHUFFLE(3, 0, 2, 1));
}
inline __m128 zxy(__m128 a) {
  return _mm_shuffle_ps(a, a, _MM_SHUFFLE(3, 1, 0, 2));
}

// glm::cross: (a.y b.z − b.y a.z, a.z b.x − b.z a.x, a.x b.y − b.x a.y); lane 3 is 0 for finite input.
inline __m128 cross3(__m128 a, __m128 b) {
  return _mm_sub_ps(_mm_mul_ps(yzx(a), zxy(b)), _mm_mul_ps(yzx(b), zxy(a)));
}

// As cross3, from operands already shuffled (the cofactor step shuffles each column once, not twice).
inline __m128 cross3_shuffled(__m128 a_yzx, __m128 a_zxy, __m128 b_yzx, __m128 b_zxy) {
  return _mm_sub_ps(_mm_mul_ps(a_yzx, b_zxy), _mm_mul_ps(b_yzx, a_zxy));
}

inline float dot3(__m128 a, __m128 b) {  // (x x' + y y') + z z', as glm::dot
  const __m128 m = _mm_mul_ps(a, b);
  return _mm_cvtss_f32(_mm_add_ss(_mm_add_ss(m, _mm_shuffle_ps(m, m, _MM_SHUFFLE(1, 1, 1, 1))),
                                  _mm_shuffle_ps(m, m, _MM_SHUFFLE(2, 2, 2, 2))));
}

inline float dot4(__m128 a, __m128 b) {
  const __m128 m = _mm_mul_ps(a, b);
  return dot3(a, b) + _mm_cvtss_f32(_mm_shuffle_ps(m, m, _MM_SHUFFLE(3, 3, 3, 3)));
}

inline void store3(float* out, __m128 v) {
  _mm_storel_pi(reinterpret_cast<__m64*>(out), v);
  _mm_store_ss(out + 2, _mm_shuffle_ps(v, v, _MM_SHUFFLE(2, 2, 2, 2)));
}

// v / |v| (lanes 0..2; lane 3 is carried along), a zero vector stays zero: the length is raised to
// the smallest denormal, which changes no nonzero length and turns 0 / 0 into 0 / tiny = 0. Same
// result as `len > 0 ? v / len : v`, without the branch (and _mm_sqrt_ss skips libm's errno check).
inline __m128 normalize3(__m128 v) {
  const __m128 m = _mm_mul_ps(v, v);
  const __m128 sum = _mm_add_ss(_mm_add_ss(m, _mm_shuffle_ps(m, m, _MM_SHUFFLE(1, 1, 1, 1))),
                                _mm_shuffle_ps(m, m, _MM_SHUFFLE(2, 2, 2, 2)));
  const __m128 len = _mm_max_ss(_mm_sqrt_ss(sum), _mm_set_ss(std::numeric_limits<float>::denorm_min()));
  return _mm_div_ps(v, _mm_shuffle_ps(len, len, _MM_SHUFFLE(0, 0, 0, 0)));
}

// c0 · x + c1 · y + c2 · z + c3 · w for the broadcast scalars: ((c0 x + c1 y) + c2 z) + c3, as glm.
inline __m128 combine(const __m128 c[4], float x, float y, float z) {
  return _mm_add_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(c[0], _mm_set1_ps(x)), _mm_mul_ps(c[1], _mm_set1_ps(y))),
                               _mm_mul_ps(c[2], _mm_set1_ps(z))),
                    c[3]);
}

// True when every joint index is below `size`, so the fast kernel needs no check per influence.
// The saturating difference index − (size − 1) is nonzero exactly for an index ≥ size; eight
// indices (two vertices) per step, about one instruction per vertex.
inline bool joints_below(const std::vector<glm::u16vec4>& joints, size_t size) {
  if (size == 0) return joints.empty();
  if (size > 0xFFFF) return true;
  const __m128i limit = _mm_set1_epi16(static_cast<short>(size - 1));
  const glm::u16vec4* j = joints.data();
  const size_t n = joints.size();
  __m128i over = _mm_setzero_si128();
  size_t v = 0;
  for (; v + 2 <= n; v += 2)
    over =
        _mm_or_si128(over, _mm_subs_epu16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(j + v)), limit));
  if (v < n)
    over =
        _mm_or_si128(over, _mm_subs_epu16(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(j + v)), limit));
  return _mm_movemask_epi8(_mm_cmpeq_epi8(over, _mm_setzero_si128())) == 0xFFFF;
}

// transform_normal with the matrix's columns in registers.
inline __m128 transform_normal(const __m128 c[4], float nx, float ny, float nz) {
  const __m128 c0_yzx = yzx(c[0]), c0_zxy = zxy(c[0]);
  const __m128 c1_yzx = yzx(c[1]), c1_zxy = zxy(c[1]);
  const __m128 c2_yzx = yzx(c[2]), c2_zxy = zxy(c[2]);
  const __m128 x = cross3_shuffled(c1_yzx, c1_zxy, c2_yzx, c2_zxy);
  const __m128 y = cross3_shuffled(c2_yzx, c2_zxy, c0_yzx, c0_zxy);
  const __m128 z = cross3_shuffled(c0_yzx, c0_zxy, c1_yzx, c1_zxy);
  const __m128 r = _mm_add_ps(_mm_add_ps(_mm_mul_ps(x, _mm_set1_ps(nx)), _mm_mul_ps(y, _mm_set1_ps(ny))),
                              _mm_mul_ps(z, _mm_set1_ps(nz)));
  // |r|² and det = c0 · (c1 × c2) in one horizontal sum: lanes (rr.x + rr.z) + (rr.y + rr.w) and the same
  // for det (lane 3 of both products is 0: affine columns, cross products of them). The length gets det's
  // sign (a mirrored matrix flips the normal), raised to the smallest denormal so that 0 stays 0.
  const __m128 rr = _mm_mul_ps(r, r), dd = _mm_mul_ps(c[0], x);
  const __m128 s = _mm_add_ps(_mm_unpacklo_ps(rr, dd), _mm_unpackhi_ps(rr, dd));  // rr.x+rr.z, dd.x+dd.z, ...
  const __m128 sums = _mm_add_ps(s, _mm_movehl_ps(s, s));                         // |r|², det, ...
  const __m128 len = _mm_max_ss(_mm_sqrt_ss(sums), _mm_set_ss(std::numeric_limits<float>::denorm_min()));
  const __m128 det_sign = _mm_and_ps(_mm_shuffle_ps(sums, sums, _MM_SHUFFLE(1, 1, 1, 1)), _mm_set1_ps(-0.0f));
  return _mm_div_ps(r, _mm_xor_ps(_mm_shuffle_ps(len, len, _MM_SHUFFLE(0, 0, 0, 0)), det_sign));
}
#endif

}  // namespace glskin::skin::detail

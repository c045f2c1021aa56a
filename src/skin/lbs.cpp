#include "skin/lbs.hpp"

#include <algorithm>
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace glskin::skin {

namespace {

// Adds w · m to the blended matrix's top three rows (palettes are affine, the bottom row stays 0 0 0 w).
inline void accumulate(glm::mat4& sum, const glm::mat4& m, float w) {
  for (int c = 0; c < 4; ++c) sum[c] += w * m[c];
}

void add_influences(glm::mat4& sum, const glm::u16vec4& joints, const glm::vec4& weights,
                    const std::vector<glm::mat4>& palette) {
  for (int i = 0; i < 4; ++i)
    if (weights[i] != 0.0f && joints[i] < palette.size()) accumulate(sum, palette[joints[i]], weights[i]);
}

// The inverse-transpose of m's upper 3×3 up to a positive factor: the cofactor matrix (columns
// c1×c2, c2×c0, c0×c1 equal det · M⁻ᵀ), sign-corrected by det so mirrored joints keep normals outward.
inline glm::vec3 transform_normal(const glm::mat4& m, const glm::vec3& n) {
  const glm::vec3 c0(m[0]), c1(m[1]), c2(m[2]);
  const glm::vec3 x = glm::cross(c1, c2), y = glm::cross(c2, c0), z = glm::cross(c0, c1);
  const float det = glm::dot(c0, x);
  glm::vec3 r = x * n.x + y * n.y + z * n.z;
  if (det < 0.0f) r = -r;
  const float len = glm::length(r);
  return len > 0.0f ? r / len : r;
}

#if defined(__SSE2__)
// The scalar blend, position and normal steps with one register per matrix column: the same
// operations in the same order (no FMA), so the same results as the scalar code below it (which
// non-SSE targets build), at a fraction of the instructions.
inline __m128 cross3(__m128 a,
                     __m128 b) {  // glm::cross: (a.y b.z − b.y a.z, a.z b.x − b.z a.x, a.x b.y − b.x a.y)
  const __m128 a_yzx = _mm_shuffle_ps(a, a, _MM_SHUFFLE(3, 0, 2, 1));
  const __m128 b_zxy = _mm_shuffle_ps(b, b, _MM_SHUFFLE(3, 1, 0, 2));
  const __m128 b_yzx = _mm_shuffle_ps(b, b, _MM_SHUFFLE(3, 0, 2, 1));
  const __m128 a_zxy = _mm_shuffle_ps(a, a, _MM_SHUFFLE(3, 1, 0, 2));
  return _mm_sub_ps(_mm_mul_ps(a_yzx, b_zxy), _mm_mul_ps(b_yzx, a_zxy));
}

inline float dot3(__m128 a, __m128 b) {  // (x x' + y y') + z z', as glm::dot
  const __m128 m = _mm_mul_ps(a, b);
  const __m128 y = _mm_shuffle_ps(m, m, _MM_SHUFFLE(1, 1, 1, 1));
  const __m128 z = _mm_shuffle_ps(m, m, _MM_SHUFFLE(2, 2, 2, 2));
  return _mm_cvtss_f32(_mm_add_ss(_mm_add_ss(m, y), z));
}

inline void store3(float* out, __m128 v) {
  _mm_storel_pi(reinterpret_cast<__m64*>(out), v);
  _mm_store_ss(out + 2, _mm_shuffle_ps(v, v, _MM_SHUFFLE(2, 2, 2, 2)));
}

// Accumulates the influences, as add_influences: a joint outside the palette enters as joint 0 with
// weight 0 (no branch; 0 · m adds nothing to a finite palette), a zero weight likewise adds nothing.
inline void add_influences_simd(__m128 m[4], const glm::u16vec4& joints, const glm::vec4& weights,
                                const glm::mat4* palette, size_t size) {
  for (int i = 0; i < 4; ++i) {
    const bool valid = joints[i] < size;
    const float* c = &palette[valid ? joints[i] : 0][0][0];
    const __m128 w = _mm_set1_ps(valid ? weights[i] : 0.0f);
    for (int k = 0; k < 4; ++k) m[k] = _mm_add_ps(m[k], _mm_mul_ps(w, _mm_loadu_ps(c + 4 * k)));
  }
}
#endif

}  // namespace

// Built for AVX and for baseline x86-64, picked by the CPU at load time (as the evaluator's passes).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
[[gnu::target_clones("avx", "default")]]
#endif
void skin_primitive(const scene::Primitive& prim, const std::vector<glm::mat4>& palette,
                    const std::vector<float>& morph_weights, std::vector<glm::vec3>& positions,
                    std::vector<glm::vec3>* normals) {
  const size_t count = prim.positions.size();
  const bool with_normals = normals != nullptr && prim.normals.size() == count;
  positions.resize(count);
  if (normals != nullptr) normals->resize(with_normals ? count : 0);

  const bool skinned = prim.joints0.size() == count && prim.weights0.size() == count;
  const bool eight = skinned && prim.joints1.size() == count && prim.weights1.size() == count;
  const size_t morphs = std::min(prim.targets.size(), morph_weights.size());

  for (size_t v = 0; v < count; ++v) {
    glm::vec3 p = prim.positions[v];
    glm::vec3 n = with_normals ? prim.normals[v] : glm::vec3(0.0f);
    for (size_t t = 0; t < morphs; ++t) {
      const float w = morph_weights[t];
      if (w == 0.0f) continue;
      const scene::MorphTarget& target = prim.targets[t];
      if (target.positions.size() == count) p += w * target.positions[v];
      if (with_normals && target.normals.size() == count) n += w * target.normals[v];
    }

    if (!skinned) {
      positions[v] = p;
      if (with_normals) {
        const float len = glm::length(n);
        (*normals)[v] = len > 0.0f ? n / len : n;
      }
      continue;
    }

#if defined(__SSE2__)
    if (!palette.empty()) {  // (an empty palette: every influence out of range, the scalar code below)
      __m128 m[4] = {_mm_setzero_ps(), _mm_setzero_ps(), _mm_setzero_ps(), _mm_setzero_ps()};
      add_influences_simd(m, prim.joints0[v], prim.weights0[v], palette.data(), palette.size());
      if (eight) add_influences_simd(m, prim.joints1[v], prim.weights1[v], palette.data(), palette.size());
      const __m128 pos = _mm_add_ps(
          _mm_add_ps(_mm_add_ps(_mm_mul_ps(m[0], _mm_set1_ps(p.x)), _mm_mul_ps(m[1], _mm_set1_ps(p.y))),
                     _mm_mul_ps(m[2], _mm_set1_ps(p.z))),
          m[3]);
      store3(&positions[v].x, pos);
      if (with_normals) {
        const __m128 x = cross3(m[1], m[2]), y = cross3(m[2], m[0]), z = cross3(m[0], m[1]);
        __m128 r = _mm_add_ps(_mm_add_ps(_mm_mul_ps(x, _mm_set1_ps(n.x)), _mm_mul_ps(y, _mm_set1_ps(n.y))),
                              _mm_mul_ps(z, _mm_set1_ps(n.z)));
        if (dot3(m[0], x) < 0.0f) r = _mm_xor_ps(r, _mm_set1_ps(-0.0f));
        const float len = std::sqrt(dot3(r, r));
        if (len > 0.0f) r = _mm_div_ps(r, _mm_set1_ps(len));
        store3(&(*normals)[v].x, r);
      }
      continue;
    }
#endif
    glm::mat4 m(0.0f);
    add_influences(m, prim.joints0[v], prim.weights0[v], palette);
    if (eight) add_influences(m, prim.joints1[v], prim.weights1[v], palette);
    positions[v] = glm::vec3(m[0]) * p.x + glm::vec3(m[1]) * p.y + glm::vec3(m[2]) * p.z + glm::vec3(m[3]);
    if (with_normals) (*normals)[v] = transform_normal(m, n);
  }
}

}  // namespace glskin::skin

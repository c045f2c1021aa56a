#include "skin/lbs.hpp"

#include <algorithm>
#include <cmath>

#include "anim/hot.hpp"
#include "skin/morph.hpp"
#include "skin/simd.hpp"

namespace glskin::skin {

namespace {

using detail::transform_normal;

// Adds w · m to the blended matrix's top three rows (palettes are affine, the bottom row stays 0 0 0 w).
inline void accumulate(glm::mat4& sum, const glm::mat4& m, float w) {
  for (int c = 0; c < 4; ++c) sum[c] += w * m[c];
}

void add_influences(glm::mat4& sum, const glm::u16vec4& joints, const glm::vec4& weights,
                    const std::vector<glm::mat4>& palette) {
  for (int i = 0; i < 4; ++i)
    if (weights[i] != 0.0f && joints[i] < palette.size()) accumulate(sum, palette[joints[i]], weights[i]);
}

#if defined(__SSE2__)
using detail::combine;
using detail::joints_below;
using detail::store3;

// m (+)= Σ w_i · palette[j_i], one register per matrix column; the joints are known to be in range.
// A zero weight is multiplied in rather than skipped: 0 · m adds nothing to a finite palette, and
// no branch is cheaper than a mispredicted one.
template <bool kFirst>
inline void add_influences_unchecked(__m128 m[4], const glm::u16vec4& joints, const glm::vec4& weights,
                                     const glm::mat4* palette) {
  for (int i = 0; i < 4; ++i) {
    const float* c = &palette[joints[i]][0][0];
    const __m128 w = _mm_set1_ps(weights[i]);
    for (int k = 0; k < 4; ++k) {
      const __m128 term = _mm_mul_ps(w, _mm_loadu_ps(c + 4 * k));
      m[k] = (kFirst && i == 0) ? term : _mm_add_ps(m[k], term);
    }
  }
}

template <bool kLast>
inline void store_vec3(glm::vec3* out, __m128 v) {
  if constexpr (kLast)
    store3(&out->x, v);
  else
    _mm_storeu_ps(&out->x, v);
}

template <bool kNormals, bool kEight, bool kLast>
[[gnu::always_inline]] inline void skin_vertex(size_t v, const glm::mat4* palette, const glm::vec3* positions,
                                               const glm::vec3* normals, const glm::u16vec4* joints0,
                                               const glm::vec4* weights0, const glm::u16vec4* joints1,
                                               const glm::vec4* weights1, glm::vec3* out_positions,
                                               glm::vec3* out_normals) {
  __m128 m[4];
  add_influences_unchecked<true>(m, joints0[v], weights0[v], palette);
  if constexpr (kEight) add_influences_unchecked<false>(m, joints1[v], weights1[v], palette);
  const glm::vec3& p = positions[v];
  store_vec3<kLast>(out_positions + v, combine(m, p.x, p.y, p.z));
  if constexpr (kNormals) {
    const glm::vec3& n = normals[v];
    store_vec3<kLast>(out_normals + v, detail::transform_normal(m, n.x, n.y, n.z));
  }
}

// The common case, with nothing to decide per vertex: skinned, every joint in range (morphing, if
// any, already done into `source`).
template <bool kNormals, bool kEight>
[[gnu::always_inline]] inline void skin_unchecked(const scene::Primitive& prim, const SkinSource& source,
                                                  const glm::mat4* palette, glm::vec3* out_positions,
                                                  glm::vec3* out_normals) {
  const size_t count = prim.positions.size();
  const glm::vec3* positions = source.positions;
  const glm::vec3* normals = source.normals;
  const glm::u16vec4* joints0 = prim.joints0.data();
  const glm::vec4* weights0 = prim.weights0.data();
  const glm::u16vec4* joints1 = prim.joints1.data();
  const glm::vec4* weights1 = prim.weights1.data();
  // A vec3 is 12 bytes: every vertex but the last is stored with one 16-byte write whose fourth
  // lane lands on the next vertex's x, which that vertex's own write then replaces.
  if (count == 0) return;
  for (size_t v = 0; v + 1 < count; ++v)
    skin_vertex<kNormals, kEight, false>(v, palette, positions, normals, joints0, weights0, joints1, weights1,
                                         out_positions, out_normals);
  skin_vertex<kNormals, kEight, true>(count - 1, palette, positions, normals, joints0, weights0, joints1,
                                      weights1, out_positions, out_normals);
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

GLSKIN_INLINE void skin_primitive_body(const scene::Primitive& prim, const std::vector<glm::mat4>& palette,
                                       const std::vector<float>& morph_weights,
                                       std::vector<glm::vec3>& positions, std::vector<glm::vec3>* normals) {
  const size_t count = prim.positions.size();
  const bool with_normals = normals != nullptr && prim.normals.size() == count;
  positions.resize(count);
  if (normals != nullptr) normals->resize(with_normals ? count : 0);

  const bool skinned = prim.joints0.size() == count && prim.weights0.size() == count;
  if (!skinned) {  // morphed only: the caller applies the node's world matrix
    morph_primitive(prim, morph_weights, positions, normals);
    return;
  }
  const bool eight = prim.joints1.size() == count && prim.weights1.size() == count;
  const SkinSource source = skin_source(prim, morph_weights, with_normals);

#if defined(__SSE2__)
  if (joints_below(prim.joints0, palette.size()) && (!eight || joints_below(prim.joints1, palette.size()))) {
    glm::vec3* out_n = with_normals ? normals->data() : nullptr;
    if (with_normals && eight)
      skin_unchecked<true, true>(prim, source, palette.data(), positions.data(), out_n);
    if (with_normals && !eight)
      skin_unchecked<true, false>(prim, source, palette.data(), positions.data(), out_n);
    if (!with_normals && eight)
      skin_unchecked<false, true>(prim, source, palette.data(), positions.data(), out_n);
    if (!with_normals && !eight)
      skin_unchecked<false, false>(prim, source, palette.data(), positions.data(), out_n);
    return;
  }
#endif

  for (size_t v = 0; v < count; ++v) {
    const glm::vec3 p = source.positions[v];
    const glm::vec3 n = with_normals ? source.normals[v] : glm::vec3(0.0f);
#if defined(__SSE2__)
    if (!palette.empty()) {  // (an empty palette: every influence out of range, the scalar code below)
      __m128 m[4] = {_mm_setzero_ps(), _mm_setzero_ps(), _mm_setzero_ps(), _mm_setzero_ps()};
      add_influences_simd(m, prim.joints0[v], prim.weights0[v], palette.data(), palette.size());
      if (eight) add_influences_simd(m, prim.joints1[v], prim.weights1[v], palette.data(), palette.size());
      store3(&positions[v].x, combine(m, p.x, p.y, p.z));
      if (with_normals) store3(&(*normals)[v].x, detail::transform_normal(m, n.x, n.y, n.z));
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

// Built for AVX and for baseline x86-64 (anim/hot.hpp), picked per call by the CPU.
GLSKIN_AVX void skin_primitive_avx(const scene::Primitive& prim, const std::vector<glm::mat4>& palette,
                                   const std::vector<float>& morph_weights, std::vector<glm::vec3>& positions,
                                   std::vector<glm::vec3>* normals) {
  skin_primitive_body(prim, palette, morph_weights, positions, normals);
}

void skin_primitive_baseline(const scene::Primitive& prim, const std::vector<glm::mat4>& palette,
                             const std::vector<float>& morph_weights, std::vector<glm::vec3>& positions,
                             std::vector<glm::vec3>* normals) {
  skin_primitive_body(prim, palette, morph_weights, positions, normals);
}

}  // namespace

void skin_primitive(const scene::Primitive& prim, const std::vector<glm::mat4>& palette,
                    const std::vector<float>& morph_weights, std::vector<glm::vec3>& positions,
                    std::vector<glm::vec3>* normals) {
  if (hot::use_avx()) {
    skin_primitive_avx(prim, palette, morph_weights, positions, normals);
  } else {
    skin_primitive_baseline(prim, palette, morph_weights, positions, normals);
  }
}

}  // namespace glskin::skin

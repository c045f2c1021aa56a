#include "skin/lbs_grouped.hpp"

#include "anim/hot.hpp"
#include "skin/lbs.hpp"
#include "skin/morph.hpp"
#include "skin/simd.hpp"

#include <cstdint>
#include <type_traits>

// The AVX kernel (256-bit blends) is built beside the baseline one and picked by the CPU at run time; both
// give the same values.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
#define GLSKIN_LBS_AVX 1
#include <immintrin.h>
#endif

namespace glskin::skin {

LbsGroups group_influences(const scene::Primitive& prim, size_t joint_count) {
  LbsGroups g;
  const size_t count = prim.positions.size();
  g.vertex_count = count;
  g.joint_count = joint_count;
  if (prim.joints0.size() != count || prim.weights0.size() != count || !prim.joints1.empty() ||
      !prim.weights1.empty() || count > UINT32_MAX / sizeof(glm::vec3) || joint_count > 0x10000)
    return g;  // (byte offsets must fit the stream's 32 bits)
  for (size_t v = 0; v < count; ++v) {
    int k = 0;
    for (int i = 0; i < 4; ++i) {
      if (prim.joints0[v][i] >= joint_count && prim.weights0[v][i] != 0.0f)
        return g;  // the checked path's job
      k += prim.weights0[v][i] != 0.0f;
    }
    if (k == 0) {
      g.weightless.push_back(static_cast<uint32_t>(v));
      continue;
    }
    LbsGroups::Group& group = g.groups[k - 1];
    group.vertices.push_back(static_cast<uint32_t>(v));
    group.stream.push_back({static_cast<uint32_t>(v * sizeof(glm::vec3)), 0.0f});
    for (int i = 0; i < 4; ++i)
      if (prim.weights0[v][i] != 0.0f)
        group.stream.push_back(
            {static_cast<uint32_t>(prim.joints0[v][i] * sizeof(glm::mat4)), prim.weights0[v][i]});
  }
  g.usable = true;
  return g;
}

namespace {

#if defined(__SSE2__)
using detail::combine;
using detail::store3;

// The float `bytes` bytes on from `base`.
template <class T>
inline T* at_offset(T* base, uint32_t bytes) {
  using Byte = std::conditional_t<std::is_const_v<T>, const char, char>;
  return reinterpret_cast<T*>(reinterpret_cast<Byte*>(base) + bytes);
}

// p' = m p and n' = transform_normal(m, n) for the vertex at byte offset `at`, m's columns in registers.
template <bool kNormals>
[[gnu::always_inline]] inline void finish_vertex(const __m128 m[4], uint32_t at, const float* positions,
                                                 const float* normals, float* out_positions,
                                                 float* out_normals) {
  const float* p = at_offset(positions, at);
  store3(at_offset(out_positions, at), combine(m, p[0], p[1], p[2]));
  if constexpr (kNormals) {
    const float* nv = at_offset(normals, at);
    store3(at_offset(out_normals, at), detail::transform_normal(m, nv[0], nv[1], nv[2]));
  }
}

// One group: m = Σ_{i<K} w_i · palette[j_i] in registers (the products and sums in skin_primitive's order,
// its zero-weight terms left out), then finish_vertex.
template <int K, bool kNormals>
[[gnu::always_inline]] inline void skin_group(const LbsGroups::Group& group, const float* palette,
                                              const glm::vec3* positions, const glm::vec3* normals,
                                              glm::vec3* out_positions, glm::vec3* out_normals) {
  const LbsGroups::Entry* in = group.stream.data();
  const LbsGroups::Entry* end = in + group.stream.size();
  for (; in != end; in += K + 1) {
    __m128 m[4];
    for (int i = 0; i < K; ++i) {
      const float* c = at_offset(palette, in[i + 1].offset);
      const __m128 w = _mm_set1_ps(in[i + 1].weight);
      for (int k = 0; k < 4; ++k) {
        const __m128 term = _mm_mul_ps(w, _mm_loadu_ps(c + 4 * k));
        m[k] = i == 0 ? term : _mm_add_ps(m[k], term);
      }
    }
    finish_vertex<kNormals>(m, in->offset, reinterpret_cast<const float*>(positions),
                            reinterpret_cast<const float*>(normals), reinterpret_cast<float*>(out_positions),
                            reinterpret_cast<float*>(out_normals));
  }
}

#if defined(GLSKIN_LBS_AVX)
// The same with the blend two columns per 256-bit operation: the same products and sums lane by lane, so
// the same values.
template <int K, bool kNormals>
[[gnu::target("avx")]] inline void skin_group_avx(const LbsGroups::Group& group, const float* palette,
                                                  const glm::vec3* positions, const glm::vec3* normals,
                                                  glm::vec3* out_positions, glm::vec3* out_normals) {
  const LbsGroups::Entry* in = group.stream.data();
  const LbsGroups::Entry* end = in + group.stream.size();
  for (; in != end; in += K + 1) {
    __m256 m01, m23;
    for (int i = 0; i < K; ++i) {
      const float* c = at_offset(palette, in[i + 1].offset);
      const __m256 w = _mm256_broadcast_ss(&in[i + 1].weight);
      const __m256 t01 = _mm256_mul_ps(w, _mm256_loadu_ps(c)), t23 = _mm256_mul_ps(w, _mm256_loadu_ps(c + 8));
      m01 = i == 0 ? t01 : _mm256_add_ps(m01, t01);
      m23 = i == 0 ? t23 : _mm256_add_ps(m23, t23);
    }
    const __m128 m[4] = {_mm256_castps256_ps128(m01), _mm256_extractf128_ps(m01, 1),
                         _mm256_castps256_ps128(m23), _mm256_extractf128_ps(m23, 1)};
    finish_vertex<kNormals>(m, in->offset, reinterpret_cast<const float*>(positions),
                            reinterpret_cast<const float*>(normals), reinterpret_cast<float*>(out_positions),
                            reinterpret_cast<float*>(out_normals));
  }
}
#endif

template <bool kNormals>
inline void skin_groups(const LbsGroups& g, const float* palette, const SkinSource& s,
                        glm::vec3* out_positions, glm::vec3* out_normals) {
  skin_group<1, kNormals>(g.groups[0], palette, s.positions, s.normals, out_positions, out_normals);
  skin_group<2, kNormals>(g.groups[1], palette, s.positions, s.normals, out_positions, out_normals);
  skin_group<3, kNormals>(g.groups[2], palette, s.positions, s.normals, out_positions, out_normals);
  skin_group<4, kNormals>(g.groups[3], palette, s.positions, s.normals, out_positions, out_normals);
}

#if defined(GLSKIN_LBS_AVX)
// The same for CPUs with AVX (picked at run time, see skin_primitive_grouped).
template <bool kNormals>
[[gnu::target("avx")]] void skin_groups_avx(const LbsGroups& g, const float* palette, const SkinSource& s,
                                            glm::vec3* out_positions, glm::vec3* out_normals) {
  skin_group_avx<1, kNormals>(g.groups[0], palette, s.positions, s.normals, out_positions, out_normals);
  skin_group_avx<2, kNormals>(g.groups[1], palette, s.positions, s.normals, out_positions, out_normals);
  skin_group_avx<3, kNormals>(g.groups[2], palette, s.positions, s.normals, out_positions, out_normals);
  skin_group_avx<4, kNormals>(g.groups[3], palette, s.positions, s.normals, out_positions, out_normals);
}

#endif
#endif

void skin_grouped(const scene::Primitive& prim, const LbsGroups& groups,
                  const std::vector<glm::mat4>& palette, const std::vector<float>& morph_weights,
                  std::vector<glm::vec3>& positions, std::vector<glm::vec3>* normals,
                  [[maybe_unused]] bool allow_avx) {
  const size_t count = prim.positions.size();
#if defined(__SSE2__)
  if (groups.usable && groups.vertex_count == count && groups.joint_count == palette.size() && count > 0) {
    const bool with_normals = normals != nullptr && prim.normals.size() == count;
    positions.resize(count);
    if (normals != nullptr) normals->resize(with_normals ? count : 0);
    const SkinSource source = skin_source(prim, morph_weights, with_normals);
    // Weightless vertices: the blended matrix is 0, so p' = 0 and the normal 0 (as skin_primitive).
    for (uint32_t v : groups.weightless) {
      positions[v] = glm::vec3(0.0f);
      if (with_normals) (*normals)[v] = glm::vec3(0.0f);
    }
    const float* matrices = &palette.data()[0][0][0];
#if defined(GLSKIN_LBS_AVX)
    if (allow_avx && hot::use_avx()) {
      if (with_normals) {
        skin_groups_avx<true>(groups, matrices, source, positions.data(), normals->data());
      } else {
        skin_groups_avx<false>(groups, matrices, source, positions.data(), nullptr);
      }
      return;
    }
#endif
    if (with_normals) {
      skin_groups<true>(groups, matrices, source, positions.data(), normals->data());
    } else {
      skin_groups<false>(groups, matrices, source, positions.data(), nullptr);
    }
    return;
  }
#endif
  skin_primitive(prim, palette, morph_weights, positions, normals);
}

}  // namespace

void skin_primitive_grouped(const scene::Primitive& prim, const LbsGroups& groups,
                            const std::vector<glm::mat4>& palette, const std::vector<float>& morph_weights,
                            std::vector<glm::vec3>& positions, std::vector<glm::vec3>* normals) {
  skin_grouped(prim, groups, palette, morph_weights, positions, normals, true);
}

void skin_primitive_grouped_baseline(const scene::Primitive& prim, const LbsGroups& groups,
                                     const std::vector<glm::mat4>& palette,
                                     const std::vector<float>& morph_weights,
                                     std::vector<glm::vec3>& positions, std::vector<glm::vec3>* normals) {
  skin_grouped(prim, groups, palette, morph_weights, positions, normals, false);
}

}  // namespace glskin::skin

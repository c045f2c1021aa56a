#include "skin/dqs.hpp"

#include <algorithm>
#include <cmath>

#include "skin/morph.hpp"
#include "skin/simd.hpp"

namespace glskin::skin {

namespace {

inline glm::vec4 as_vec4(const glm::quat& q) {
  return glm::vec4(q.x, q.y, q.z, q.w);
}

using detail::transform_normal;

struct Influences {
  const glm::u16vec4* joints[2];
  const glm::vec4* weights[2];
  int sets;
};

// Thread-local scratch so repeated calls allocate nothing once it has grown (one per thread, so a
// thread pool may skin in parallel).
struct Scratch {
  std::vector<math::DualQuat> dq;
  std::vector<uint8_t> rigid;
};

#if defined(__SSE2__)
using detail::cross3;
using detail::dot3;
using detail::dot4;
using detail::store3;

// Σ sᵢ wᵢ q̂ᵢ, one register per quaternion (glm::quat holds x y z w): the first influence added is the
// pivot, a later one whose real part points away from it (dot < 0) enters negated (antipodality).
struct DualQuatBlend {
  __m128 real = _mm_setzero_ps(), dual = _mm_setzero_ps(), pivot = _mm_setzero_ps();
  bool have_pivot = false;

  void add(const math::DualQuat& q, float w) {
    const __m128 r = _mm_loadu_ps(&q.real.x);
    if (!have_pivot) {
      pivot = r;
      have_pivot = true;
    } else if (dot4(r, pivot) < 0.0f) {
      w = -w;
    }
    const __m128 ww = _mm_set1_ps(w);
    real = _mm_add_ps(real, _mm_mul_ps(ww, r));
    dual = _mm_add_ps(dual, _mm_mul_ps(ww, _mm_loadu_ps(&q.dual.x)));
  }
};

// Normalizes the blended dual quaternion and moves p (and n) by it: the end of the DQS vertex step.
inline void finish_dqs(__m128 real, __m128 dual, const glm::vec3& p, const glm::vec3& n, float* out_p,
                       float* out_n) {
  const float len = std::sqrt(dot4(real, real));
  if (len == 0.0f) {  // no valid influence: like LBS's zero matrix, the origin
    out_p[0] = out_p[1] = out_p[2] = 0.0f;
    if (out_n != nullptr) out_n[0] = out_n[1] = out_n[2] = 0.0f;
    return;
  }
  const __m128 inv_len = _mm_set1_ps(len);
  real = _mm_div_ps(real, inv_len);
  dual = _mm_div_ps(dual, inv_len);
  // Rotation by the unit quaternion (r, w): v' = v + 2 r × (r × v + w v); translation
  // t = 2 (w_r d − w_d r + r × d), the vector part of 2 q_d q̄_r (Kavan et al. 2008, Algorithm 1).
  const __m128 rw = _mm_shuffle_ps(real, real, _MM_SHUFFLE(3, 3, 3, 3));
  const __m128 dw = _mm_shuffle_ps(dual, dual, _MM_SHUFFLE(3, 3, 3, 3));
  const __m128 two = _mm_set1_ps(2.0f);
  const __m128 t =
      _mm_mul_ps(two, _mm_add_ps(_mm_sub_ps(_mm_mul_ps(rw, dual), _mm_mul_ps(dw, real)), cross3(real, dual)));
  const __m128 pp = _mm_set_ps(0.0f, p.z, p.y, p.x);
  const __m128 moved = _mm_add_ps(
      _mm_add_ps(pp, _mm_mul_ps(two, cross3(real, _mm_add_ps(cross3(real, pp), _mm_mul_ps(rw, pp))))), t);
  store3(out_p, moved);
  if (out_n != nullptr) {
    const __m128 nn = _mm_set_ps(0.0f, n.z, n.y, n.x);
    __m128 rn =
        _mm_add_ps(nn, _mm_mul_ps(two, cross3(real, _mm_add_ps(cross3(real, nn), _mm_mul_ps(rw, nn)))));
    const float nl = std::sqrt(dot3(rn, rn));
    if (nl > 0.0f) rn = _mm_div_ps(rn, _mm_set1_ps(nl));
    store3(out_n, rn);
  }
}
#endif

}  // namespace

bool is_rigid(const glm::mat4& m) {
  const glm::vec3 c0(m[0]), c1(m[1]), c2(m[2]);
  const float tol = 2.0f * kRigidTolerance;
  return std::abs(glm::dot(c0, c0) - 1.0f) <= tol && std::abs(glm::dot(c1, c1) - 1.0f) <= tol &&
         std::abs(glm::dot(c2, c2) - 1.0f) <= tol && std::abs(glm::dot(c0, c1)) <= tol &&
         std::abs(glm::dot(c0, c2)) <= tol && std::abs(glm::dot(c1, c2)) <= tol &&
         glm::dot(glm::cross(c0, c1), c2) > 0.0f;
}

void dual_quat_palette(const std::vector<glm::mat4>& palette, std::vector<math::DualQuat>& out,
                       std::vector<uint8_t>& rigid) {
  out.resize(palette.size());
  rigid.resize(palette.size());
  for (size_t j = 0; j < palette.size(); ++j) {
    rigid[j] = is_rigid(palette[j]) ? 1 : 0;
    out[j] = rigid[j] ? math::dual_quat_from_mat4(palette[j]) : math::DualQuat{};
  }
}

// Built for AVX and for baseline x86-64, picked by the CPU at load time (as skin_primitive).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
[[gnu::target_clones("avx", "default")]]
#endif
void skin_primitive_dqs(const scene::Primitive& prim, const std::vector<glm::mat4>& palette,
                        const std::vector<float>& morph_weights, std::vector<glm::vec3>& positions,
                        std::vector<glm::vec3>* normals) {
  thread_local Scratch scratch;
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
  dual_quat_palette(palette, scratch.dq, scratch.rigid);
  const size_t joint_count = palette.size();
  // Plain pointers: each thread_local access would otherwise go through its TLS lookup.
  const math::DualQuat* dqs = scratch.dq.data();
  const uint8_t* rigid_joint = scratch.rigid.data();

  for (size_t v = 0; v < count; ++v) {
    const glm::vec3 p = source.positions[v];
    const glm::vec3 n = with_normals ? source.normals[v] : glm::vec3(0.0f);
#if defined(__SSE2__)
    if (!eight) {  // the usual 4 influences: rigidity checked while blending, no indirection
      const glm::u16vec4 jv = prim.joints0[v];
      const glm::vec4 wv = prim.weights0[v];
      DualQuatBlend blend;
      bool rigid = true;
      for (int i = 0; i < 4 && rigid; ++i) {
        const uint16_t j = jv[i];
        const float w = wv[i];
        if (w == 0.0f || j >= joint_count) continue;
        rigid = rigid_joint[j] != 0;
        blend.add(dqs[j], w);
      }
      if (rigid) {
        finish_dqs(blend.real, blend.dual, p, n, &positions[v].x, with_normals ? &(*normals)[v].x : nullptr);
        continue;
      }  // else the general code below: its LBS fallback
    }
#endif
    const Influences in{{&prim.joints0[v], eight ? &prim.joints1[v] : nullptr},
                        {&prim.weights0[v], eight ? &prim.weights1[v] : nullptr},
                        eight ? 2 : 1};
    bool all_rigid = true;
    for (int s = 0; s < in.sets; ++s)
      for (int i = 0; i < 4; ++i) {
        const uint16_t j = (*in.joints[s])[i];
        if ((*in.weights[s])[i] != 0.0f && j < joint_count && !rigid_joint[j]) all_rigid = false;
      }

    if (!all_rigid) {  // linear blending, exactly as skin_primitive
      glm::mat4 m(0.0f);
      for (int s = 0; s < in.sets; ++s)
        for (int i = 0; i < 4; ++i) {
          const uint16_t j = (*in.joints[s])[i];
          const float w = (*in.weights[s])[i];
          if (w != 0.0f && j < joint_count)
            for (int c = 0; c < 4; ++c) m[c] += w * palette[j][c];
        }
      positions[v] = glm::vec3(m[0]) * p.x + glm::vec3(m[1]) * p.y + glm::vec3(m[2]) * p.z + glm::vec3(m[3]);
      if (with_normals) (*normals)[v] = transform_normal(m, n);
      continue;
    }

#if defined(__SSE2__)
    // The same steps with one register per quaternion (lane 3 of the vec3 values unused).
    DualQuatBlend blend;
    for (int s = 0; s < in.sets; ++s)
      for (int i = 0; i < 4; ++i) {
        const uint16_t j = (*in.joints[s])[i];
        const float w = (*in.weights[s])[i];
        if (w == 0.0f || j >= joint_count) continue;
        blend.add(dqs[j], w);
      }
    finish_dqs(blend.real, blend.dual, p, n, &positions[v].x, with_normals ? &(*normals)[v].x : nullptr);
#else
    glm::vec4 real(0.0f), dual(0.0f), pivot(0.0f);
    bool have_pivot = false;
    for (int s = 0; s < in.sets; ++s)
      for (int i = 0; i < 4; ++i) {
        const uint16_t j = (*in.joints[s])[i];
        float w = (*in.weights[s])[i];
        if (w == 0.0f || j >= joint_count) continue;
        const glm::vec4 r = as_vec4(dqs[j].real);
        if (!have_pivot) {
          pivot = r;
          have_pivot = true;
        } else if (glm::dot(r, pivot) < 0.0f) {
          w = -w;
        }
        real += w * r;
        dual += w * as_vec4(dqs[j].dual);
      }
    const float len = glm::length(real);
    if (len == 0.0f) {  // no valid influence: like LBS's zero matrix, the origin
      positions[v] = glm::vec3(0.0f);
      if (with_normals) (*normals)[v] = glm::vec3(0.0f);
      continue;
    }
    real /= len;
    dual /= len;
    // Rotation by the unit quaternion (r, w): v' = v + 2 r × (r × v + w v); translation
    // t = 2 (w_r d − w_d r + r × d), the vector part of 2 q_d q̄_r (Kavan et al. 2008, Algorithm 1).
    const glm::vec3 r(real), d(dual);
    const glm::vec3 t = 2.0f * (real.w * d - dual.w * r + glm::cross(r, d));
    positions[v] = p + 2.0f * glm::cross(r, glm::cross(r, p) + real.w * p) + t;
    if (with_normals) {
      const glm::vec3 rn = n + 2.0f * glm::cross(r, glm::cross(r, n) + real.w * n);
      const float nl = glm::length(rn);
      (*normals)[v] = nl > 0.0f ? rn / nl : rn;
    }
#endif
  }
}

}  // namespace glskin::skin

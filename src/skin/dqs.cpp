#include "skin/dqs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "anim/hot.hpp"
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

// The fast path, four vertices at a time: every palette entry rigid, four influences per vertex, every joint
// in range, and each vertex's first weight non-zero (so it is the pivot). Blending is per vertex, one
// register per quaternion; the rest is structure of arrays, one register per component of the four vertices.
//
// Blend: the four antipodality signs at once (the four dots r_i · r_0 summed in a transpose), then
// b = Σ sᵢ wᵢ q̂ᵢ. A zero weight is multiplied in rather than skipped (0 · q̂ adds nothing).
inline void blend4(const math::DualQuat* dqs, const glm::u16vec4& j, const glm::vec4& weights, __m128& real,
                   __m128& dual) {
  const float* q0 = &dqs[j.x].real.x;
  const float* q1 = &dqs[j.y].real.x;
  const float* q2 = &dqs[j.z].real.x;
  const float* q3 = &dqs[j.w].real.x;
  const __m128 r0 = _mm_loadu_ps(q0), r1 = _mm_loadu_ps(q1), r2 = _mm_loadu_ps(q2), r3 = _mm_loadu_ps(q3);
  const __m128 m0 = _mm_mul_ps(r0, r0), m1 = _mm_mul_ps(r1, r0), m2 = _mm_mul_ps(r2, r0),
               m3 = _mm_mul_ps(r3, r0);
  const __m128 s01 = _mm_add_ps(_mm_unpacklo_ps(m0, m1), _mm_unpackhi_ps(m0, m1));
  const __m128 s23 = _mm_add_ps(_mm_unpacklo_ps(m2, m3), _mm_unpackhi_ps(m2, m3));
  const __m128 dots = _mm_add_ps(_mm_movelh_ps(s01, s23), _mm_movehl_ps(s23, s01));
  // wᵢ with the sign of rᵢ · r₀ (lane 0: |r₀|² ≥ 0, the pivot keeps its sign).
  const __m128 w = _mm_xor_ps(_mm_loadu_ps(&weights.x), _mm_and_ps(dots, _mm_set1_ps(-0.0f)));
  const __m128 w0 = _mm_shuffle_ps(w, w, _MM_SHUFFLE(0, 0, 0, 0)),
               w1 = _mm_shuffle_ps(w, w, _MM_SHUFFLE(1, 1, 1, 1)),
               w2 = _mm_shuffle_ps(w, w, _MM_SHUFFLE(2, 2, 2, 2)),
               w3 = _mm_shuffle_ps(w, w, _MM_SHUFFLE(3, 3, 3, 3));
  real = _mm_add_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(w0, r0), _mm_mul_ps(w1, r1)), _mm_mul_ps(w2, r2)),
                    _mm_mul_ps(w3, r3));
  dual = _mm_add_ps(
      _mm_add_ps(_mm_add_ps(_mm_mul_ps(w0, _mm_loadu_ps(q0 + 4)), _mm_mul_ps(w1, _mm_loadu_ps(q1 + 4))),
                 _mm_mul_ps(w2, _mm_loadu_ps(q2 + 4))),
      _mm_mul_ps(w3, _mm_loadu_ps(q3 + 4)));
}

// Four packed vec3 (12 floats) to one register per component, and back.
struct Soa3 {
  __m128 x, y, z;
};
inline Soa3 load_soa3(const glm::vec3* v) {
  const float* f = &v->x;
  const __m128 l0 = _mm_loadu_ps(f), l1 = _mm_loadu_ps(f + 4), l2 = _mm_loadu_ps(f + 8);
  // l0 = x0 y0 z0 x1, l1 = y1 z1 x2 y2, l2 = z2 x3 y3 z3
  const __m128 x23 = _mm_shuffle_ps(l1, l2, _MM_SHUFFLE(1, 1, 2, 2));  // x2 x2 x3 x3
  const __m128 y01 = _mm_shuffle_ps(l0, l1, _MM_SHUFFLE(0, 0, 1, 1));  // y0 y0 y1 y1
  const __m128 y23 = _mm_shuffle_ps(l1, l2, _MM_SHUFFLE(2, 2, 3, 3));  // y2 y2 y3 y3
  const __m128 z01 = _mm_shuffle_ps(l0, l1, _MM_SHUFFLE(1, 1, 2, 2));  // z0 z0 z1 z1
  return {_mm_shuffle_ps(l0, x23, _MM_SHUFFLE(2, 0, 3, 0)), _mm_shuffle_ps(y01, y23, _MM_SHUFFLE(2, 0, 2, 0)),
          _mm_shuffle_ps(z01, l2, _MM_SHUFFLE(3, 0, 2, 0))};
}
inline void store_soa3(glm::vec3* v, const Soa3& s) {
  float* f = &v->x;
  const __m128 xy01 = _mm_unpacklo_ps(s.x, s.y);                           // x0 y0 x1 y1
  const __m128 zx01 = _mm_shuffle_ps(s.z, s.x, _MM_SHUFFLE(1, 1, 0, 0));   // z0 z0 x1 x1
  const __m128 yz1 = _mm_shuffle_ps(s.y, s.z, _MM_SHUFFLE(1, 1, 1, 1));    // y1 y1 z1 z1
  const __m128 xy23 = _mm_unpackhi_ps(s.x, s.y);                           // x2 y2 x3 y3
  const __m128 zx23 = _mm_shuffle_ps(s.z, xy23, _MM_SHUFFLE(2, 2, 2, 2));  // z2 z2 x3 x3
  const __m128 yz3 = _mm_shuffle_ps(xy23, s.z, _MM_SHUFFLE(3, 3, 3, 3));   // y3 y3 z3 z3
  _mm_storeu_ps(f, _mm_shuffle_ps(xy01, zx01, _MM_SHUFFLE(2, 0, 1, 0)));
  _mm_storeu_ps(f + 4, _mm_shuffle_ps(yz1, xy23, _MM_SHUFFLE(1, 0, 2, 0)));
  _mm_storeu_ps(f + 8, _mm_shuffle_ps(zx23, yz3, _MM_SHUFFLE(2, 0, 2, 0)));
}

// a × b lane by lane.
inline Soa3 cross_soa(__m128 ax, __m128 ay, __m128 az, const Soa3& b) {
  return {_mm_sub_ps(_mm_mul_ps(ay, b.z), _mm_mul_ps(az, b.y)),
          _mm_sub_ps(_mm_mul_ps(az, b.x), _mm_mul_ps(ax, b.z)),
          _mm_sub_ps(_mm_mul_ps(ax, b.y), _mm_mul_ps(ay, b.x))};
}

// Four vertices v..v+3 moved by their blended dual quaternions b = (r, d), not normalized: with
// L² = |r|², the unit one is b / L, so (Kavan et al. 2008, Algorithm 1, with the rotation by cross products)
//   p' = p + (2 / L²) (r × (r × p + w_r p + d) + w_r d − w_d r),   n' ∝ (L² / 2) n + r × (r × n + w_r n).
// L² = 0 (no valid influence) gives the origin and a zero normal, as the per-vertex path.
template <bool kNormals>
inline void finish4(const __m128 real[4], const __m128 dual[4], const glm::vec3* positions,
                    const glm::vec3* normals, glm::vec3* out_p, glm::vec3* out_n) {
  __m128 rx = real[0], ry = real[1], rz = real[2], rw = real[3];
  _MM_TRANSPOSE4_PS(rx, ry, rz, rw);
  __m128 dx = dual[0], dy = dual[1], dz = dual[2], dw = dual[3];
  _MM_TRANSPOSE4_PS(dx, dy, dz, dw);
  const __m128 l2 = _mm_add_ps(
      _mm_add_ps(_mm_add_ps(_mm_mul_ps(rx, rx), _mm_mul_ps(ry, ry)), _mm_mul_ps(rz, rz)), _mm_mul_ps(rw, rw));
  const __m128 valid = _mm_cmpgt_ps(l2, _mm_setzero_ps());
  const __m128 k = _mm_and_ps(_mm_div_ps(_mm_set1_ps(2.0f), l2), valid);

  const Soa3 p = load_soa3(positions);
  const Soa3 c = cross_soa(rx, ry, rz, p);
  const Soa3 u{_mm_add_ps(_mm_add_ps(c.x, _mm_mul_ps(rw, p.x)), dx),
               _mm_add_ps(_mm_add_ps(c.y, _mm_mul_ps(rw, p.y)), dy),
               _mm_add_ps(_mm_add_ps(c.z, _mm_mul_ps(rw, p.z)), dz)};
  const Soa3 e = cross_soa(rx, ry, rz, u);
  const auto moved = [&](__m128 pi, __m128 ei, __m128 di, __m128 ri) {
    const __m128 t = _mm_sub_ps(_mm_add_ps(ei, _mm_mul_ps(rw, di)), _mm_mul_ps(dw, ri));
    return _mm_and_ps(_mm_add_ps(pi, _mm_mul_ps(k, t)), valid);
  };
  store_soa3(out_p, {moved(p.x, e.x, dx, rx), moved(p.y, e.y, dy, ry), moved(p.z, e.z, dz, rz)});
  if constexpr (kNormals) {
    const Soa3 n = load_soa3(normals);
    const Soa3 cn = cross_soa(rx, ry, rz, n);
    const Soa3 un{_mm_add_ps(cn.x, _mm_mul_ps(rw, n.x)), _mm_add_ps(cn.y, _mm_mul_ps(rw, n.y)),
                  _mm_add_ps(cn.z, _mm_mul_ps(rw, n.z))};
    const Soa3 en = cross_soa(rx, ry, rz, un);
    const __m128 h = _mm_and_ps(_mm_mul_ps(_mm_set1_ps(0.5f), l2), valid);
    const Soa3 m{_mm_and_ps(_mm_add_ps(_mm_mul_ps(h, n.x), en.x), valid),
                 _mm_and_ps(_mm_add_ps(_mm_mul_ps(h, n.y), en.y), valid),
                 _mm_and_ps(_mm_add_ps(_mm_mul_ps(h, n.z), en.z), valid)};
    // Normalized; a zero normal stays zero (its length raised to the smallest denormal, as normalize3).
    const __m128 len2 =
        _mm_add_ps(_mm_add_ps(_mm_mul_ps(m.x, m.x), _mm_mul_ps(m.y, m.y)), _mm_mul_ps(m.z, m.z));
    const __m128 len = _mm_max_ps(_mm_sqrt_ps(len2), _mm_set1_ps(std::numeric_limits<float>::denorm_min()));
    store_soa3(out_n, {_mm_div_ps(m.x, len), _mm_div_ps(m.y, len), _mm_div_ps(m.z, len)});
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

namespace {

GLSKIN_INLINE void skin_primitive_dqs_body(const scene::Primitive& prim,
                                           const std::vector<glm::mat4>& palette,
                                           const std::vector<float>& morph_weights,
                                           std::vector<glm::vec3>& positions,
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

  // One vertex, any case: the rigidity checked per influence, the LBS fallback, up to eight influences.
  const auto skin_vertex = [&](size_t v) {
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
        return;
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
      return;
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
      return;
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
  };

#if defined(__SSE2__)
  bool all_rigid = true;
  for (size_t j = 0; j < joint_count; ++j) all_rigid = all_rigid && rigid_joint[j] != 0;
  if (!eight && all_rigid && detail::joints_below(prim.joints0, joint_count)) {
    const glm::u16vec4* joints = prim.joints0.data();
    const glm::vec4* weights = prim.weights0.data();
    size_t v = 0;
    for (; v + 4 <= count; v += 4) {
      if (weights[v].x == 0.0f || weights[v + 1].x == 0.0f || weights[v + 2].x == 0.0f ||
          weights[v + 3].x == 0.0f) {  // a pivot elsewhere: the general code
        for (size_t i = v; i < v + 4; ++i) skin_vertex(i);
        continue;
      }
      __m128 real[4], dual[4];
      for (int i = 0; i < 4; ++i) blend4(dqs, joints[v + i], weights[v + i], real[i], dual[i]);
      if (with_normals) {
        finish4<true>(real, dual, source.positions + v, source.normals + v, &positions[v], &(*normals)[v]);
      } else {
        finish4<false>(real, dual, source.positions + v, nullptr, &positions[v], nullptr);
      }
    }
    for (; v < count; ++v) skin_vertex(v);
    return;
  }
#endif
  for (size_t v = 0; v < count; ++v) skin_vertex(v);
}

// Built for AVX and for baseline x86-64 (anim/hot.hpp), picked per call by the CPU.
GLSKIN_AVX void skin_primitive_dqs_avx(const scene::Primitive& prim, const std::vector<glm::mat4>& palette,
                                       const std::vector<float>& morph_weights,
                                       std::vector<glm::vec3>& positions, std::vector<glm::vec3>* normals) {
  skin_primitive_dqs_body(prim, palette, morph_weights, positions, normals);
}

void skin_primitive_dqs_baseline(const scene::Primitive& prim, const std::vector<glm::mat4>& palette,
                                 const std::vector<float>& morph_weights, std::vector<glm::vec3>& positions,
                                 std::vector<glm::vec3>* normals) {
  skin_primitive_dqs_body(prim, palette, morph_weights, positions, normals);
}

}  // namespace

void skin_primitive_dqs(const scene::Primitive& prim, const std::vector<glm::mat4>& palette,
                        const std::vector<float>& morph_weights, std::vector<glm::vec3>& positions,
                        std::vector<glm::vec3>* normals) {
  if (hot::use_avx()) {
    skin_primitive_dqs_avx(prim, palette, morph_weights, positions, normals);
  } else {
    skin_primitive_dqs_baseline(prim, palette, morph_weights, positions, normals);
  }
}

}  // namespace glskin::skin

// The evaluator's second half: local TRS → world matrices → joint palettes.
//
// Two passes, shaped after ozz-animation's local-to-model job: (1) every node's R·S matrix, four nodes at a
// time in structure-of-arrays form (the quaternion-to-matrix products lane by lane), (2) the hierarchy walk,
// world = parent × local as an affine product whose right-hand entries are broadcast straight from (1), with
// each joint's palette entries (world × inverse bind) computed right after its world matrix, while that
// matrix is still in registers. The arithmetic is compose_trs_scalar's and affine_mul_scalar's, operation for
// operation, so the results are those of the scalar references (tests/anim test_compose).
#include "anim/compose.hpp"
#include "anim/evaluator.hpp"
#include "anim/hot.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace glskin::anim {

namespace {

#if defined(__SSE2__)
// a × b for affine matrices with a's columns in registers (a0..a3) and b in memory (column-major), as
// affine_mul: the w lanes are 0, and 1 in column 3.
inline void affine_mul_columns(__m128 a0, __m128 a1, __m128 a2, __m128 a3, const float* b, float* out) {
  const __m128 xyz = _mm_castsi128_ps(_mm_set_epi32(0, -1, -1, -1));
  for (int c = 0; c < 4; ++c) {
    const float* bc = b + 4 * c;
    __m128 sum =
        _mm_add_ps(_mm_add_ps(_mm_mul_ps(a0, _mm_set1_ps(bc[0])), _mm_mul_ps(a1, _mm_set1_ps(bc[1]))),
                   _mm_mul_ps(a2, _mm_set1_ps(bc[2])));
    if (c == 3) sum = _mm_add_ps(sum, a3);
    sum = _mm_and_ps(sum, xyz);
    if (c == 3) sum = _mm_or_ps(sum, _mm_set_ps(1.0f, 0.0f, 0.0f, 0.0f));
    _mm_storeu_ps(out + 4 * c, sum);
  }
}
#endif

}  // namespace

std::vector<int> render_nodes(const scene::Asset& asset) {
  const int count = static_cast<int>(asset.nodes.size());
  std::vector<int> nodes;
  for (const scene::Skin& skin : asset.skins)
    for (int j : skin.joints)
      if (j >= 0 && j < count) nodes.push_back(j);
  for (int n = 0; n < count; ++n) {
    const scene::Node& node = asset.nodes[n];
    if (node.mesh >= 0 || node.camera >= 0 || node.light >= 0) nodes.push_back(n);
  }
  return nodes;
}

void Evaluator::restrict_world(const std::vector<int>& nodes) {
  const int count = static_cast<int>(parent_.size());
  if (nodes.empty()) {
    world_order_ = order_;
    build_steps();
    return;
  }
  std::vector<uint8_t> needed(count, 0);
  for (int n : nodes)
    for (int at = n; at >= 0 && at < count && !needed[at]; at = parent_[at]) needed[at] = 1;
  world_order_.clear();
  for (int n : order_)
    if (needed[n]) world_order_.push_back(n);
  build_steps();
}

// Out of line: the world pass calls it once (its copy loop would otherwise cost that pass's every call a
// realigned stack frame and alias checks, measured: ~20 instructions a call).
[[gnu::noinline]] void Evaluator::refresh_palette_data() {
  for (size_t s = 0; s < palette_data_.size(); ++s) palette_data_[s] = pose_.palettes[s].data();
  palette_owner_ = this;
}

void Evaluator::build_steps() {
  steps_.clear();
  trs_nodes_.clear();
  // Static nodes first: a matrix node no channel of the clip drives, under static nodes only, has a world
  // matrix (and palette entries) that no frame changes. Their parents are static too, and every other
  // node's parent comes before it either way, so the order stays parents-first.
  for (int n : world_order_) {
    const int p = parent_[n];
    static_world_[n] = use_matrix_[n] && (p < 0 || static_world_[p]) ? 1 : 0;
    if (static_world_[n]) steps_.push_back({n, p, -1, joint_uses_begin_[n], joint_uses_begin_[n + 1]});
  }
  static_steps_ = static_cast<int>(steps_.size());
  static_pending_ = true;
  for (int n : world_order_) {
    if (static_world_[n]) continue;
    WorldStep step{n, parent_[n], -1, joint_uses_begin_[n], joint_uses_begin_[n + 1]};
    if (!use_matrix_[n]) {
      const int at = static_cast<int>(trs_nodes_.size());
      step.local = (at / 4) * 36 + at % 4;
      trs_nodes_.push_back(n);
    }
    steps_.push_back(step);
  }
  while (trs_nodes_.size() % 4 != 0) trs_nodes_.push_back(trs_nodes_.back());
}

const Pose& Evaluator::finish_from(const std::vector<scene::Transform>& local) {
  const size_t count = std::min(local.size(), pose_.local.size());
  std::copy(local.begin(), local.begin() + static_cast<std::ptrdiff_t>(count), pose_.local.begin());
  return finish();
}

GLSKIN_INLINE void Evaluator::local_matrices_body() {
  static_assert(sizeof(scene::Transform) == 10 * sizeof(float));
  static_assert(offsetof(scene::Transform, rotation) == 3 * sizeof(float) &&
                offsetof(scene::Transform, scale) == 7 * sizeof(float));
  const scene::Transform* local = pose_.local.data();
  const int* nodes = trs_nodes_.data();
  const int blocks = static_cast<int>(trs_nodes_.size()) / 4;
#if defined(__SSE2__)
  for (int block = 0; block < blocks; ++block) {
    const int* n4 = nodes + 4 * block;
    const scene::Transform &t0 = local[n4[0]], &t1 = local[n4[1]], &t2 = local[n4[2]], &t3 = local[n4[3]];
    float* soa = local_soa_.data() + 36 * block;
    // (x, y, z, w) per node, and (w, sx, sy, sz) from the rotation's last float on (16 bytes that end
    // where the transform ends), each transposed to one register per component.
    __m128 x = _mm_loadu_ps(&t0.rotation.x), y = _mm_loadu_ps(&t1.rotation.x),
           z = _mm_loadu_ps(&t2.rotation.x), w = _mm_loadu_ps(&t3.rotation.x);
    _MM_TRANSPOSE4_PS(x, y, z, w);
    __m128 w2 = _mm_loadu_ps(&t0.rotation.w), sx = _mm_loadu_ps(&t1.rotation.w),
           sy = _mm_loadu_ps(&t2.rotation.w), sz = _mm_loadu_ps(&t3.rotation.w);
    _MM_TRANSPOSE4_PS(w2, sx, sy, sz);
    // compose_trs_scalar, lane by lane: s = 2 / |q|² (0 for a zero quaternion), products (q_i q_j) s.
    const __m128 n = _mm_add_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(x, x), _mm_mul_ps(y, y)), _mm_mul_ps(z, z)),
                                _mm_mul_ps(w, w));
    const __m128 s = _mm_and_ps(_mm_div_ps(_mm_set1_ps(2.0f), n), _mm_cmpgt_ps(n, _mm_setzero_ps()));
    const __m128 xx = _mm_mul_ps(_mm_mul_ps(x, x), s), yy = _mm_mul_ps(_mm_mul_ps(y, y), s),
                 zz = _mm_mul_ps(_mm_mul_ps(z, z), s);
    const __m128 xy = _mm_mul_ps(_mm_mul_ps(x, y), s), xz = _mm_mul_ps(_mm_mul_ps(x, z), s),
                 yz = _mm_mul_ps(_mm_mul_ps(y, z), s);
    const __m128 wx = _mm_mul_ps(_mm_mul_ps(w, x), s), wy = _mm_mul_ps(_mm_mul_ps(w, y), s),
                 wz = _mm_mul_ps(_mm_mul_ps(w, z), s);
    const __m128 one = _mm_set1_ps(1.0f);
    _mm_storeu_ps(soa + 0, _mm_mul_ps(_mm_sub_ps(one, _mm_add_ps(yy, zz)), sx));
    _mm_storeu_ps(soa + 4, _mm_mul_ps(_mm_add_ps(xy, wz), sx));
    _mm_storeu_ps(soa + 8, _mm_mul_ps(_mm_sub_ps(xz, wy), sx));
    _mm_storeu_ps(soa + 12, _mm_mul_ps(_mm_sub_ps(xy, wz), sy));
    _mm_storeu_ps(soa + 16, _mm_mul_ps(_mm_sub_ps(one, _mm_add_ps(xx, zz)), sy));
    _mm_storeu_ps(soa + 20, _mm_mul_ps(_mm_add_ps(yz, wx), sy));
    _mm_storeu_ps(soa + 24, _mm_mul_ps(_mm_add_ps(xz, wy), sz));
    _mm_storeu_ps(soa + 28, _mm_mul_ps(_mm_sub_ps(yz, wx), sz));
    _mm_storeu_ps(soa + 32, _mm_mul_ps(_mm_sub_ps(one, _mm_add_ps(xx, yy)), sz));
  }
#else
  float* soa = local_soa_.data();
  for (int at = 0; at < 4 * blocks; ++at) {
    const glm::mat4 m = compose_trs_scalar(local[nodes[at]]);
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) soa[(at / 4) * 36 + (3 * c + r) * 4 + at % 4] = m[c][r];
  }
#endif
}

// The two builds of the passes (hot.hpp).
struct Evaluator::WorldClones {
  [[gnu::noinline]] GLSKIN_AVX static void local_matrices_avx(Evaluator& e) { e.local_matrices_body(); }
  [[gnu::noinline]] static void local_matrices_baseline(Evaluator& e) { e.local_matrices_body(); }
  GLSKIN_AVX static void world_pass_avx(Evaluator& e, bool palettes);
  static void world_pass_baseline(Evaluator& e, bool palettes);
  GLSKIN_AVX static void update_palettes_avx(Evaluator& e);
  static void update_palettes_baseline(Evaluator& e);
};

template <bool kAvx>
GLSKIN_INLINE void Evaluator::world_pass_body(bool palettes) {
  static const glm::mat4 kIdentity(1.0f);
  // A call, not inlined (noinline above): inlined, the world pass below spills more (measured by callgrind:
  // 37 instructions a frame more on CesiumMan).
  if constexpr (kAvx) {
    WorldClones::local_matrices_avx(*this);
  } else {
    WorldClones::local_matrices_baseline(*this);
  }
  glm::mat4* world = pose_.world.data();
  const scene::Transform* local = pose_.local.data();
  const float* soa = local_soa_.data();
  const JointUse* uses = joint_uses_.data();
  const glm::mat4* inverse_bind = inverse_bind_.data();
  if (palette_owner_ != this) refresh_palette_data();  // first pass, or this is a copy
  glm::mat4** palette = palette_data_.data();
#if defined(__SSE2__)
  const __m128 xyz = _mm_castsi128_ps(_mm_set_epi32(0, -1, -1, -1));
  const __m128 w_one = _mm_set_ps(1.0f, 0.0f, 0.0f, 0.0f);
#endif
  // The static steps (build_steps) once after each build, with their palette entries.
  const WorldStep* const steps_end = steps_.data() + steps_.size();
  for (const WorldStep* at = steps_.data() + (static_pending_ ? 0 : static_steps_); at != steps_end; ++at) {
    const WorldStep& step = *at;
    const int n = step.node;
    float* out = &world[n][0][0];
#if defined(__SSE2__)
    // The world matrix's columns stay in registers for the palette entries below.
    __m128 r0, r1, r2, r3;
    if (step.local < 0 && step.parent < 0) {
      const float* m = &asset_.nodes[n].matrix[0][0];
      r0 = _mm_loadu_ps(m);
      r1 = _mm_loadu_ps(m + 4);
      r2 = _mm_loadu_ps(m + 8);
      r3 = _mm_loadu_ps(m + 12);
    } else {
      const float* pa = step.parent >= 0 ? &world[step.parent][0][0] : &kIdentity[0][0];
      const __m128 a0 = _mm_loadu_ps(pa), a1 = _mm_loadu_ps(pa + 4), a2 = _mm_loadu_ps(pa + 8),
                   a3 = _mm_loadu_ps(pa + 12);
      // parent × (R·S | t), the R·S entries broadcast from this node's lane, or parent × its matrix; as
      // affine_mul: the w lanes 0, and 1 in column 3.
      const auto column = [&](float x, float y, float z) {
        return _mm_and_ps(
            _mm_add_ps(_mm_add_ps(_mm_mul_ps(a0, _mm_set1_ps(x)), _mm_mul_ps(a1, _mm_set1_ps(y))),
                       _mm_mul_ps(a2, _mm_set1_ps(z))),
            xyz);
      };
      const auto translation = [&](const float* t) {
        return _mm_or_ps(_mm_and_ps(_mm_add_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(a0, _mm_set1_ps(t[0])),
                                                                     _mm_mul_ps(a1, _mm_set1_ps(t[1]))),
                                                          _mm_mul_ps(a2, _mm_set1_ps(t[2]))),
                                               a3),
                                    xyz),
                         w_one);
      };
      if (step.local >= 0) {
        const float* m = soa + step.local;  // entry (column c, row r) at (3c + r) × 4
        r0 = column(m[0], m[4], m[8]);
        r1 = column(m[12], m[16], m[20]);
        r2 = column(m[24], m[28], m[32]);
        r3 = translation(&local[n].translation.x);
      } else {
        const float* m = &asset_.nodes[n].matrix[0][0];
        r0 = column(m[0], m[1], m[2]);
        r1 = column(m[4], m[5], m[6]);
        r2 = column(m[8], m[9], m[10]);
        r3 = translation(m + 12);
      }
    }
    _mm_storeu_ps(out, r0);
    _mm_storeu_ps(out + 4, r1);
    _mm_storeu_ps(out + 8, r2);
    _mm_storeu_ps(out + 12, r3);
    if (!palettes) continue;
    for (int u = step.uses_begin; u < step.uses_end; ++u) {
      const JointUse& use = uses[u];
      affine_mul_columns(r0, r1, r2, r3, &inverse_bind[use.inverse_bind][0][0],
                         &palette[use.skin][use.joint][0][0]);
    }
#else
    if (step.local < 0 && step.parent < 0) {
      world[n] = asset_.nodes[n].matrix;
    } else {
      glm::mat4 b = asset_.nodes[n].matrix;
      if (step.local >= 0) {
        b = glm::mat4(1.0f);
        for (int c = 0; c < 3; ++c)
          for (int r = 0; r < 3; ++r) b[c][r] = soa[step.local + (3 * c + r) * 4];
        b[3] = glm::vec4(local[n].translation, 1.0f);
      }
      world[n] = affine_mul_scalar(step.parent >= 0 ? world[step.parent] : kIdentity, b);
    }
    if (!palettes) continue;
    for (int u = step.uses_begin; u < step.uses_end; ++u) {
      const JointUse& use = uses[u];
      palette[use.skin][use.joint] = affine_mul_scalar(world[n], inverse_bind[use.inverse_bind]);
    }
#endif
  }
  if (palettes && static_pending_) {
    for (const JointUse& use : unbound_joints_)  // constant as well
      pose_.palettes[use.skin][use.joint] = affine_mul(kIdentity, inverse_bind_[use.inverse_bind]);
    static_pending_ = false;
  }
}

GLSKIN_INLINE void Evaluator::update_palettes_body() {
  static const glm::mat4 kIdentity(1.0f);
  const glm::mat4* world = pose_.world.data();
  for (size_t s = 0; s < skin_joints_.size(); ++s) {
    const int* joints = skin_joints_[s].data();
    const glm::mat4* inverse_bind = inverse_bind_.data() + skin_begin_[s];
    glm::mat4* palette = pose_.palettes[s].data();
    const size_t count = skin_joints_[s].size();
    for (size_t j = 0; j < count; ++j)
      palette[j] = affine_mul(joints[j] >= 0 ? world[joints[j]] : kIdentity, inverse_bind[j]);
  }
}

void Evaluator::WorldClones::world_pass_avx(Evaluator& e, bool palettes) {
  e.world_pass_body<true>(palettes);
}

void Evaluator::WorldClones::world_pass_baseline(Evaluator& e, bool palettes) {
  e.world_pass_body<false>(palettes);
}

void Evaluator::WorldClones::update_palettes_avx(Evaluator& e) {
  e.update_palettes_body();
}

void Evaluator::WorldClones::update_palettes_baseline(Evaluator& e) {
  e.update_palettes_body();
}

// Inlined into its two callers below: a call less per frame.
GLSKIN_INLINE void Evaluator::world_pass(bool palettes) {
  if (hot::use_avx()) {
    WorldClones::world_pass_avx(*this, palettes);
  } else {
    WorldClones::world_pass_baseline(*this, palettes);
  }
}

const Pose& Evaluator::finish() {
  world_pass(true);
  return pose_;
}

void Evaluator::update_world() {
  world_pass(false);
}

void Evaluator::update_palettes() {
  if (hot::use_avx()) {
    WorldClones::update_palettes_avx(*this);
  } else {
    WorldClones::update_palettes_baseline(*this);
  }
}

}  // namespace glskin::anim

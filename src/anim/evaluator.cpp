#include "anim/evaluator.hpp"

#include "anim/compose.hpp"
#include "anim/hot.hpp"
#include "anim/sample.hpp"

#include <algorithm>
#include <cstddef>
#include <cstring>

namespace glskin::anim {

namespace {

int morph_target_count(const scene::Mesh& mesh) {
  size_t count = mesh.weights.size();
  for (const scene::Primitive& prim : mesh.primitives) count = std::max(count, prim.targets.size());
  return static_cast<int>(count);
}

int expected_components(scene::TargetPath path) {
  switch (path) {
    case scene::TargetPath::Translation:
    case scene::TargetPath::Scale:
      return 3;
    case scene::TargetPath::Rotation:
      return 4;
    case scene::TargetPath::Weights:
      return 0;  // any: the number of morph targets
  }
  return -1;
}

bool sampler_ok(const scene::Sampler& s) {
  if (s.components <= 0 || s.times.empty()) return false;
  const size_t per_key = s.interpolation == scene::Interpolation::CubicSpline ? 3 : 1;
  return s.values.size() >= s.times.size() * per_key * static_cast<size_t>(s.components);
}

// Sorts linear channels by timeline (stable) so that channels of one timeline are sampled together,
// unless two of them drive the same floats (invalid glTF, but then the later one must still win, so the
// order stays).
template <class Iterator>
void sort_by_timeline(Iterator first, Iterator last) {
  std::vector<int> outs;
  for (auto c = first; c != last; ++c) outs.push_back(c->out);
  std::sort(outs.begin(), outs.end());
  if (std::adjacent_find(outs.begin(), outs.end()) != outs.end()) return;
  std::stable_sort(first, last, [](const auto& a, const auto& b) { return a.timeline < b.timeline; });
}

}  // namespace

// One LINEAR rotation channel: its clamped key, or the slerp along its key pair's arc.
inline void Evaluator::sample_rotation_scalar(const float* values, int arcs_at, int out_at,
                                              const Timeline& line, const RotationArc* arcs, float* local) {
  float* out = local + out_at;
  if (line.k < 0) {
    for (int j = 0; j < 4; ++j) out[j] = values[4 * line.key + j];
    return;
  }
  slerp_along(values + 4 * line.k, values + 4 * line.k + 4, arcs[arcs_at + line.k], line.u, out);
}

Evaluator::Evaluator(const scene::Asset& asset) : asset_(asset) {
  const int node_count = static_cast<int>(asset.nodes.size());
  pose_.local.resize(node_count);
  pose_.world.assign(node_count, glm::mat4(1.0f));
  pose_.morph_weights.resize(node_count);
  rest_.resize(node_count);
  rest_weights_.resize(node_count);
  use_matrix_.resize(node_count);
  parent_.assign(node_count, -1);

  const int mesh_count = static_cast<int>(asset.meshes.size());
  for (int n = 0; n < node_count; ++n) {
    const scene::Node& node = asset.nodes[n];
    rest_[n] = node.rest;
    if (node.mesh < 0 || node.mesh >= mesh_count) continue;
    // Node weights override the mesh's (glTF 2.0, 3.7.2.2); missing entries are 0.
    const scene::Mesh& mesh = asset.meshes[node.mesh];
    std::vector<float>& w = rest_weights_[n];
    w = node.weights.empty() ? mesh.weights : node.weights;
    w.resize(std::max<size_t>(w.size(), morph_target_count(mesh)), 0.0f);
    pose_.morph_weights[n] = w;
  }

  // Order: asset.node_order, deduplicated; a parent counts only when it was placed first.
  std::vector<uint8_t> placed(node_count, 0);
  order_.reserve(node_count);
  for (int n : asset.node_order) {
    if (n < 0 || n >= node_count || placed[n]) continue;
    const int p = asset.nodes[n].parent;
    parent_[n] = (p >= 0 && p < node_count && placed[p]) ? p : -1;
    placed[n] = 1;
    order_.push_back(n);
  }
  for (int n = 0; n < node_count; ++n)
    if (!placed[n]) order_.push_back(n);
  world_order_ = order_;

  skin_joints_.resize(asset.skins.size());
  pose_.palettes.resize(asset.skins.size());
  for (size_t s = 0; s < asset.skins.size(); ++s) {
    const std::vector<int>& joints = asset.skins[s].joints;
    skin_joints_[s].resize(joints.size());
    for (size_t j = 0; j < joints.size(); ++j)
      skin_joints_[s][j] = (joints[j] >= 0 && joints[j] < node_count) ? joints[j] : -1;
    pose_.palettes[s].assign(joints.size(), glm::mat4(1.0f));
  }

  // Which palette entries each node's world matrix feeds, for the fused world and palette pass.
  joint_uses_begin_.assign(node_count + 1, 0);
  for (const std::vector<int>& joints : skin_joints_)
    for (int n : joints)
      if (n >= 0) ++joint_uses_begin_[n + 1];
  for (int n = 0; n < node_count; ++n) joint_uses_begin_[n + 1] += joint_uses_begin_[n];
  joint_uses_.resize(joint_uses_begin_[node_count]);
  std::vector<int> fill(joint_uses_begin_.begin(), joint_uses_begin_.end() - 1);
  int inverse_bind = 0;  // inverse_bind_ (below) holds every skin's joints back to back
  for (size_t s = 0; s < skin_joints_.size(); ++s)
    for (size_t j = 0; j < skin_joints_[s].size(); ++j, ++inverse_bind) {
      const int n = skin_joints_[s][j];
      const JointUse use{static_cast<int>(s), static_cast<int>(j), inverse_bind};
      if (n >= 0) {
        joint_uses_[fill[n]++] = use;
      } else {
        unbound_joints_.push_back(use);
      }
    }
  local_soa_.assign(static_cast<size_t>((node_count + 3) / 4) * 36, 0.0f);
  trs_nodes_.reserve(static_cast<size_t>(node_count) + 3);  // build_steps() then allocates nothing
  steps_.reserve(static_cast<size_t>(node_count));
  static_world_.assign(static_cast<size_t>(node_count), 0);
  palette_data_.resize(asset.skins.size());

  skin_begin_.push_back(0);
  for (const scene::Skin& skin : asset.skins) {
    for (size_t j = 0; j < skin.joints.size(); ++j)
      inverse_bind_.push_back(j < skin.inverse_bind_matrices.size() ? skin.inverse_bind_matrices[j]
                                                                    : glm::mat4(1.0f));
    skin_begin_.push_back(static_cast<int>(inverse_bind_.size()));
  }

  // glm::quat holds (x, y, z, w) in memory, as glTF's keys: rotations are written in place.
  static_assert(offsetof(glm::quat, x) == 0 && offsetof(glm::quat, w) == 3 * sizeof(float));
  const auto float_offset = [](int node, scene::TargetPath path) {
    const size_t member = path == scene::TargetPath::Translation ? offsetof(scene::Transform, translation)
                          : path == scene::TargetPath::Rotation  ? offsetof(scene::Transform, rotation)
                                                                 : offsetof(scene::Transform, scale);
    return static_cast<int>((static_cast<size_t>(node) * sizeof(scene::Transform) + member) / sizeof(float));
  };
  static_assert(sizeof(scene::Transform) % sizeof(float) == 0);

  size_t scratch = 4;
  animated_begin_.push_back(0);
  for (const scene::Animation& animation : asset.animations) {
    AnimationChannels ranges{};
    ranges.generic.begin = static_cast<int>(channels_.size());
    ranges.vec3.begin = static_cast<int>(vec3_channels_.size());
    ranges.rotation.begin = static_cast<int>(rotation_channels_.size());
    ranges.constant.begin = static_cast<int>(constant_channels_.size());
    ranges.timelines.begin = static_cast<int>(timelines_.size());
    for (const scene::Channel& ch : animation.channels) {
      if (ch.node < 0 || ch.node >= node_count) continue;
      if (ch.sampler < 0 || ch.sampler >= static_cast<int>(animation.samplers.size())) continue;
      const scene::Sampler& s = animation.samplers[ch.sampler];
      if (!sampler_ok(s)) continue;
      const int expected = expected_components(ch.path);
      if (expected > 0 && s.components != expected) continue;
      if (ch.path != scene::TargetPath::Weights) animated_nodes_.push_back(ch.node);
      const int keys = static_cast<int>(s.times.size());
      const bool linear = s.interpolation == scene::Interpolation::Linear;
      if (ch.path != scene::TargetPath::Weights && s.interpolation != scene::Interpolation::CubicSpline) {
        // Constant: every key's value equals the first (STEP or LINEAR give that value at any time).
        const size_t width = static_cast<size_t>(s.components);
        bool constant = true;
        for (size_t k = 1; k < static_cast<size_t>(keys) && constant; ++k)
          constant = std::memcmp(&s.values[k * width], &s.values[0], width * sizeof(float)) == 0;
        if (constant) {
          ConstantChannel c{{0, 0, 0, 0}, s.components, float_offset(ch.node, ch.path)};
          std::copy(s.values.begin(), s.values.begin() + static_cast<std::ptrdiff_t>(width), c.value);
          constant_channels_.push_back(c);
          continue;
        }
      }
      if (linear && keys >= 2 && ch.path != scene::TargetPath::Weights) {
        int timeline = ranges.timelines.begin;
        for (; timeline < static_cast<int>(timelines_.size()); ++timeline) {
          const Timeline& line = timelines_[timeline];
          if (line.times == s.times.data() ||
              (line.last == keys - 1 &&
               std::memcmp(line.times, s.times.data(), static_cast<size_t>(keys) * sizeof(float)) == 0))
            break;
        }
        if (timeline == static_cast<int>(timelines_.size()))
          timelines_.push_back(Timeline{s.times.data(), keys - 1, 0, -1, 0, 0.0f});
        const LinearChannel c{s.values.data(), timeline, float_offset(ch.node, ch.path),
                              static_cast<int>(arcs_.size())};
        if (ch.path == scene::TargetPath::Rotation) {
          for (int k = 0; k + 1 < keys; ++k)
            arcs_.push_back(rotation_arc(&s.values[4 * static_cast<size_t>(k)],
                                         &s.values[4 * static_cast<size_t>(k) + 4]));
          rotation_channels_.push_back(c);
        } else {
          vec3_channels_.push_back(c);
        }
        continue;
      }
      Channel c{&s, ch.node, s.components, ch.path, 0};
      if (ch.path == scene::TargetPath::Weights) {
        c.width = std::min(c.width, static_cast<int>(pose_.morph_weights[ch.node].size()));
        if (c.width == 0) continue;  // no mesh or no targets: nothing to drive
      }
      scratch = std::max(scratch, static_cast<size_t>(s.components));
      channels_.push_back(c);
    }
    ranges.generic.end = static_cast<int>(channels_.size());
    ranges.vec3.end = static_cast<int>(vec3_channels_.size());
    // Runs of one timeline: the channels sorted by timeline (stable; sort_by_timeline says when not).
    {
      sort_by_timeline(vec3_channels_.begin() + ranges.vec3.begin, vec3_channels_.end());
      ranges.vec3_runs.begin = static_cast<int>(vec3_runs_.size());
      for (int i = ranges.vec3.begin; i < ranges.vec3.end;) {
        int j = i + 1;
        while (j < ranges.vec3.end && vec3_channels_[j].timeline == vec3_channels_[i].timeline) ++j;
        vec3_runs_.push_back({vec3_channels_[i].timeline, i, j});
        i = j;
      }
      ranges.vec3_runs.end = static_cast<int>(vec3_runs_.size());
    }
    ranges.rotation.end = static_cast<int>(rotation_channels_.size());
    // Sets of one timeline where possible: the channels sorted by timeline (as the vec3 runs).
    sort_by_timeline(rotation_channels_.begin() + ranges.rotation.begin, rotation_channels_.end());
    ranges.rotation_sets.begin = static_cast<int>(rotation_sets_.size());
    for (int i = ranges.rotation.begin; i < ranges.rotation.end; i += 4) {
      RotationSet set{};
      set.lanes = std::min(4, ranges.rotation.end - i);
      for (int l = 0; l < 4; ++l) {
        const LinearChannel& c = rotation_channels_[i + std::min(l, set.lanes - 1)];
        set.values[l] = c.values;
        set.timeline[l] = c.timeline;
        set.arcs[l] = c.arcs;
        set.out[l] = c.out;
      }
      set.shared = set.timeline[0] == set.timeline[1] && set.timeline[0] == set.timeline[2] &&
                   set.timeline[0] == set.timeline[3];
      if (set.shared) {
        const int keys = timelines_[set.timeline[0]].last + 1;
        set.keys = static_cast<int>(set_keys_.size());
        set.arc_soa = static_cast<int>(set_arcs_.size());
        for (int k = 0; k < keys; ++k)
          for (int j = 0; j < 4; ++j)
            for (int l = 0; l < 4; ++l) set_keys_.push_back(set.values[l][4 * k + j]);
        for (int k = 0; k + 1 < keys; ++k) {
          for (int l = 0; l < 4; ++l) set_arcs_.push_back(arcs_[set.arcs[l] + k].angle);
          for (int l = 0; l < 4; ++l) set_arcs_.push_back(arcs_[set.arcs[l] + k].signed_inv_sinc);
        }
      }
      rotation_sets_.push_back(set);
    }
    ranges.rotation_sets.end = static_cast<int>(rotation_sets_.size());
    ranges.constant.end = static_cast<int>(constant_channels_.size());
    ranges.timelines.end = static_cast<int>(timelines_.size());
    animation_channels_.push_back(ranges);
    animated_begin_.push_back(static_cast<int>(animated_nodes_.size()));
  }
  scratch_.resize(scratch);

  select(-1);
}

void Evaluator::select(int animation) {
  // Channels overwrite what they drive on every call, so the rest values need restoring only when
  // the set of channels changes.
  std::copy(rest_.begin(), rest_.end(), pose_.local.begin());
  for (size_t n = 0; n < rest_weights_.size(); ++n)
    std::copy(rest_weights_[n].begin(), rest_weights_[n].end(), pose_.morph_weights[n].begin());
  for (size_t n = 0; n < use_matrix_.size(); ++n) use_matrix_[n] = asset_.nodes[n].has_matrix ? 1 : 0;
  if (animation >= 0)
    for (int i = animated_begin_[animation]; i < animated_begin_[animation + 1]; ++i)
      use_matrix_[animated_nodes_[i]] = 0;
  current_ = animation;
  build_steps();
}

const Pose& Evaluator::evaluate(int animation, float time) {
  sample_local(animation, time);
  return finish();
}

GLSKIN_INLINE void Evaluator::sample_local_body(int animation, float time) {
  if (animation < 0 || animation >= static_cast<int>(asset_.animations.size())) animation = -1;
  if (animation != current_) select(animation);

  if (animation < 0) return;
  const AnimationChannels& ranges = animation_channels_[animation];
  float* local = reinterpret_cast<float*>(pose_.local.data());

  for (int i = ranges.constant.begin; i < ranges.constant.end; ++i) {
    const ConstantChannel& c = constant_channels_[i];
    float* out = local + c.out;
    out[0] = c.value[0];  // width 3 or 4: three always, the fourth for rotations
    out[1] = c.value[1];
    out[2] = c.value[2];
    if (c.width == 4) out[3] = c.value[3];
  }
  // LINEAR, the sampler's rules (sample.hpp): clamp outside the keys, a NaN time reads as the first.
  // Each timeline's interval k and fraction u, or k = -1 and the clamped key.
  for (int l = ranges.timelines.begin; l < ranges.timelines.end; ++l) {
    Timeline& c = timelines_[l];
    c.k = -1;
    if (!(time > c.times[0])) {
      c.cursor = 0;
      c.key = 0;
      continue;
    }
    if (time >= c.times[c.last]) {
      c.cursor = c.last - 1;
      c.key = c.last;
      continue;
    }
    int k = c.cursor;  // forward playback: the same interval or the next one, without a call
    if (!(c.times[k] <= time)) {
      k = find_key(c.times, c.last + 1, time, c.cursor);
    } else if (!(time < c.times[k + 1])) {
      if (time < c.times[k + 2]) {  // k + 2 ≤ last, since time < times[last]
        c.cursor = ++k;
      } else {
        k = find_key(c.times, c.last + 1, time, c.cursor);
      }
    }
    c.k = k;
    c.u = (time - c.times[k]) / (c.times[k + 1] - c.times[k]);
  }
  const Timeline* lines = timelines_.data();

  for (int r = ranges.vec3_runs.begin; r < ranges.vec3_runs.end; ++r) {
    const Vec3Run& run = vec3_runs_[r];
    const Timeline& line = lines[run.timeline];
    const LinearChannel* c = vec3_channels_.data() + run.begin;
    const LinearChannel* const end = vec3_channels_.data() + run.end;
    if (line.k < 0) {
      const int at = 3 * line.key;
      for (; c != end; ++c)
        for (int j = 0; j < 3; ++j) local[c->out + j] = c->values[at + j];
      continue;
    }
    const int at = 3 * line.k;
#if defined(__SSE2__)
    // The three lanes at once, the same operations as below: a = v[0..3], b = v[3..5] from v[2..5] (both
    // loads stay inside the keys: k + 1 is a key); the fourth lane is not stored.
    const __m128 u = _mm_set1_ps(line.u);
    for (; c != end; ++c) {
      const float* v = c->values + at;
      float* out = local + c->out;
      const __m128 a = _mm_loadu_ps(v), b2 = _mm_loadu_ps(v + 2);
      const __m128 b = _mm_shuffle_ps(b2, b2, _MM_SHUFFLE(3, 3, 2, 1));
      const __m128 r = _mm_add_ps(a, _mm_mul_ps(u, _mm_sub_ps(b, a)));
      _mm_storel_pi(reinterpret_cast<__m64*>(out), r);
      _mm_store_ss(out + 2, _mm_movehl_ps(r, r));
    }
#else
    const float u = line.u;
    for (; c != end; ++c) {
      const float* v = c->values + at;
      for (int j = 0; j < 3; ++j) local[c->out + j] = v[j] + u * (v[j + 3] - v[j]);
    }
#endif
  }

  int i = ranges.rotation.begin;
  const RotationArc* arcs = arcs_.data();
#if defined(__SSE2__)
  // Four rotation channels at a time, structure of arrays: slerp_along's operations lane by lane in the
  // same order, so the results equal the scalar path bit for bit (tests/anim test_compose
  // SimdRotationsEqualTheScalarSampler). A set with a clamped lane is done by the scalar code.
  const __m128 one = _mm_set1_ps(1.0f);
  const __m128 sign_bit = _mm_set1_ps(-0.0f);
  const auto sinc = [](__m128 y) {  // sinc_half_turn, lane by lane
    const __m128 z = _mm_mul_ps(y, y);
    __m128 p = _mm_add_ps(_mm_set1_ps(kSinc4), _mm_mul_ps(z, _mm_set1_ps(kSinc5)));
    p = _mm_add_ps(_mm_set1_ps(kSinc3), _mm_mul_ps(z, p));
    p = _mm_add_ps(_mm_set1_ps(kSinc2), _mm_mul_ps(z, p));
    p = _mm_add_ps(_mm_set1_ps(kSinc1), _mm_mul_ps(z, p));
    return _mm_add_ps(_mm_set1_ps(1.0f), _mm_mul_ps(z, p));
  };
  // A set (rotation_sets_) of 1..3 channels repeats its last channel in the spare lanes.
  for (int r = ranges.rotation_sets.begin; r < ranges.rotation_sets.end; ++r) {
    const RotationSet& c = rotation_sets_[r];
    if (c.lanes == 1) {  // one channel: the scalar code costs less than four lanes
      sample_rotation_scalar(c.values[0], c.arcs[0], c.out[0], lines[c.timeline[0]], arcs, local);
      continue;
    }
    // The four lanes' key intervals and fractions: read once when they share a timeline (the usual case).
    int k0, k1, k2, k3;
    __m128 u;
    if (c.shared) {
      const Timeline& l = lines[c.timeline[0]];
      k0 = k1 = k2 = k3 = l.k;
      u = _mm_set1_ps(l.u);
    } else {
      const Timeline &l0 = lines[c.timeline[0]], &l1 = lines[c.timeline[1]], &l2 = lines[c.timeline[2]],
                     &l3 = lines[c.timeline[3]];
      k0 = l0.k, k1 = l1.k, k2 = l2.k, k3 = l3.k;
      u = _mm_setr_ps(l0.u, l1.u, l2.u, l3.u);
    }
    if ((k0 | k1 | k2 | k3) < 0) {  // a clamped lane: the set by the scalar code
      for (int l = 0; l < c.lanes; ++l)
        sample_rotation_scalar(c.values[l], c.arcs[l], c.out[l], lines[c.timeline[l]], arcs, local);
      continue;
    }
    __m128 ax, ay, az, aw, bx, by, bz, bw, angle, inv;
    if (c.shared) {  // structure of arrays already: key k's lanes side by side
      const float* key = set_keys_.data() + c.keys + 16 * k0;
      ax = _mm_loadu_ps(key), ay = _mm_loadu_ps(key + 4), az = _mm_loadu_ps(key + 8),
      aw = _mm_loadu_ps(key + 12);
      bx = _mm_loadu_ps(key + 16), by = _mm_loadu_ps(key + 20), bz = _mm_loadu_ps(key + 24),
      bw = _mm_loadu_ps(key + 28);
      const float* arc = set_arcs_.data() + c.arc_soa + 8 * k0;
      angle = _mm_loadu_ps(arc);
      inv = _mm_loadu_ps(arc + 4);
    } else {
      const float *a0 = c.values[0] + 4 * k0, *a1 = c.values[1] + 4 * k1, *a2 = c.values[2] + 4 * k2,
                  *a3 = c.values[3] + 4 * k3;
      ax = _mm_loadu_ps(a0), ay = _mm_loadu_ps(a1), az = _mm_loadu_ps(a2), aw = _mm_loadu_ps(a3);
      _MM_TRANSPOSE4_PS(ax, ay, az, aw);
      bx = _mm_loadu_ps(a0 + 4), by = _mm_loadu_ps(a1 + 4), bz = _mm_loadu_ps(a2 + 4),
      bw = _mm_loadu_ps(a3 + 4);
      _MM_TRANSPOSE4_PS(bx, by, bz, bw);
      // The arcs: (angle, signed θ/sin θ) pairs of the four lanes, split into two registers.
      const __m128 arc01 =
          _mm_loadh_pi(_mm_loadl_pi(_mm_setzero_ps(), reinterpret_cast<const __m64*>(arcs + c.arcs[0] + k0)),
                       reinterpret_cast<const __m64*>(arcs + c.arcs[1] + k1));
      const __m128 arc23 =
          _mm_loadh_pi(_mm_loadl_pi(_mm_setzero_ps(), reinterpret_cast<const __m64*>(arcs + c.arcs[2] + k2)),
                       reinterpret_cast<const __m64*>(arcs + c.arcs[3] + k3));
      angle = _mm_shuffle_ps(arc01, arc23, _MM_SHUFFLE(2, 0, 2, 0));
      inv = _mm_shuffle_ps(arc01, arc23, _MM_SHUFFLE(3, 1, 3, 1));
    }
    const __m128 v = _mm_sub_ps(one, u);
    const __m128 wa = _mm_mul_ps(_mm_mul_ps(v, _mm_andnot_ps(sign_bit, inv)), sinc(_mm_mul_ps(v, angle)));
    const __m128 wb = _mm_mul_ps(_mm_mul_ps(u, inv), sinc(_mm_mul_ps(u, angle)));
    __m128 qx = _mm_add_ps(_mm_mul_ps(wa, ax), _mm_mul_ps(wb, bx));
    __m128 qy = _mm_add_ps(_mm_mul_ps(wa, ay), _mm_mul_ps(wb, by));
    __m128 qz = _mm_add_ps(_mm_mul_ps(wa, az), _mm_mul_ps(wb, bz));
    __m128 qw = _mm_add_ps(_mm_mul_ps(wa, aw), _mm_mul_ps(wb, bw));
    _MM_TRANSPOSE4_PS(qx, qy, qz, qw);
    // A repeated lane computes its channel's value again, bit for bit, so storing it twice is harmless.
    _mm_storeu_ps(local + c.out[3], qw);
    _mm_storeu_ps(local + c.out[2], qz);
    _mm_storeu_ps(local + c.out[1], qy);
    _mm_storeu_ps(local + c.out[0], qx);
  }
  i = ranges.rotation.end;
#endif
  for (; i < ranges.rotation.end; ++i) {
    const LinearChannel& c = rotation_channels_[i];
    sample_rotation_scalar(c.values, c.arcs, c.out, lines[c.timeline], arcs, local);
  }

  float* scratch = scratch_.data();
  for (int i = ranges.generic.begin; i < ranges.generic.end; ++i) {
    Channel& c = channels_[i];
    switch (c.path) {
      case scene::TargetPath::Translation:
        sample(*c.sampler, time, false, &pose_.local[c.node].translation.x, c.cursor);
        break;
      case scene::TargetPath::Scale:
        sample(*c.sampler, time, false, &pose_.local[c.node].scale.x, c.cursor);
        break;
      case scene::TargetPath::Rotation:
        sample(*c.sampler, time, true, &pose_.local[c.node].rotation.x, c.cursor);
        break;
      case scene::TargetPath::Weights:
        sample(*c.sampler, time, false, scratch, c.cursor);
        std::copy(scratch, scratch + c.width, pose_.morph_weights[c.node].begin());
        break;
    }
  }
}

// The two builds of sample_local_body (hot.hpp).
struct Evaluator::SampleClones {
  GLSKIN_AVX static void avx(Evaluator& e, int animation, float time) {
    e.sample_local_body(animation, time);
  }
  static void baseline(Evaluator& e, int animation, float time) { e.sample_local_body(animation, time); }
};

void Evaluator::sample_local(int animation, float time) {
  if (hot::use_avx()) {
    SampleClones::avx(*this, animation, time);
  } else {
    SampleClones::baseline(*this, animation, time);
  }
}

}  // namespace glskin::anim

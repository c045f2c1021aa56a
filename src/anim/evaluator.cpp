#include "anim/evaluator.hpp"

#include "anim/compose.hpp"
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

}  // namespace

// The per-frame passes are built twice and picked at load time by the CPU (GCC function multi-versioning,
// an ifunc): an AVX build, whose three-operand VEX forms of the same SSE operations save the register
// copies of SSE2 code, and the baseline x86-64 one. Both do the same IEEE operations in the same order
// (AVX without FMA contracts nothing), so they give the same results.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
#define GLSKIN_HOT [[gnu::target_clones("avx", "default")]]
#else
#define GLSKIN_HOT
#endif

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

  skin_joints_.resize(asset.skins.size());
  pose_.palettes.resize(asset.skins.size());
  for (size_t s = 0; s < asset.skins.size(); ++s) {
    const std::vector<int>& joints = asset.skins[s].joints;
    skin_joints_[s].resize(joints.size());
    for (size_t j = 0; j < joints.size(); ++j)
      skin_joints_[s][j] = (joints[j] >= 0 && joints[j] < node_count) ? joints[j] : -1;
    pose_.palettes[s].assign(joints.size(), glm::mat4(1.0f));
  }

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
        const LinearChannel c{s.values.data(), timeline, float_offset(ch.node, ch.path)};
        (ch.path == scene::TargetPath::Rotation ? rotation_channels_ : vec3_channels_).push_back(c);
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
    ranges.rotation.end = static_cast<int>(rotation_channels_.size());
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
}

const Pose& Evaluator::evaluate(int animation, float time) {
  sample_local(animation, time);
  return finish();
}

GLSKIN_HOT void Evaluator::sample_local(int animation, float time) {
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

  for (int i = ranges.vec3.begin; i < ranges.vec3.end; ++i) {
    const LinearChannel& c = vec3_channels_[i];
    const Timeline& line = lines[c.timeline];
    float* out = local + c.out;
    if (line.k < 0) {
      for (int j = 0; j < 3; ++j) out[j] = c.values[3 * line.key + j];
      continue;
    }
    const float* v = c.values + 3 * line.k;
    const float u = line.u;
    for (int j = 0; j < 3; ++j) out[j] = v[j] + u * (v[j + 3] - v[j]);
  }

  int i = ranges.rotation.begin;
#if defined(__SSE2__)
  // Four rotation channels at a time, structure of arrays: interpolate_rotation's close-key formula
  // lane by lane with the same operations in the same order, so the results equal the scalar path bit
  // for bit (tests/anim test_evaluator SimdRotationsEqualTheScalarSampler). Clamped lanes and far keys
  // are redone by the scalar code.
  for (; i + 4 <= ranges.rotation.end; i += 4) {
    const float* a[4];
    float u[4] = {0, 0, 0, 0};
    int k[4];
    for (int l = 0; l < 4; ++l) {
      const LinearChannel& c = rotation_channels_[i + l];
      const Timeline& line = lines[c.timeline];
      k[l] = line.k;
      u[l] = line.k < 0 ? 0.0f : line.u;
      a[l] = c.values + 4 * (line.k < 0 ? line.key : line.k);
    }
    __m128 ax = _mm_loadu_ps(a[0]), ay = _mm_loadu_ps(a[1]), az = _mm_loadu_ps(a[2]), aw = _mm_loadu_ps(a[3]);
    _MM_TRANSPOSE4_PS(ax, ay, az, aw);
    // b = the next key; a clamped lane reads its own key twice (its result is replaced below).
    __m128 bx = _mm_loadu_ps(a[0] + (k[0] < 0 ? 0 : 4)), by = _mm_loadu_ps(a[1] + (k[1] < 0 ? 0 : 4)),
           bz = _mm_loadu_ps(a[2] + (k[2] < 0 ? 0 : 4)), bw = _mm_loadu_ps(a[3] + (k[3] < 0 ? 0 : 4));
    _MM_TRANSPOSE4_PS(bx, by, bz, bw);
    const __m128 uu = _mm_loadu_ps(u);
    __m128 d = _mm_add_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(ax, bx), _mm_mul_ps(ay, by)), _mm_mul_ps(az, bz)),
                          _mm_mul_ps(aw, bw));
    const __m128 sign = _mm_and_ps(_mm_cmplt_ps(d, _mm_setzero_ps()), _mm_set1_ps(-0.0f));
    d = _mm_xor_ps(d, sign);  // d × ±1
    const int close = _mm_movemask_ps(_mm_cmpge_ps(d, _mm_set1_ps(kCloseKeysDot)));
    const __m128 A = _mm_add_ps(
        _mm_set1_ps(1.0904f),
        _mm_mul_ps(d, _mm_add_ps(_mm_set1_ps(-3.2452f),
                                 _mm_mul_ps(d, _mm_sub_ps(_mm_set1_ps(3.55645f),
                                                          _mm_mul_ps(d, _mm_set1_ps(1.43519f)))))));
    const __m128 B =
        _mm_add_ps(_mm_set1_ps(0.848013f),
                   _mm_mul_ps(d, _mm_add_ps(_mm_set1_ps(-1.06021f), _mm_mul_ps(d, _mm_set1_ps(0.215638f)))));
    const __m128 h = _mm_sub_ps(uu, _mm_set1_ps(0.5f));
    const __m128 kk = _mm_add_ps(_mm_mul_ps(_mm_mul_ps(A, h), h), B);
    const __m128 v =
        _mm_add_ps(uu, _mm_mul_ps(_mm_mul_ps(_mm_mul_ps(uu, h), _mm_sub_ps(uu, _mm_set1_ps(1.0f))), kk));
    const __m128 wa = _mm_sub_ps(_mm_set1_ps(1.0f), v);
    const __m128 wb = _mm_xor_ps(v, sign);
    __m128 qx = _mm_add_ps(_mm_mul_ps(wa, ax), _mm_mul_ps(wb, bx));
    __m128 qy = _mm_add_ps(_mm_mul_ps(wa, ay), _mm_mul_ps(wb, by));
    __m128 qz = _mm_add_ps(_mm_mul_ps(wa, az), _mm_mul_ps(wb, bz));
    __m128 qw = _mm_add_ps(_mm_mul_ps(wa, aw), _mm_mul_ps(wb, bw));
    const __m128 n =
        _mm_add_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(qx, qx), _mm_mul_ps(qy, qy)), _mm_mul_ps(qz, qz)),
                   _mm_mul_ps(qw, qw));
    const __m128 inv = _mm_div_ps(_mm_set1_ps(1.0f), _mm_sqrt_ps(n));
    qx = _mm_mul_ps(qx, inv);
    qy = _mm_mul_ps(qy, inv);
    qz = _mm_mul_ps(qz, inv);
    qw = _mm_mul_ps(qw, inv);
    _MM_TRANSPOSE4_PS(qx, qy, qz, qw);
    if (close == 0xf && (k[0] | k[1] | k[2] | k[3]) >= 0) {  // the usual case: four close keys inside
      _mm_storeu_ps(local + rotation_channels_[i].out, qx);
      _mm_storeu_ps(local + rotation_channels_[i + 1].out, qy);
      _mm_storeu_ps(local + rotation_channels_[i + 2].out, qz);
      _mm_storeu_ps(local + rotation_channels_[i + 3].out, qw);
      continue;
    }
    const __m128 lanes[4] = {qx, qy, qz, qw};
    for (int l = 0; l < 4; ++l) {
      float* out = local + rotation_channels_[i + l].out;
      if (k[l] < 0) {
        for (int j = 0; j < 4; ++j) out[j] = a[l][j];
      } else if (close & (1 << l)) {
        _mm_storeu_ps(out, lanes[l]);
      } else {
        interpolate_rotation(a[l], a[l] + 4, u[l], out);
      }
    }
  }
#endif
  for (; i < ranges.rotation.end; ++i) {
    const LinearChannel& c = rotation_channels_[i];
    const Timeline& line = lines[c.timeline];
    float* out = local + c.out;
    if (line.k < 0) {
      for (int j = 0; j < 4; ++j) out[j] = c.values[4 * line.key + j];
      continue;
    }
    interpolate_rotation(c.values + 4 * line.k, c.values + 4 * line.k + 4, line.u, out);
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

const Pose& Evaluator::finish_from(const std::vector<scene::Transform>& local) {
  const size_t count = std::min(local.size(), pose_.local.size());
  std::copy(local.begin(), local.begin() + static_cast<std::ptrdiff_t>(count), pose_.local.begin());
  return finish();
}

const Pose& Evaluator::finish() {
  update_world();
  update_palettes();
  return pose_;
}

GLSKIN_HOT void Evaluator::update_world() {
  glm::mat4* world = pose_.world.data();
  const scene::Transform* local = pose_.local.data();
  for (int n : order_) {
    const int p = parent_[n];
    if (use_matrix_[n]) {
      world[n] = p >= 0 ? affine_mul(world[p], asset_.nodes[n].matrix) : asset_.nodes[n].matrix;
    } else {
      if (p >= 0) {
        world_from_parent(world[p], local[n], world[n]);
      } else {
        world[n] = compose_trs(local[n]);
      }
    }
  }
}

GLSKIN_HOT void Evaluator::update_palettes() {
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

}  // namespace glskin::anim

#include "anim/evaluator.hpp"

#include "anim/compose.hpp"
#include "anim/sample.hpp"

#include <algorithm>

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

  size_t scratch = 4;
  channel_begin_.reserve(asset.animations.size() + 1);
  for (const scene::Animation& animation : asset.animations) {
    channel_begin_.push_back(static_cast<int>(channels_.size()));
    for (const scene::Channel& ch : animation.channels) {
      if (ch.node < 0 || ch.node >= node_count) continue;
      if (ch.sampler < 0 || ch.sampler >= static_cast<int>(animation.samplers.size())) continue;
      const scene::Sampler& s = animation.samplers[ch.sampler];
      if (!sampler_ok(s)) continue;
      const int expected = expected_components(ch.path);
      if (expected > 0 && s.components != expected) continue;
      Channel c{&s, ch.node, s.components, ch.path, 0};
      if (ch.path == scene::TargetPath::Weights) {
        c.width = std::min(c.width, static_cast<int>(pose_.morph_weights[ch.node].size()));
        if (c.width == 0) continue;  // no mesh or no targets: nothing to drive
      }
      scratch = std::max(scratch, static_cast<size_t>(s.components));
      channels_.push_back(c);
    }
  }
  channel_begin_.push_back(static_cast<int>(channels_.size()));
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
    for (int i = channel_begin_[animation]; i < channel_begin_[animation + 1]; ++i)
      if (channels_[i].path != scene::TargetPath::Weights) use_matrix_[channels_[i].node] = 0;
  current_ = animation;
}

const Pose& Evaluator::evaluate(int animation, float time) {
  sample_local(animation, time);
  return finish();
}

void Evaluator::sample_local(int animation, float time) {
  if (animation < 0 || animation >= static_cast<int>(asset_.animations.size())) animation = -1;
  if (animation != current_) select(animation);

  if (animation >= 0) {
    float* scratch = scratch_.data();
    for (int i = channel_begin_[animation]; i < channel_begin_[animation + 1]; ++i) {
      Channel& c = channels_[i];
      switch (c.path) {
        case scene::TargetPath::Translation:
          sample(*c.sampler, time, false, &pose_.local[c.node].translation.x, c.cursor);
          break;
        case scene::TargetPath::Scale:
          sample(*c.sampler, time, false, &pose_.local[c.node].scale.x, c.cursor);
          break;
        case scene::TargetPath::Rotation:
          sample(*c.sampler, time, true, scratch, c.cursor);
          // glTF stores (x, y, z, w); glm::quat constructs as (w, x, y, z).
          pose_.local[c.node].rotation = glm::quat(scratch[3], scratch[0], scratch[1], scratch[2]);
          break;
        case scene::TargetPath::Weights:
          sample(*c.sampler, time, false, scratch, c.cursor);
          std::copy(scratch, scratch + c.width, pose_.morph_weights[c.node].begin());
          break;
      }
    }
  }
}

const Pose& Evaluator::finish_from(const std::vector<scene::Transform>& local) {
  const size_t count = std::min(local.size(), pose_.local.size());
  std::copy(local.begin(), local.begin() + static_cast<std::ptrdiff_t>(count), pose_.local.begin());
  return finish();
}

const Pose& Evaluator::finish() {
  for (int n : order_) {
    const glm::mat4 local = use_matrix_[n] ? asset_.nodes[n].matrix : compose_trs(pose_.local[n]);
    const int p = parent_[n];
    pose_.world[n] = p >= 0 ? affine_mul(pose_.world[p], local) : local;
  }

  for (size_t s = 0; s < skin_joints_.size(); ++s) {
    const std::vector<int>& joints = skin_joints_[s];
    const std::vector<glm::mat4>& inverse_bind = asset_.skins[s].inverse_bind_matrices;
    std::vector<glm::mat4>& palette = pose_.palettes[s];
    for (size_t j = 0; j < joints.size(); ++j) {
      const glm::mat4 world = joints[j] >= 0 ? pose_.world[joints[j]] : glm::mat4(1.0f);
      palette[j] = j < inverse_bind.size() ? affine_mul(world, inverse_bind[j]) : world;
    }
  }
  return pose_;
}

}  // namespace glskin::anim

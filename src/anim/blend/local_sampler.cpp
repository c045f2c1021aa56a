#include "anim/blend/local_sampler.hpp"

#include "anim/sample.hpp"

#include <algorithm>

namespace glskin::anim {

bool is_usable_trs_channel(const scene::Asset& asset, const scene::Animation& clip,
                           const scene::Channel& ch) {
  if (ch.path == scene::TargetPath::Weights) return false;
  if (ch.node < 0 || ch.node >= static_cast<int>(asset.nodes.size())) return false;
  if (ch.sampler < 0 || ch.sampler >= static_cast<int>(clip.samplers.size())) return false;
  const scene::Sampler& s = clip.samplers[ch.sampler];
  const int expected = ch.path == scene::TargetPath::Rotation ? 4 : 3;
  if (s.components != expected || s.times.empty()) return false;
  const size_t per_key = s.interpolation == scene::Interpolation::CubicSpline ? 3 : 1;
  return s.values.size() >= s.times.size() * per_key * static_cast<size_t>(s.components);
}

LocalSampler::LocalSampler(const scene::Asset& asset, int clip) : asset_(asset) {
  rest_.reserve(asset.nodes.size());
  for (const scene::Node& node : asset.nodes) rest_.push_back(node.rest);
  size_t most = 0;
  for (const scene::Animation& a : asset.animations) most = std::max(most, a.channels.size());
  channels_.reserve(most);
  cursors_.reserve(most);
  set_clip(clip);
}

void LocalSampler::set_clip(int clip) {
  channels_.clear();
  cursors_.clear();
  clip_ = (clip >= 0 && clip < static_cast<int>(asset_.animations.size())) ? clip : -1;
  if (clip_ < 0) return;
  const scene::Animation& a = asset_.animations[clip_];
  for (const scene::Channel& ch : a.channels) {
    if (!is_usable_trs_channel(asset_, a, ch)) continue;
    channels_.push_back({&a.samplers[ch.sampler], ch.node, ch.path});
    cursors_.push_back(0);
  }
}

float LocalSampler::duration() const {
  return clip_ >= 0 ? asset_.animations[clip_].duration : 0.0f;
}

void LocalSampler::sample(float time, std::vector<scene::Transform>& out) {
  out.resize(rest_.size());
  std::copy(rest_.begin(), rest_.end(), out.begin());
  float q[4];
  for (size_t i = 0; i < channels_.size(); ++i) {
    const Channel& c = channels_[i];
    scene::Transform& t = out[c.node];
    switch (c.path) {
      case scene::TargetPath::Translation:
        anim::sample(*c.sampler, time, false, &t.translation.x, cursors_[i]);
        break;
      case scene::TargetPath::Scale:
        anim::sample(*c.sampler, time, false, &t.scale.x, cursors_[i]);
        break;
      case scene::TargetPath::Rotation:
        anim::sample(*c.sampler, time, true, q, cursors_[i]);
        t.rotation = glm::quat(q[3], q[0], q[1], q[2]);  // glTF (x, y, z, w) → glm (w, x, y, z)
        break;
      case scene::TargetPath::Weights:
        break;
    }
  }
}

}  // namespace glskin::anim

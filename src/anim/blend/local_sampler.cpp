#include "anim/blend/local_sampler.hpp"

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

LocalSampler::LocalSampler(const scene::Asset& asset, int clip) : asset_(asset), evaluator_(asset) {
  rest_.reserve(asset.nodes.size());
  for (const scene::Node& node : asset.nodes) rest_.push_back(node.rest);
  set_clip(clip);
}

void LocalSampler::set_clip(int clip) {
  clip_ = (clip >= 0 && clip < static_cast<int>(asset_.animations.size())) ? clip : -1;
}

float LocalSampler::duration() const {
  return clip_ >= 0 ? asset_.animations[clip_].duration : 0.0f;
}

void LocalSampler::sample(float time, std::vector<scene::Transform>& out) {
  evaluator_.sample_local(clip_, time);
  const std::vector<scene::Transform>& local = evaluator_.pose().local;
  out.resize(local.size());
  std::copy(local.begin(), local.end(), out.begin());
}

}  // namespace glskin::anim

#include "anim/blend/blend_evaluator.hpp"

#include "anim/blend/additive.hpp"
#include "anim/blend/blend.hpp"
#include "anim/blend/crossfade.hpp"
#include "anim/blend/finish_pose.hpp"
#include "anim/blend/mask.hpp"
#include "anim/blend/playback.hpp"

#include <algorithm>
#include <cmath>

namespace glskin::anim {

namespace {

// Σ wᵢ mᵢ for small steps (or constant weights): xz and yaw averaged. Exact for translation; for yaw
// it is the first-order blend of turning rates, as blend trees mix root velocities.
PlanarMotion scaled(const PlanarMotion& m, float w) {
  return {m.xz * w, m.yaw * w};
}
PlanarMotion plus(const PlanarMotion& a, const PlanarMotion& b) {
  return {a.xz + b.xz, a.yaw + b.yaw};
}

constexpr float kFadeStep = 1.0f / 120.0f;

}  // namespace

std::string BlendEvaluator::init(const scene::Asset& asset, const BlendOptions& options) {
  asset_ = nullptr;
  restricted_ = false;
  options_ = options;
  layers_.clear();
  std::vector<ClipWeight> clips;
  if (options.has_crossfade) {
    clips = {{options.crossfade.from, 1.0f}, {options.crossfade.to, 0.0f}};
  } else if (!options.blend.empty()) {
    clips = options.blend;
  } else {
    clips = {{options.clip, 1.0f}};
  }
  const int clip_count = static_cast<int>(asset.animations.size());
  for (const ClipWeight& cw : clips) {
    if (cw.clip >= clip_count) return "animation " + std::to_string(cw.clip) + " out of range";
    Layer layer;
    layer.sampler = std::make_unique<LocalSampler>(asset, cw.clip);
    layer.duration = layer.sampler->duration();
    layer.weight = cw.weight;
    layer.sampler->sample(0.0f, layer.local);
    if (options.root_motion && cw.clip >= 0)
      if (std::string e = layer.motion.init(asset, cw.clip); !e.empty()) return e;
    layers_.push_back(std::move(layer));
  }
  blend_layers_.assign(layers_.size(), BlendLayer{});
  morph_layers_.assign(layers_.size(), MorphLayer{});
  {
    LocalSampler rest(asset, -1);  // the rest weights (node.weights, else mesh.weights) at their sizes
    rest.sample(0.0f, local_);
    rest_morph_ = rest.morph_weights();
    morph_ = rest_morph_;
  }

  const size_t node_count = asset.nodes.size();
  mask_.clear();
  if (options.mask_root >= 0)
    if (std::string e = make_subtree_mask(asset, options.mask_root, mask_); !e.empty()) return "--mask: " + e;

  additive_.reset();
  if (options.has_additive) {
    if (options.additive.clip < 0 || options.additive.clip >= clip_count)
      return "--additive: no such animation";
    additive_ = std::make_unique<LocalSampler>(asset, options.additive.clip);
    if (options.additive_reference == AdditiveReference::RestPose)
      additive_reference_ = additive_->rest();
    else
      additive_->sample(asset.animations[options.additive.clip].start, additive_reference_);
    additive_reference_morph_ =
        options.additive_reference == AdditiveReference::RestPose ? rest_morph_ : additive_->morph_weights();
    additive_->sample(0.0f, additive_local_);
    additive_delta_.resize(node_count);
  }
  local_.resize(node_count);
  asset_ = &asset;
  evaluate(0.0f);  // sizes the pose
  return {};
}

void BlendEvaluator::restrict_world(const std::vector<int>& nodes) {
  if (!asset_) return;
  restricted_ = !nodes.empty();
  subset_ = restricted_ ? anim::world_subset(*asset_, nodes) : WorldSubset{};
}

void BlendEvaluator::sample_layer(Layer& layer) {
  layer.sampler->sample(wrap_time(layer.time, layer.duration), layer.local);
  if (layer.motion.ready()) layer.motion.remove(layer.local);
}

PlanarMotion BlendEvaluator::crossfade_motion(float time) {
  // Before the fade: `from` alone. During it: weighted moves composed step by step. After it: `to`.
  const CrossFade& fade = options_.crossfade;
  Layer& from = layers_[0];
  Layer& to = layers_[1];
  auto at = [&](float t) { return crossfade_at(fade, from.duration, to.duration, t); };
  if (time <= fade.start) return from.motion.travelled(at(time).from_time);
  PlanarMotion m = from.motion.travelled(at(fade.start).from_time);
  const float fade_end = fade.start + std::max(fade.duration, 0.0f);
  const float until = std::min(time, fade_end);
  // Bounded, so a fade of hours costs a bounded (if long) evaluate: the steps just get longer.
  const int steps = static_cast<int>(std::min(std::ceil((until - fade.start) / kFadeStep), 100000.0f));
  CrossFadeState a = at(fade.start);
  for (int i = 1; i <= steps; ++i) {
    const float t = i == steps ? until : fade.start + i * (until - fade.start) / steps;
    const CrossFadeState b = at(t);
    const float w = 0.5f * (a.weight + b.weight);
    m = compose(m, plus(scaled(from.motion.between(a.from_time, b.from_time), 1.0f - w),
                        scaled(to.motion.between(a.to_time, b.to_time), w)));
    a = b;
  }
  if (time > fade_end) m = compose(m, to.motion.between(at(fade_end).to_time, at(time).to_time));
  return m;
}

const Pose& BlendEvaluator::evaluate(float time) {
  if (!asset_) return pose_;
  if (!std::isfinite(time)) time = 0.0f;
  // Layer times and weights.
  if (options_.has_crossfade) {
    const CrossFadeState s = crossfade_at(options_.crossfade, layers_[0].duration, layers_[1].duration, time);
    layers_[0].time = s.from_time;
    layers_[1].time = s.to_time;
    layers_[0].weight = 1.0f - s.weight;
    layers_[1].weight = s.weight;
  } else if (options_.blend_sync) {
    // One phase for all: t over the weight-averaged duration (a blend tree's sync group).
    float total = 0.0f, length = 0.0f;
    for (const Layer& l : layers_) {
      total += l.weight;
      length += l.weight * l.duration;
    }
    const double phase = length > 0.0f ? static_cast<double>(time) * total / length : 0.0;
    for (Layer& l : layers_) l.time = static_cast<float>(phase * l.duration);
  } else {
    for (Layer& l : layers_) l.time = time;
  }

  // The base pose; with a mask and no additive layer the last clip is laid over the others.
  const bool over = !mask_.empty() && !additive_ && layers_.size() >= 2;
  const size_t averaged = over ? layers_.size() - 1 : layers_.size();
  const std::vector<scene::Transform>& rest = layers_[0].sampler->rest();
  std::copy(rest.begin(), rest.end(), local_.begin());
  for (size_t i = 0; i < layers_.size(); ++i) {
    Layer& l = layers_[i];
    const bool used = l.weight > kBlendThreshold;
    if (used) sample_layer(l);
    if (i < averaged) {
      blend_layers_[i] = BlendLayer{l.local, used ? l.weight : 0.0f, {}};
      morph_layers_[i] = MorphLayer{&l.sampler->morph_weights(), used ? l.weight : 0.0f, {}};
    }
  }
  blend_poses(std::span<const BlendLayer>(blend_layers_.data(), averaged), local_);
  copy_morph_weights(rest_morph_, morph_);
  blend_morph_weights(std::span<const MorphLayer>(morph_layers_.data(), averaged), morph_, kBlendThreshold);
  if (over) {
    blend_over(local_, layers_.back().local, layers_.back().weight, mask_);
    blend_morph_over(morph_, layers_.back().sampler->morph_weights(), layers_.back().weight, mask_);
  }

  if (additive_) {
    additive_->sample(wrap_time(time, additive_->duration()), additive_local_);
    make_additive_delta(additive_local_, additive_reference_, additive_delta_);
    add_layer(local_, additive_delta_, options_.additive.weight, mask_);
    add_morph_delta(morph_, additive_->morph_weights(), additive_reference_morph_, options_.additive.weight,
                    mask_);
  }

  if (options_.root_motion && layers_[0].motion.ready()) {
    if (options_.has_crossfade) {
      character_ = crossfade_motion(time);
    } else {
      // Each layer's weight at the root joint, as the blend above applied it.
      const int root = layers_[0].motion.root();
      float over_w = 0.0f;
      if (over) over_w = std::clamp(layers_.back().weight * mask_[root], 0.0f, 1.0f);
      float total = 0.0f;
      for (size_t i = 0; i < averaged; ++i) total += layers_[i].weight;
      PlanarMotion m;
      for (size_t i = 0; i < layers_.size(); ++i) {
        Layer& l = layers_[i];
        const float w = i < averaged ? (total > 0.0f ? l.weight / total : 0.0f) * (1.0f - over_w) : over_w;
        if (w > 0.0f && l.motion.ready()) m = plus(m, scaled(l.motion.travelled(l.time), w));
      }
      character_ = m;
    }
    layers_[0].motion.apply(character_, local_);
  }

  finish_pose(*asset_, local_, pose_, &morph_, world_subset());
  return pose_;
}

}  // namespace glskin::anim

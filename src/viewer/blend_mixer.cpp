#include "viewer/blend_mixer.hpp"

#include "anim/blend/playback.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <span>

namespace glskin::viewer {

void BlendMixer::reset(const scene::Asset& asset) {
  asset_ = &asset;
  layers_.clear();
  layers_.resize(asset.animations.size());
  for (size_t i = 0; i < layers_.size(); ++i) {
    Layer& layer = layers_[i];
    layer.sampler = std::make_unique<anim::LocalSampler>(asset, static_cast<int>(i));
    layer.duration = layer.sampler->duration();
    layer.sampler->sample(0.0f, layer.local);  // sizes the pose now, not on the first frame
  }
  anim::LocalSampler rest(asset, -1);
  rest_ = rest.rest();
  local_ = rest_;
  blend_layers_.assign(layers_.size(), anim::BlendLayer{});
}

const anim::Pose& BlendMixer::evaluate(const std::vector<float>& weights, float time,
                                       anim::Evaluator& evaluator) {
  std::copy(rest_.begin(), rest_.end(), local_.begin());
  for (size_t i = 0; i < layers_.size(); ++i) {
    Layer& layer = layers_[i];
    const float w = i < weights.size() ? weights[i] : 0.0f;
    // Unused layers are not sampled (their weight is 0 in the blend either way).
    const bool used = w > anim::kBlendThreshold;
    if (used) layer.sampler->sample(anim::wrap_time(time, layer.duration), layer.local);
    blend_layers_[i] = anim::BlendLayer{layer.local, used ? w : 0.0f, {}};
  }
  anim::blend_poses(blend_layers_, local_);
  return evaluator.finish_from(local_);
}

int single_clip(const std::vector<float>& weights) {
  int found = -1;
  for (size_t i = 0; i < weights.size(); ++i) {
    if (!(weights[i] > anim::kBlendThreshold)) continue;
    if (found >= 0) return -1;
    found = static_cast<int>(i);
  }
  return found;
}

bool parse_weights(const std::string& text, std::vector<float>& out) {
  out.clear();
  const char* p = text.c_str();
  while (true) {
    char* end = nullptr;
    const float w = std::strtof(p, &end);
    if (end == p || !std::isfinite(w) || w < 0.0f) return false;
    out.push_back(w);
    if (*end == '\0') return true;
    if (*end != ',') return false;
    p = end + 1;
  }
}

}  // namespace glskin::viewer

// The panel's "Blend" mode: every clip of the file at once, each with a weight, blended in local TRS
// (anim::blend_poses) and finished into world matrices and palettes by the model's Evaluator.
#pragma once

#include "anim/blend/blend.hpp"
#include "anim/blend/local_sampler.hpp"
#include "anim/evaluator.hpp"
#include "scene/asset.hpp"

#include <memory>
#include <string>
#include <vector>

namespace glskin::viewer {

class BlendMixer {
 public:
  // One sampler per clip of `asset` (which must outlive the mixer), all weights 0. Allocates.
  void reset(const scene::Asset& asset);
  bool ready() const { return asset_ != nullptr; }
  size_t clip_count() const { return layers_.size(); }

  // Blends every clip at `time` (wrapped at each clip's own duration, as `render --blend` does) with
  // `weights` (one per clip; missing = 0; normalized; all zero = the rest pose), then finishes the
  // pose with `evaluator.finish_from`. Allocates nothing after the first call.
  const anim::Pose& evaluate(const std::vector<float>& weights, float time, anim::Evaluator& evaluator);

  // The blended local pose of the last evaluate (one TRS per node).
  const std::vector<scene::Transform>& local() const { return local_; }

 private:
  struct Layer {
    std::unique_ptr<anim::LocalSampler> sampler;
    std::vector<scene::Transform> local;
    float duration = 0.0f;
  };
  const scene::Asset* asset_ = nullptr;
  std::vector<scene::Transform> rest_;
  std::vector<Layer> layers_;
  std::vector<anim::BlendLayer> blend_layers_;
  std::vector<scene::Transform> local_;
};

// The only clip with a weight above anim::kBlendThreshold, -1 when none or several are: a blend with
// one clip in it is that clip (bit for bit), so the viewer frames it as that clip.
int single_clip(const std::vector<float>& weights);

// Parses "W0,W1,..." (numbers >= 0) into `out`; false on anything else.
bool parse_weights(const std::string& text, std::vector<float>& out);

}  // namespace glskin::viewer

// Everything the blending options ask for, at one time: the thin end the CLI calls.
#pragma once

#include "anim/blend/blend.hpp"
#include "anim/blend/blend_options.hpp"
#include "anim/blend/finish_pose.hpp"
#include "anim/blend/local_sampler.hpp"
#include "anim/blend/morph_blend.hpp"
#include "anim/blend/root_motion.hpp"
#include "anim/pose.hpp"
#include "scene/asset.hpp"

#include <memory>
#include <string>
#include <vector>

namespace glskin::anim {

// Turns BlendOptions and a time into a Pose: samples each layer (every clip loops: time wraps at its
// duration), blends, cross-fades, lays the masked or additive layer on, moves the root by its
// accumulated ground-plane motion, then finish_pose(). Morph weights take the same way, with the
// same layer weights and mask (morph_blend.hpp). Times are the caller's clock in seconds,
// unwrapped (with --root-motion, time 2·D must be a loop further on than time D).
//
// Root motion: each layer is sampled in place (RootMotion::remove) and the character's motion is
// the layers' motions mixed by their weights at the root: exact for one clip and for constant weights
// (the mix of the clips' F(t)); during a cross-fade the weighted per-step moves are composed in steps
// of at most 1/120 s over the fade window, so evaluate(t) stays a pure function of t.
//
// The asset (compute_hierarchy done) must outlive this object. init() allocates; evaluate() does not.
//
// In a command (the whole integration):
//   anim::BlendTexts texts{opt.value_or("blend", ""), opt.value_or("crossfade", ""),
//                          opt.value_or("additive", ""), opt.value_or("mask", ""), opt.has("root-motion")};
//   anim::BlendOptions options;
//   if (std::string e = anim::parse_blend_options(asset, texts, animation, options); !e.empty()) fail(e);
//   anim::BlendEvaluator blender;
//   if (std::string e = blender.init(asset, options); !e.empty()) fail(e);
//   for (float t : times) { const anim::Pose& pose = blender.evaluate(t); ... }
class BlendEvaluator {
 public:
  std::string init(const scene::Asset& asset, const BlendOptions& options);
  const Pose& evaluate(float time);
  const Pose& pose() const { return pose_; }
  const PlanarMotion& character() const { return character_; }  // root motion at the last evaluate

  // Restricts evaluate()'s world pass to `nodes` and their ancestors (finish_pose's WorldSubset): the other
  // nodes' world matrices, and palette entries of joints among them, keep what they last held. For a
  // renderer (anim::render_nodes); `pose` evaluates every node. An empty list restores all nodes. Call after
  // init() (which drops it); allocates.
  void restrict_world(const std::vector<int>& nodes);
  const WorldSubset* world_subset() const { return restricted_ ? &subset_ : nullptr; }

 private:
  struct Layer {
    std::unique_ptr<LocalSampler> sampler;
    RootMotion motion;
    std::vector<scene::Transform> local;
    float duration = 0.0f;
    float weight = 0.0f;  // as given (blend layers), or set per evaluate (cross-fade)
    float time = 0.0f;    // unwrapped clip time at this evaluate
  };
  void sample_layer(Layer& layer);
  PlanarMotion crossfade_motion(float time);

  const scene::Asset* asset_ = nullptr;
  BlendOptions options_;
  std::vector<Layer> layers_;  // the base layers: one clip, the --blend clips, or from/to
  std::vector<BlendLayer> blend_layers_;
  std::unique_ptr<LocalSampler> additive_;
  std::vector<scene::Transform> additive_local_, additive_reference_, additive_delta_;
  std::vector<float> mask_;
  std::vector<scene::Transform> local_;
  std::vector<MorphLayer> morph_layers_;
  MorphWeights rest_morph_, additive_reference_morph_, morph_;
  PlanarMotion character_;
  WorldSubset subset_;
  bool restricted_ = false;
  Pose pose_;
};

}  // namespace glskin::anim

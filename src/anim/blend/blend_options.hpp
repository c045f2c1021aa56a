// The blending options of `glskin render` / `glskin pose`, parsed against an asset.
//
//   --blend 'CLIP:W,CLIP:W[,...][,sync]'   N-way blend, weights normalized; `sync` plays every clip at
//                                           one phase (t / the weight-averaged duration)
//   --crossfade 'FROM,TO,START,DURATION[,sync]'   fade FROM → TO over [START, START+DURATION] s
//   --additive 'CLIP:W[:first|rest]'       CLIP's difference to its first frame (or the rest pose)
//   --mask ROOT_JOINT                      restricts one layer to ROOT_JOINT's subtree: the additive
//                                           layer when there is one, else the last --blend clip, which
//                                           is then laid over the blend of the others with its weight
//                                           (clamped to [0, 1]) instead of being averaged in
//   --root-motion                          the root's ground-plane travel and yaw accumulate over loops
// A clip is a name, else an index. Every error is one line naming the option and what is wrong.
#pragma once

#include "anim/blend/additive.hpp"
#include "anim/blend/crossfade.hpp"
#include "scene/asset.hpp"

#include <string>
#include <vector>

namespace glskin::anim {

struct ClipWeight {
  int clip = -1;
  float weight = 0.0f;
};

struct BlendOptions {
  int clip = -1;                  // the plain clip (--animation) when neither blend nor crossfade
  std::vector<ClipWeight> blend;  // --blend
  bool blend_sync = false;
  bool has_crossfade = false;
  CrossFade crossfade;
  bool has_additive = false;
  ClipWeight additive;
  AdditiveReference additive_reference = AdditiveReference::FirstFrame;
  int mask_root = -1;  // --mask: a node index, -1 = none
  bool root_motion = false;
};

// The options' texts as the command line gave them; empty = not given.
struct BlendTexts {
  std::string blend, crossfade, additive, mask;
  bool root_motion = false;
  bool any() const {
    return !blend.empty() || !crossfade.empty() || !additive.empty() || !mask.empty() || root_motion;
  }
};

// A clip by name (first match), else by decimal index. "" or a reason naming the clips there are.
std::string find_clip(const scene::Asset& asset, const std::string& text, int& clip);

std::string parse_blend(const scene::Asset& asset, const std::string& text, std::vector<ClipWeight>& out,
                        bool& sync);
std::string parse_crossfade(const scene::Asset& asset, const std::string& text, CrossFade& out);
std::string parse_additive(const scene::Asset& asset, const std::string& text, ClipWeight& out,
                           AdditiveReference& reference);

// All of them, and how they combine: --blend and --crossfade exclude each other; --mask needs a layer
// to restrict; --root-motion needs a clip. `clip` is the --animation choice (-1 = none).
std::string parse_blend_options(const scene::Asset& asset, const BlendTexts& texts, int clip,
                                BlendOptions& out);

}  // namespace glskin::anim

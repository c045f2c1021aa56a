// The pose a command shows at a time: one clip (or the rest pose), or a blend of clips (--blend,
// --crossfade, --additive, --mask, --root-motion), then inverse kinematics on top (--ik-*).
// `render` and `pose` share it, so what `pose` prints is what `render` draws.
#pragma once

#include "anim/blend/blend_evaluator.hpp"
#include "anim/evaluator.hpp"
#include "anim/ik/ik.hpp"
#include "app/cli.hpp"
#include "scene/asset.hpp"

#include <memory>
#include <string>
#include <vector>

namespace glskin::app {

// The options PoseSource reads, for a command's spec.
std::vector<OptionSpec> pose_source_options();
// Whether any blending option was given (then frame times are not wrapped onto one clip).
bool blend_requested(const ParsedArgs& options);

class PoseSource {
 public:
  // `animation` is the --animation choice (-1 = none). Returns "" or a one-line reason. The asset must
  // outlive this object.
  std::string init(const scene::Asset& asset, int animation, const ParsedArgs& options);

  // The pose at `time` seconds (unwrapped caller time: blends loop their clips themselves).
  // Allocates nothing after the first call.
  const anim::Pose& evaluate(float time);

  // For a renderer: world matrices (and palettes) are then computed only for `nodes`, their ancestors and the
  // IK chain; the other nodes' world matrices are stale. Call after init(). `pose` never calls it: it prints
  // every node. Single clips and blends alike (BlendEvaluator::restrict_world).
  void restrict_world(std::vector<int> nodes);

  bool blends() const { return blender_ != nullptr; }
  bool uses_ik() const { return ik_; }
  const anim::ik::Result& last_ik_result() const { return ik_result_; }

 private:
  const scene::Asset* asset_ = nullptr;
  int animation_ = -1;
  std::unique_ptr<anim::Evaluator> evaluator_;
  std::unique_ptr<anim::BlendEvaluator> blender_;

  bool ik_ = false;
  anim::ik::Chain chain_;
  anim::ik::Target target_;
  anim::ik::Solver solver_ = anim::ik::Solver::JacobianDls;
  anim::ik::Options ik_options_;
  anim::ik::Workspace workspace_;
  anim::ik::Result ik_result_;
  anim::Pose blended_;                    // a copy of the blend's pose that IK may change
  std::vector<scene::Transform> solved_;  // its local TRS after IK, for finish_pose
};

}  // namespace glskin::app

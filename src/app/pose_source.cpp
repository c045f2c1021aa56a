#include "app/pose_source.hpp"

#include "anim/blend/finish_pose.hpp"

#include <glm/glm.hpp>

namespace glskin::app {

std::vector<OptionSpec> pose_source_options() {
  return {
      {"blend", "CLIP:W,CLIP:W", "N-way blend of clips (weights normalized; add ',sync' to match phases)"},
      {"crossfade", "A,B,START,DURATION",
       "fade from clip A to clip B over [START, START+DURATION] s (',sync')"},
      {"additive", "CLIP:W",
       "add CLIP's difference to its first frame with weight W (':rest' = to the rest pose)"},
      {"mask", "ROOT_JOINT", "restrict the additive (or the last --blend) layer to ROOT_JOINT's subtree"},
      {"root-motion", "", "move the character by its root's ground-plane travel and yaw, across loops"},
      {"ik-chain", "ROOT,TIP", "solve the joint chain ROOT..TIP (joint names) for --ik-target"},
      {"ik-target", "X,Y,Z", "world-space target for the chain's tip joint"},
      {"ik-solver", "S",
       "two-bone | ccd | fabrik | jacobian-transpose | jacobian-pinv | jacobian-dls "
       "(default: two-bone for 3 joints, else jacobian-dls)"},
      {"ik-weight", "W", "blend of the solved chain over the animation, 0..1 (default 1)"},
      {"ik-pole", "X,Y,Z", "world-space point the chain bends toward (knee or elbow direction)"},
      {"ik-iterations", "N", "iteration limit of the iterative solvers (default 100)"},
  };
}

bool blend_requested(const ParsedArgs& opt) {
  return opt.has("blend") || opt.has("crossfade") || opt.has("additive") || opt.has("mask") ||
         opt.has("root-motion");
}

namespace {

std::string split_pair(const std::string& text, std::string& a, std::string& b) {
  const auto comma = text.find(',');
  if (comma == std::string::npos || comma == 0 || comma + 1 >= text.size() ||
      text.find(',', comma + 1) != std::string::npos)
    return "--ik-chain " + text + ": expected ROOT_JOINT,TIP_JOINT";
  a = text.substr(0, comma);
  b = text.substr(comma + 1);
  return {};
}

bool parse_vec3(const std::string& text, glm::vec3& out) {
  std::vector<float> v;
  if (!parse_float_list(text, v) || v.size() != 3) return false;
  out = glm::vec3(v[0], v[1], v[2]);
  return true;
}

}  // namespace

std::string PoseSource::init(const scene::Asset& asset, int animation, const ParsedArgs& opt) {
  asset_ = &asset;
  animation_ = animation;
  const anim::BlendTexts texts{opt.value_or("blend", ""), opt.value_or("crossfade", ""),
                               opt.value_or("additive", ""), opt.value_or("mask", ""),
                               opt.has("root-motion")};
  if (texts.any()) {
    anim::BlendOptions options;
    if (std::string e = anim::parse_blend_options(asset, texts, animation, options); !e.empty()) return e;
    blender_ = std::make_unique<anim::BlendEvaluator>();
    if (std::string e = blender_->init(asset, options); !e.empty()) return e;
  } else {
    evaluator_ = std::make_unique<anim::Evaluator>(asset);
  }

  const bool any_ik = opt.has("ik-chain") || opt.has("ik-target") || opt.has("ik-solver") ||
                      opt.has("ik-weight") || opt.has("ik-pole") || opt.has("ik-iterations");
  if (!any_ik) return {};
  if (!opt.has("ik-chain") || !opt.has("ik-target"))
    return "inverse kinematics needs both --ik-chain and --ik-target";
  std::string root, tip;
  if (std::string e = split_pair(*opt.value("ik-chain"), root, tip); !e.empty()) return e;
  if (std::string e = anim::ik::find_chain(asset, root, tip, chain_); !e.empty()) return "--ik-chain: " + e;
  if (!parse_vec3(*opt.value("ik-target"), target_.position))
    return "--ik-target " + *opt.value("ik-target") + ": expected X,Y,Z";
  if (auto pole = opt.value("ik-pole")) {
    if (!parse_vec3(*pole, target_.pole)) return "--ik-pole " + *pole + ": expected X,Y,Z";
    target_.has_pole = true;
  }
  solver_ = chain_.nodes.size() == 3 ? anim::ik::Solver::TwoBone : anim::ik::Solver::JacobianDls;
  if (auto s = opt.value("ik-solver")) {
    auto parsed = anim::ik::parse_solver(*s);
    if (!parsed) return "--ik-solver " + *s + ": expected one of " + anim::ik::kSolverNames;
    solver_ = *parsed;
  }
  if (auto w = opt.value("ik-weight")) {
    if (!parse_float(*w, ik_options_.weight) || ik_options_.weight < 0.0f || ik_options_.weight > 1.0f)
      return "--ik-weight " + *w + ": expected a number from 0 to 1";
  }
  if (auto n = opt.value("ik-iterations")) {
    if (!parse_int(*n, ik_options_.max_iterations) || ik_options_.max_iterations < 1 ||
        ik_options_.max_iterations > 100000)
      return "--ik-iterations " + *n + ": expected 1 to 100000";
  }
  workspace_.prepare(chain_.nodes.size());
  ik_ = true;
  return {};
}

void PoseSource::restrict_world(std::vector<int> nodes) {
  nodes.insert(nodes.end(), chain_.nodes.begin(), chain_.nodes.end());  // IK reads and writes its chain
  if (evaluator_) evaluator_->restrict_world(nodes);
  if (blender_) blender_->restrict_world(nodes);
}

const anim::Pose& PoseSource::evaluate(float time) {
  if (evaluator_) {
    if (!ik_) return evaluator_->evaluate(animation_, time);
    // IK needs the sampled world matrices above the chain, then works on the local TRS.
    evaluator_->sample_local(animation_, time);
    evaluator_->update_world();
    ik_result_ =
        anim::ik::solve_pose(chain_, evaluator_->mutable_pose(), target_, solver_, ik_options_, workspace_);
    return evaluator_->finish();
  }
  const anim::Pose& blended = blender_->evaluate(time);
  if (!ik_) return blended;
  blended_ = blended;
  ik_result_ = anim::ik::solve_pose(chain_, blended_, target_, solver_, ik_options_, workspace_);
  solved_ = blended_.local;
  anim::finish_pose(*asset_, solved_, blended_, &blended_.morph_weights,  // IK keeps the blend's face
                    blender_->world_subset());
  return blended_;
}

}  // namespace glskin::app

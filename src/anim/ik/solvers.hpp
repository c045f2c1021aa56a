// Internal: one step of each solver, on a ChainPose. The driver (solve.cpp) owns the stopping rule.
#pragma once

#include "anim/ik/kinematics.hpp"

namespace glskin::anim::ik::detail {

// Analytic two-bone IK (joints 0, 1, 2): the law of cosines sets the middle angle, a rotation of the
// root aims the tip at the target, a swivel about the root→target line puts the middle joint on the
// pole's side. Unreachable targets: the chain straightens and points at the target.
void two_bone_solve(ChainPose& pose, const Target& target);

// One sweep of cyclic coordinate descent (Wang & Chen 1991): from the joint next to the tip to the
// root, each joint turns so the tip lies on its line to the target.
void ccd_sweep(ChainPose& pose, const Target& target);

// One forward-and-backward pass of FABRIK (Aristidou & Lasenby 2011) on the joint positions, then the
// joint rotations that place the joints there (so limits and the pose's own bone lengths apply).
void fabrik_pass(ChainPose& pose, const Target& target, Workspace& workspace);

// One Jacobian step Δθ = J⁺-like · e for `solver` (transpose, pseudo-inverse or damped least squares),
// with error clamping, a per-joint step limit and step halving when the error grows. `step_scale`
// carries the step control between iterations (start at 1). Returns false when no step improved.
bool jacobian_step(ChainPose& pose, const Target& target, const Options& options, Solver solver,
                   Workspace& workspace, float& step_scale);

// When the chain is straight and the target lies closer than its length, every solver above is at a
// singularity (nothing turns the tip along the chain's own line): bend the inner joints a little.
void unbend_singularity(ChainPose& pose, const Target& target, float tolerance);

}  // namespace glskin::anim::ik::detail

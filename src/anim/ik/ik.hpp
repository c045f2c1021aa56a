// Inverse kinematics: joint rotations of a chain from a target for its end effector (the tip joint's
// origin), analytically (two bones, law of cosines) or iteratively (CCD, FABRIK, Jacobian methods).
//
// The solvers work in place on a pose's local transforms (anim::Pose::local, indexed by node) and
// change only the rotations of the chain's joints; translations and scales stay, so bone lengths are
// kept. Forward kinematics is the glTF one (world = parent world · T · R · S), so joints may carry any
// rest rotation, translation and scale. Scale: uniform (and mirroring) scale anywhere is exact, since a
// world-space rotation about a joint maps to the local rotation A⁻¹ ΔR A (A = the parent's world 3×3),
// which is a rotation for a similarity; under non-uniform scale of an ancestor that product is
// orthonormalized, so one step is only approximately the intended one. The iterative solvers measure
// their error through the true forward kinematics and still converge; the two-bone solver assumes
// uniform scale to be exact.
#pragma once

#include "anim/ik/chain.hpp"
#include "anim/ik/limits.hpp"
#include "anim/pose.hpp"
#include "scene/asset.hpp"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace glskin::anim::ik {

enum class Solver : uint8_t { TwoBone, Ccd, Fabrik, JacobianTranspose, JacobianPseudoInverse, JacobianDls };

// For the command line's --ik-solver and its help text.
inline constexpr const char* kSolverNames =
    "two-bone|ccd|fabrik|jacobian-transpose|jacobian-pinv|jacobian-dls";
std::optional<Solver> parse_solver(std::string_view name);
const char* solver_name(Solver solver);

struct Target {
  glm::vec3 position{0.0f};  // world space, for the tip joint's origin
  // The lecture's (P, α): also an orientation for the tip joint (its world rotation). The Jacobian
  // solvers solve it with the position (6 × 3n Jacobian); the others place the position with the chain
  // and then turn the tip joint itself, which does not move its origin.
  bool has_orientation = false;
  glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};
  // Bend-plane control: the chain bends toward this world-space point (the knee or elbow points at
  // it). Without it the two-bone solver keeps the current bend plane. For the iterative solvers it is a
  // swivel of the whole chain about the root→tip line, which keeps the tip where it is; it is not
  // applied by the Jacobian solvers when an orientation is targeted (the swivel would turn the tip).
  bool has_pole = false;
  glm::vec3 pole{0.0f};
};

struct Options {
  int max_iterations = 100;
  float tolerance = 1e-5f;          // position error, as a fraction of the chain length
  float angle_tolerance = 1e-4f;    // orientation error, radians
  int stall_iterations = 8;         // stop when the error has not improved for this many iterations
  float stall_tolerance = 1e-3f;    // ... by more than this fraction of itself
  float damping = 0.05f;            // DLS λ, as a fraction of the chain length
  float max_step = 0.25f;           // Jacobian: the task-space error per step is clamped to this fraction
                                    // of the chain length (Buss 2004, "clamping the error")
  float max_joint_step = 0.5f;      // Jacobian: largest rotation of one joint per step, radians
  float orientation_weight = 1.0f;  // length per radian of orientation error, × the chain length
  float weight = 1.0f;  // blend with the incoming pose: 1 = the solved pose, 0 = unchanged (nothing is
                        // solved; the result reports the incoming pose, as with max_iterations 0)
};

enum class Status : uint8_t {
  Reached,        // the error is within tolerance
  MaxIterations,  // still improving when the iterations ran out
  Stalled,        // no progress (an unreachable target, or a limit in the way)
  InvalidInput,   // see Result::message; the pose is unchanged
};

struct Result {
  int iterations = 0;
  float error = 0.0f;        // final distance tip → target, world units (after blending)
  float angle_error = 0.0f;  // final orientation error in radians (0 without an orientation target)
  bool reached = false;      // error (and angle_error) within tolerance
  Status status = Status::InvalidInput;
  const char* message = "";  // for InvalidInput: why
};

// Scratch memory for a solve. Reused across solves of chains no longer than the first, a solve
// allocates nothing.
class Workspace {
 public:
  void prepare(std::size_t joints);

  std::vector<glm::mat4> world;     // per joint of the chain
  std::vector<glm::quat> incoming;  // the rotations before the solve (for blending)
  std::vector<glm::quat> saved;     // a step's starting rotations (for the Jacobian's step control)
  std::vector<glm::vec3> points;    // FABRIK's joint positions
  std::vector<float> lengths;       // FABRIK's bone lengths
  std::vector<double> jacobian;     // 6 × 3n, row-major
  std::vector<double> step;         // 3n joint-angle step
};

// Solves `chain` in place on `local` (one Transform per node, like anim::Pose::local).
// `root_parent_world` is the world matrix of the root's parent (identity for a scene root; with the
// evaluator, pose.world[chain.root_parent]). Every joint is clamped to its limit after every step.
// Stopping rule: the tolerance is met, max_iterations ran out, or the error stalled. A target out of
// reach gives the straight chain pointing at it (set directly: iterating toward it is slow, as the
// fully stretched chain is a singularity). A straight chain with a target inside its reach is bent a
// little first (0.2 rad per inner joint), since no solver can leave that singularity by itself.
// options.weight < 1 blends the result with the incoming rotations (see blend_rotations).
// Bad input (a chain index outside `local`, a chain of fewer than two joints, the two-bone solver on
// a chain that is not three joints, a non-finite target or pose) returns InvalidInput and changes
// nothing. No output is ever NaN.
Result solve_chain(const Chain& chain, std::vector<scene::Transform>& local,
                   const glm::mat4& root_parent_world, const Target& target, Solver solver,
                   const Options& options, Workspace& workspace);
// The same with a workspace of its own (allocates).
Result solve_chain(const Chain& chain, std::vector<scene::Transform>& local,
                   const glm::mat4& root_parent_world, const Target& target, Solver solver,
                   const Options& options = {});

// The same on an evaluated pose: solves pose.local with the root's parent world from pose.world (identity
// for a scene root). Afterwards pose.world and the palettes are stale for the chain's subtree until
// they are rebuilt from pose.local (the evaluator's recompute step).
Result solve_pose(const Chain& chain, Pose& pose, const Target& target, Solver solver, const Options& options,
                  Workspace& workspace);

// IK on top of animation: each chain joint's rotation becomes slerp(animated, solved, weight),
// weight clamped to [0, 1] (NaN = 0). `animated` holds the chain joints' rotations before the solve,
// in chain order; `local` holds the solved pose and receives the blend.
void blend_rotations(const Chain& chain, std::span<const glm::quat> animated,
                     std::vector<scene::Transform>& local, float weight);

// The world matrices of the chain's joints for `local` (forward kinematics, root first), e.g. to draw
// the chain or to measure the tip.
void chain_world(const Chain& chain, const std::vector<scene::Transform>& local,
                 const glm::mat4& root_parent_world, std::vector<glm::mat4>& world);

}  // namespace glskin::anim::ik

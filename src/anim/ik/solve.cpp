// The solve driver: validation, the stopping rule (tolerance, iterations, stall), pole, tip
// orientation and blending, shared by every solver.
#include "anim/ik/ik.hpp"
#include "anim/ik/solvers.hpp"

#include "anim/compose.hpp"
#include "math/quaternion.hpp"

#include <algorithm>
#include <cmath>

namespace glskin::anim::ik {

namespace {

using detail::ChainPose;
using detail::Errors;

struct NamedSolver {
  const char* name;
  Solver solver;
};
constexpr NamedSolver kNamed[] = {
    {"two-bone", Solver::TwoBone},
    {"ccd", Solver::Ccd},
    {"fabrik", Solver::Fabrik},
    {"jacobian-transpose", Solver::JacobianTranspose},
    {"jacobian-pinv", Solver::JacobianPseudoInverse},
    {"jacobian-dls", Solver::JacobianDls},
};

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool finite(const glm::quat& q) {
  return std::isfinite(q.w) && finite(glm::vec3(q.x, q.y, q.z));
}
bool finite(const glm::mat4& m) {
  for (int c = 0; c < 4; ++c) {
    if (!finite(glm::vec3(m[c])) || !std::isfinite(m[c].w)) return false;
  }
  return true;
}

bool is_jacobian(Solver s) {
  return s == Solver::JacobianTranspose || s == Solver::JacobianPseudoInverse || s == Solver::JacobianDls;
}

Result invalid(const char* message) {
  Result r;
  r.status = Status::InvalidInput;
  r.message = message;
  return r;
}

// Non-finite or out-of-range options fall back to the defaults, so no option can make a NaN.
Options sanitized(const Options& in) {
  const Options d;
  Options o = in;
  auto fix = [](float& v, float fallback, float lo, float hi) {
    v = std::isfinite(v) ? std::clamp(v, lo, hi) : fallback;
  };
  o.max_iterations = std::max(0, o.max_iterations);
  o.stall_iterations = std::max(1, o.stall_iterations);
  fix(o.tolerance, d.tolerance, 0.0f, 1.0f);
  fix(o.angle_tolerance, d.angle_tolerance, 0.0f, 4.0f);
  fix(o.stall_tolerance, d.stall_tolerance, 0.0f, 1.0f);
  fix(o.damping, d.damping, 0.0f, 1e3f);
  fix(o.max_step, d.max_step, 1e-6f, 1e3f);
  fix(o.max_joint_step, d.max_joint_step, 1e-6f, 3.14159265f);
  fix(o.orientation_weight, d.orientation_weight, 0.0f, 1e3f);
  o.weight = std::isfinite(o.weight) ? std::clamp(o.weight, 0.0f, 1.0f) : 0.0f;
  return o;
}

}  // namespace

std::optional<Solver> parse_solver(std::string_view name) {
  for (const NamedSolver& n : kNamed) {
    if (name == n.name) return n.solver;
  }
  return std::nullopt;
}

const char* solver_name(Solver solver) {
  for (const NamedSolver& n : kNamed) {
    if (n.solver == solver) return n.name;
  }
  return "unknown";
}

void Workspace::prepare(std::size_t joints) {
  // Only grows, so a workspace reused for chains no longer than before never allocates.
  auto grow = [](auto& v, std::size_t n) {
    if (v.size() < n) v.resize(n);
  };
  grow(world, joints);
  grow(incoming, joints);
  grow(saved, joints);
  grow(points, joints);
  grow(lengths, joints);
  grow(jacobian, 6 * 3 * joints);
  grow(step, 3 * joints);
}

void blend_rotations(const Chain& chain, std::span<const glm::quat> animated,
                     std::vector<scene::Transform>& local, float weight) {
  const float w = std::isfinite(weight) ? std::clamp(weight, 0.0f, 1.0f) : 0.0f;
  const std::size_t n = std::min(chain.nodes.size(), animated.size());
  for (std::size_t i = 0; i < n; ++i) {
    const int node = chain.nodes[i];
    if (node < 0 || node >= static_cast<int>(local.size())) continue;
    glm::quat& q = local[node].rotation;
    // Exact at the ends, so weight 0 and 1 give back the two poses bit for bit.
    if (w == 0.0f) {
      q = animated[i];
    } else if (w < 1.0f) {
      q = math::slerp(animated[i], q, w);
    }
  }
}

void chain_world(const Chain& chain, const std::vector<scene::Transform>& local,
                 const glm::mat4& root_parent_world, std::vector<glm::mat4>& world) {
  world.resize(chain.nodes.size());
  glm::mat4 parent = root_parent_world;
  for (std::size_t i = 0; i < chain.nodes.size(); ++i) {
    const int node = chain.nodes[i];
    const scene::Transform t =
        node >= 0 && node < static_cast<int>(local.size()) ? local[node] : scene::Transform{};
    parent = world[i] = affine_mul(parent, compose_trs(t));
  }
}

Result solve_chain(const Chain& chain, std::vector<scene::Transform>& local,
                   const glm::mat4& root_parent_world, const Target& target, Solver solver,
                   const Options& options_in, Workspace& ws) {
  const int n = static_cast<int>(chain.nodes.size());
  if (n < 2) return invalid("ik: a chain needs at least two joints");
  if (solver == Solver::TwoBone && n != 3) {
    return invalid("ik: two-bone needs a chain of exactly three joints");
  }
  for (int node : chain.nodes) {
    if (node < 0 || node >= static_cast<int>(local.size())) return invalid("ik: chain node outside the pose");
    const scene::Transform& t = local[node];
    if (!finite(t.translation) || !finite(t.rotation) || !finite(t.scale)) {
      return invalid("ik: non-finite transform on the chain");
    }
  }
  if (!finite(target.position) || (target.has_orientation && !finite(target.orientation)) ||
      (target.has_pole && !finite(target.pole))) {
    return invalid("ik: non-finite target");
  }
  if (target.has_orientation && !(glm::length(target.orientation) > 1e-6f)) {
    return invalid("ik: zero target orientation");
  }
  if (!finite(root_parent_world)) return invalid("ik: non-finite root parent matrix");
  const Options o = sanitized(options_in);

  ChainPose pose(chain, local, root_parent_world, ws);
  for (int i = 0; i < n; ++i) ws.incoming[i] = pose.rotation(i);
  const float tol = o.tolerance * pose.scale();
  const bool orientation_in_loop = is_jacobian(solver) && target.has_orientation;
  const float orientation_scale = orientation_in_loop ? o.orientation_weight * pose.scale() : 0.0f;
  const bool use_pole = target.has_pole && !orientation_in_loop;
  auto done = [&](const Errors& e) {
    return e.position <= tol && (!orientation_in_loop || e.angle <= o.angle_tolerance);
  };

  Result r;
  r.status = Status::MaxIterations;
  if (o.weight == 0.0f) {
    // Fully the animation: nothing to solve; report the error of the pose as it is.
  } else if (solver == Solver::TwoBone) {
    detail::two_bone_solve(pose, target);
    r.iterations = 1;
  } else {
    // Out of reach the best pose is known in closed form, the straight chain pointing at the target;
    // the iterations then only have to work against limits. (Reaching it by iteration is slow: at full
    // stretch the Jacobian loses the radial direction, the boundary singularity.)
    const glm::vec3 to_target = target.position - pose.position(0);
    if (glm::length(to_target) >= pose.length()) {
      detail::straighten_toward(pose, detail::unit_or(to_target, glm::vec3(0, 1, 0)));
    }
    detail::unbend_singularity(pose, target, tol);
    if (use_pole) detail::swivel_to_pole(pose, target, tol);
    Errors e = detail::measure(pose, target);
    float window_best = detail::task_error(e, orientation_scale);
    int since_best = 0;
    float step_scale = 1.0f;
    while (!done(e) && r.iterations < o.max_iterations) {
      ++r.iterations;
      if (solver == Solver::Ccd) {
        detail::ccd_sweep(pose, target);
      } else if (solver == Solver::Fabrik) {
        detail::fabrik_pass(pose, target, ws);
      } else {
        detail::jacobian_step(pose, target, o, solver, ws, step_scale);
      }
      // The pole is motion in the null space (the tip stays): applied every iteration, so the
      // stopping rule sees the final pose.
      if (use_pole) detail::swivel_to_pole(pose, target, tol);
      e = detail::measure(pose, target);
      // Stall rule: the best error has not shrunk by the fraction stall_tolerance (or by float
      // resolution) in stall_iterations steps. Relative, so slow linear convergence (the transpose
      // method) is not mistaken for a stall, while an unreachable target's constant error is.
      const float now = detail::task_error(e, orientation_scale);
      if (now < window_best * (1.0f - o.stall_tolerance) - 1e-7f * pose.scale()) {
        window_best = now;
        since_best = 0;
      } else if (++since_best >= o.stall_iterations) {
        r.status = Status::Stalled;
        break;
      }
    }
  }
  if (!orientation_in_loop && o.weight > 0.0f) detail::orient_tip(pose, target);

  if (o.weight < 1.0f) {
    blend_rotations(chain, std::span<const glm::quat>(ws.incoming.data(), n), local, o.weight);
    pose.forward(0);
  }
  const Errors e = detail::measure(pose, target);
  r.error = e.position;
  r.angle_error = target.has_orientation ? e.angle : 0.0f;
  r.reached = e.position <= tol && (!target.has_orientation || e.angle <= o.angle_tolerance);
  if (r.reached) {
    r.status = Status::Reached;
  } else if (solver == Solver::TwoBone) {
    r.status = Status::Stalled;
  }
  return r;
}

Result solve_pose(const Chain& chain, Pose& pose, const Target& target, Solver solver, const Options& options,
                  Workspace& workspace) {
  const int parent = chain.root_parent;
  if (parent >= static_cast<int>(pose.world.size())) return invalid("ik: root parent outside the pose");
  const glm::mat4 root_parent_world = parent >= 0 ? pose.world[parent] : glm::mat4(1.0f);
  return solve_chain(chain, pose.local, root_parent_world, target, solver, options, workspace);
}

Result solve_chain(const Chain& chain, std::vector<scene::Transform>& local,
                   const glm::mat4& root_parent_world, const Target& target, Solver solver,
                   const Options& options) {
  Workspace ws;
  return solve_chain(chain, local, root_parent_world, target, solver, options, ws);
}

}  // namespace glskin::anim::ik

#include "anim/ik/linear.hpp"
#include "anim/ik/solvers.hpp"

#include "math/quaternion.hpp"

#include <algorithm>
#include <cmath>

namespace glskin::anim::ik::detail {

namespace {

glm::vec3 clamp_length(const glm::vec3& v, float max_length) {
  const float len = glm::length(v);
  return len > max_length && len > 0.0f ? v * (max_length / len) : v;
}

}  // namespace

bool jacobian_step(ChainPose& pose, const Target& target, const Options& o, Solver solver, Workspace& ws,
                   float& step_scale) {
  const int n = pose.size();
  const bool orient = target.has_orientation;
  const int rows = orient ? 6 : 3;
  const int joints = orient ? n : n - 1;  // the tip's own rotation moves only its orientation
  const int cols = 3 * joints;
  const float scale = pose.scale();
  const float k = orient ? o.orientation_weight * scale : 0.0f;
  const glm::vec3 tip = pose.tip();

  // The task-space error e = (ΔP, k Δα), each part clamped so one linearized step stays small.
  const glm::vec3 ep = clamp_length(target.position - tip, o.max_step * scale);
  glm::vec3 eo(0.0f);
  if (orient) {
    const glm::quat diff = glm::normalize(target.orientation) * glm::conjugate(pose.world_rotation(n - 1));
    eo = clamp_length(k * rotation_vector(diff), o.max_step * scale);
  }
  const double e[6] = {ep.x, ep.y, ep.z, eo.x, eo.y, eo.z};

  // J: column (joint j, axis w) = (w × (P - p_j), k w), the lecture's ∂P/∂θ and ∂α/∂θ for a rotation
  // about world axis w at joint j. A hinge joint keeps only its hinge axis.
  double* jac = ws.jacobian.data();
  std::fill(jac, jac + rows * cols, 0.0);
  for (int j = 0; j < joints; ++j) {
    const glm::vec3 r = tip - pose.position(j);
    glm::vec3 axes[3] = {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)};
    const bool hinge = pose.limit(j).kind == LimitKind::Hinge;
    if (hinge) axes[0] = pose.hinge_axis_world(j);
    for (int a = 0; a < (hinge ? 1 : 3); ++a) {
      const glm::vec3 lin = glm::cross(axes[a], r);
      const int c = 3 * j + a;
      for (int row = 0; row < 3; ++row) jac[row * cols + c] = lin[row];
      if (orient) {
        for (int row = 0; row < 3; ++row) jac[(3 + row) * cols + c] = k * axes[a][row];
      }
    }
  }

  double jjt[kMaxRows * kMaxRows];
  for (int r1 = 0; r1 < rows; ++r1) {
    for (int r2 = r1; r2 < rows; ++r2) {
      double s = 0.0;
      for (int c = 0; c < cols; ++c) s += jac[r1 * cols + c] * jac[r2 * cols + c];
      jjt[r1 * rows + r2] = jjt[r2 * rows + r1] = s;
    }
  }

  // y such that Δθ = Jᵀ y.
  double y[kMaxRows] = {};
  if (solver == Solver::JacobianTranspose) {
    // Δθ = α Jᵀ e with α = ⟨e, J Jᵀ e⟩ / ⟨J Jᵀ e, J Jᵀ e⟩, the step that best reduces e along J Jᵀ e
    // (Buss 2004, eq. 7).
    double ae[kMaxRows] = {}, num = 0.0, den = 0.0;
    for (int r1 = 0; r1 < rows; ++r1) {
      for (int r2 = 0; r2 < rows; ++r2) ae[r1] += jjt[r1 * rows + r2] * e[r2];
      num += e[r1] * ae[r1];
      den += ae[r1] * ae[r1];
    }
    const double alpha = den > 1e-30 ? num / den : 0.0;
    for (int r = 0; r < rows; ++r) y[r] = alpha * e[r];
  } else if (solver == Solver::JacobianDls) {
    // Δθ = Jᵀ (J Jᵀ + λ² I)⁻¹ e (Wampler 1986; Buss 2004, eq. 11).
    const double lambda = static_cast<double>(o.damping) * scale;
    double damped[kMaxRows * kMaxRows];
    std::copy(jjt, jjt + rows * rows, damped);
    for (int r = 0; r < rows; ++r) damped[r * rows + r] += lambda * lambda;
    if (!cholesky_solve(damped, rows, e, y)) pseudo_inverse_solve(jjt, rows, e, y, 1e-6);
  } else {
    // Δθ = J⁺ e = Jᵀ (J Jᵀ)⁺ e, the minimum-norm least-squares step.
    pseudo_inverse_solve(jjt, rows, e, y, 1e-6);
  }

  double* step = ws.step.data();
  float largest = 0.0f;
  for (int j = 0; j < joints; ++j) {
    for (int a = 0; a < 3; ++a) {
      double s = 0.0;
      for (int r = 0; r < rows; ++r) s += jac[r * cols + 3 * j + a] * y[r];
      step[3 * j + a] = std::isfinite(s) ? s : 0.0;
    }
    largest = std::max(
        largest, static_cast<float>(std::sqrt(step[3 * j] * step[3 * j] + step[3 * j + 1] * step[3 * j + 1] +
                                              step[3 * j + 2] * step[3 * j + 2])));
  }
  if (!(largest > 1e-9f)) return false;
  // Hinge columns hold the step about the hinge axis in slot 0; turn every joint's slots into a
  // world rotation vector.
  const float limit_scale = largest > o.max_joint_step ? o.max_joint_step / largest : 1.0f;

  const float before = task_error(measure(pose, target), k);
  for (int j = 0; j < n; ++j) ws.saved[j] = pose.rotation(j);
  for (int attempt = 0; attempt < 6; ++attempt) {
    const float s = step_scale * limit_scale;
    // All joints turn at once: each world rotation is made local through the pre-step parent world,
    // which is what the linearization assumes (to first order the order does not matter).
    for (int j = 0; j < joints; ++j) {
      glm::vec3 w;
      if (pose.limit(j).kind == LimitKind::Hinge) {
        w = pose.hinge_axis_world(j) * static_cast<float>(step[3 * j]);
      } else {
        w = glm::vec3(step[3 * j], step[3 * j + 1], step[3 * j + 2]);
      }
      w *= s;
      const float angle = glm::length(w);
      if (angle > 0.0f) pose.rotate(j, axis_angle(w / angle, angle));
    }
    pose.forward(0);
    if (task_error(measure(pose, target), k) < before) {
      step_scale = std::min(1.0f, 2.0f * step_scale);
      return true;
    }
    for (int j = 0; j < n; ++j) pose.rotation(j) = ws.saved[j];
    pose.forward(0);
    step_scale *= 0.5f;
  }
  step_scale = std::max(step_scale, 1.0f / 64.0f);
  return false;
}

void unbend_singularity(ChainPose& pose, const Target& target, float tolerance) {
  const int n = pose.size();
  if (n < 3) return;
  const glm::vec3 root = pose.position(0);
  const glm::vec3 axis = unit_or(pose.tip() - root, glm::vec3(0.0f));
  if (axis == glm::vec3(0.0f)) return;
  for (int i = 1; i < n - 1; ++i) {
    if (glm::length(perpendicular(pose.position(i) - root, axis)) > 1e-4f * pose.scale()) return;  // bent
  }
  if (glm::length(target.position - root) >= pose.length() - tolerance) return;  // straight is the answer
  glm::vec3 k =
      target.has_pole ? unit_or(glm::cross(axis, target.pole - root), glm::vec3(0.0f)) : glm::vec3(0.0f);
  if (k == glm::vec3(0.0f)) {
    k = glm::normalize(glm::cross(axis, std::abs(axis.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0)));
  }
  constexpr float kBend = 0.2f;  // radians per inner joint: enough to leave the singularity
  for (int i = 1; i < n - 1; ++i) {
    const glm::quat start = pose.rotation(i);
    const bool hinge = pose.limit(i).kind == LimitKind::Hinge;
    const glm::vec3 about = hinge ? pose.hinge_axis_world(i) : k;
    pose.rotate(i, axis_angle(about, kBend));
    if (math::quat_angle_between(start, pose.rotation(i)) < 0.5f * kBend) {
      pose.rotation(i) = start;  // the limit does not bend that way: try the other
      pose.rotate(i, axis_angle(about, -kBend));
    }
  }
  pose.forward(1);
}

}  // namespace glskin::anim::ik::detail

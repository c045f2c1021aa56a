#include "anim/ik/kinematics.hpp"

#include "anim/compose.hpp"
#include "math/quaternion.hpp"

#include <cmath>

namespace glskin::anim::ik::detail {

namespace {

// Gram-Schmidt on the columns: the rotation part of a 3×3. Exact when the columns are orthogonal (a
// rotation times a scale along its own axes: R·S, and any product with uniform scale); under
// non-uniform scale of an ancestor the columns shear and this is the rotation that keeps column x.
template <typename M>
M orthonormalize(const M& m) {
  using V = typename M::col_type;
  const auto unit = [](const V& v, const V& fallback) {
    const auto len = glm::length(v);
    return len > 1e-12 && std::isfinite(len) ? v / len : fallback;
  };
  const V x_axis(1, 0, 0), y_axis(0, 1, 0), z_axis(0, 0, 1);
  V x = unit(m[0], x_axis);
  V y = unit(m[1] - glm::dot(m[1], x) * x, std::abs(x.x) < 0.9 ? x_axis : y_axis);
  y = unit(y - glm::dot(y, x) * x, z_axis);
  // A mirror (det < 0): flip x to keep a proper rotation; the reflection is then part of the scale.
  if (glm::dot(glm::cross(x, y), m[2]) < 0) x = -x;
  return M(x, y, glm::cross(x, y));
}

}  // namespace

glm::vec3 unit_or(const glm::vec3& v, const glm::vec3& fallback) {
  const float len = glm::length(v);
  return len > 1e-12f && std::isfinite(len) ? v / len : fallback;
}

glm::quat axis_angle(const glm::vec3& unit_axis, float angle) {
  const float h = 0.5f * angle;
  return glm::quat(std::cos(h), unit_axis * std::sin(h));
}

glm::vec3 rotation_vector(const glm::quat& q_in) {
  glm::quat q = glm::normalize(q_in);
  if (q.w < 0.0f) q = -q;
  const glm::vec3 v(q.x, q.y, q.z);
  const float s = glm::length(v);
  if (s < 1e-12f) return 2.0f * v;  // θ n ≈ 2 v for small angles
  return (2.0f * std::atan2(s, q.w) / s) * v;
}

glm::quat rotation_between(const glm::vec3& a, const glm::vec3& b, const glm::vec3& preferred_axis) {
  const glm::vec3 u = unit_or(a, glm::vec3(0.0f)), v = unit_or(b, glm::vec3(0.0f));
  if (u == glm::vec3(0.0f) || v == glm::vec3(0.0f)) return glm::quat(1, 0, 0, 0);
  const float d = glm::dot(u, v);
  if (d < -0.999999f) {
    glm::vec3 axis = perpendicular(preferred_axis, u);
    if (glm::length(axis) < 1e-6f) {
      axis = glm::cross(u, std::abs(u.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0));
    }
    return axis_angle(glm::normalize(axis), std::numbers::pi_v<float>);
  }
  // q = (1 + u·v, u × v) normalized is the half-angle rotation u → v.
  return glm::normalize(glm::quat(1.0f + d, glm::cross(u, v)));
}

ChainPose::ChainPose(const Chain& chain, std::vector<scene::Transform>& local,
                     const glm::mat4& root_parent_world, Workspace& workspace)
    : chain_(chain),
      local_(local),
      root_parent_(root_parent_world),
      ws_(workspace),
      size_(static_cast<int>(chain.nodes.size())) {
  ws_.prepare(chain.nodes.size());
  forward(0);
  for (int i = 1; i < size_; ++i) length_ += glm::length(position(i) - position(i - 1));
}

void ChainPose::forward(int from) {
  for (int i = from < 0 ? 0 : from; i < size_; ++i) {
    ws_.world[i] = affine_mul(parent_world(i), compose_trs(local_[chain_.nodes[i]]));
  }
}

glm::quat ChainPose::world_rotation(int i) const {
  return math::quat_from_mat3(orthonormalize(glm::mat3(ws_.world[i])));
}

const JointLimit& ChainPose::limit(int i) const {
  static const JointLimit kNone{};
  return i < static_cast<int>(chain_.limits.size()) ? chain_.limits[i] : kNone;
}

glm::vec3 ChainPose::hinge_axis_world(int i) const {
  const JointLimit& l = limit(i);
  const glm::vec3 in_parent = glm::normalize(l.reference) * unit_or(l.axis, glm::vec3(1, 0, 0));
  return unit_or(glm::mat3(parent_world(i)) * in_parent, glm::vec3(1, 0, 0));
}

void ChainPose::rotate(int i, const glm::quat& delta) {
  // The world rotation ΔR about the joint's origin is the local change A⁻¹ ΔR A (A = parent world 3×3).
  // In double: the steps near convergence are tiny rotations, and in float the product's rounding
  // (~1e-7 per entry of A) would swamp them.
  const glm::dmat3 a(glm::mat3(parent_world(i)));
  const double det = glm::determinant(a);
  if (!(std::abs(det) > 1e-30)) return;  // a zero-scale parent: nothing below it can be seen to move
  const glm::dmat3 r = glm::mat3_cast(glm::dquat(glm::normalize(delta)));
  const glm::dmat3 change = orthonormalize(glm::inverse(a) * r * a);
  glm::quat& q = rotation(i);
  const glm::quat next(glm::normalize(glm::quat_cast(change) * glm::dquat(q)));
  if (std::isfinite(next.w) && std::isfinite(next.x) && std::isfinite(next.y) && std::isfinite(next.z)) {
    q = next;
  }
  clamp(i);
}

void ChainPose::clamp(int i) {
  glm::quat& q = rotation(i);
  q = clamp_to_limit(limit(i), q);
}

Errors measure(const ChainPose& pose, const Target& target) {
  Errors e;
  e.position = glm::length(target.position - pose.tip());
  if (target.has_orientation) {
    // 2 atan2(|v|, |w|) of the difference rotation: unlike acos of a dot product, exact for small angles.
    e.angle = glm::length(rotation_vector(glm::normalize(target.orientation) *
                                          glm::conjugate(pose.world_rotation(pose.size() - 1))));
  }
  return e;
}

void swivel_to_pole(ChainPose& pose, const Target& target, float tolerance) {
  const int n = pose.size();
  if (!target.has_pole || n < 3) return;
  const glm::vec3 root = pose.position(0);
  const glm::vec3 axis = unit_or(pose.tip() - root, glm::vec3(0.0f));
  if (axis == glm::vec3(0.0f)) return;
  glm::vec3 lean(0.0f);  // where the inner joints lie, seen along the root→tip line
  for (int i = 1; i < n - 1; ++i) lean += perpendicular(pose.position(i) - root, axis);
  const glm::vec3 want = perpendicular(target.pole - root, axis);
  if (glm::length(lean) < 1e-6f * pose.scale() || glm::length(want) < 1e-6f * pose.scale()) return;
  const float angle = std::atan2(glm::dot(axis, glm::cross(lean, want)), glm::dot(lean, want));
  const float before = glm::length(target.position - pose.tip());
  const glm::quat old = pose.rotation(0);
  pose.rotate(0, axis_angle(axis, angle));
  pose.forward(0);
  if (glm::length(target.position - pose.tip()) > before + tolerance) {
    pose.rotation(0) = old;  // the root's limit would give up reach for the bend plane: keep the reach
    pose.forward(0);
  }
}

void straighten_toward(ChainPose& pose, const glm::vec3& dir) {
  for (int i = 0; i + 1 < pose.size(); ++i) {
    glm::vec3 now = pose.position(i + 1) - pose.position(i), want = dir;
    glm::vec3 axis(0.0f);
    if (pose.limit(i).kind == LimitKind::Hinge) {
      axis = pose.hinge_axis_world(i);
      now = perpendicular(now, axis);
      want = perpendicular(want, axis);
    }
    pose.rotate(i, rotation_between(now, want, axis));
    pose.forward(i);
  }
}

void orient_tip(ChainPose& pose, const Target& target) {
  if (!target.has_orientation) return;
  const int tip = pose.size() - 1;
  pose.rotate(tip, glm::normalize(target.orientation) * glm::conjugate(pose.world_rotation(tip)));
  pose.forward(tip);
}

}  // namespace glskin::anim::ik::detail

#include "anim/blend/root_motion.hpp"

#include "anim/blend/local_sampler.hpp"
#include "anim/sample.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace glskin::anim {

namespace {

glm::quat yaw_quat(float yaw) {
  return glm::quat(std::cos(yaw / 2), 0.0f, std::sin(yaw / 2), 0.0f);
}

float wrap_angle(float a) {
  const float two_pi = 2.0f * std::numbers::pi_v<float>;
  a = std::fmod(a, two_pi);
  if (a > std::numbers::pi_v<float>) a -= two_pi;
  if (a <= -std::numbers::pi_v<float>) a += two_pi;
  return a;
}

// Swing-twist decomposition about +Y: the twist is (w, 0, y, 0) normalized, its angle 2·atan2(y, w).
float twist_y(const glm::quat& q) {
  if (q.y == 0.0f && q.w == 0.0f) return 0.0f;  // a half-turn swing: no twist to speak of
  return wrap_angle(2.0f * std::atan2(q.y, q.w));
}

}  // namespace

glm::vec2 rotate_xz(float yaw, const glm::vec2& xz) {
  const float c = std::cos(yaw), s = std::sin(yaw);
  return {c * xz.x + s * xz.y, -s * xz.x + c * xz.y};
}

PlanarMotion compose(const PlanarMotion& a, const PlanarMotion& b) {
  return {a.xz + rotate_xz(a.yaw, b.xz), wrap_angle(a.yaw + b.yaw)};
}

PlanarMotion inverse(const PlanarMotion& m) {
  return {-rotate_xz(-m.yaw, m.xz), wrap_angle(-m.yaw)};
}

PlanarMotion power(const PlanarMotion& m, int k) {
  PlanarMotion base = k < 0 ? inverse(m) : m;
  long long e = k < 0 ? -static_cast<long long>(k) : k;
  PlanarMotion result;
  while (e > 0) {
    if (e & 1) result = compose(result, base);
    base = compose(base, base);
    e >>= 1;
  }
  return result;
}

glm::mat4 to_matrix(const PlanarMotion& m) {
  glm::mat4 r = glm::mat4_cast(yaw_quat(m.yaw));
  r[3] = glm::vec4(m.xz.x, 0.0f, m.xz.y, 1.0f);
  return r;
}

int default_root_joint(const scene::Asset& asset) {
  const int count = static_cast<int>(asset.nodes.size());
  if (!asset.skins.empty()) {
    const scene::Skin& skin = asset.skins[0];
    if (skin.skeleton >= 0 && skin.skeleton < count) return skin.skeleton;
    for (int j : skin.joints) {
      if (j < 0 || j >= count) continue;
      bool parent_is_joint = false;
      for (int other : skin.joints) parent_is_joint |= other == asset.nodes[j].parent && other >= 0;
      if (!parent_is_joint) return j;
    }
  }
  for (int n : asset.node_order)
    for (const scene::Animation& a : asset.animations)
      for (const scene::Channel& ch : a.channels)
        if (ch.node == n && ch.path == scene::TargetPath::Translation) return n;
  return -1;
}

std::string RootMotion::init(const scene::Asset& asset, int clip, int root) {
  asset_ = nullptr;
  const int count = static_cast<int>(asset.nodes.size());
  if (clip < 0 || clip >= static_cast<int>(asset.animations.size()))
    return "root motion: animation " + std::to_string(clip) + " out of range (" +
           std::to_string(asset.animations.size()) + " animations)";
  if (root < 0) root = default_root_joint(asset);
  if (root < 0 || root >= count) return "root motion: no root joint (no skin, and no clip translates a node)";

  root_ = root;
  rest_ = asset.nodes[root].rest;
  const scene::Animation& a = asset.animations[clip];
  duration_ = a.duration;
  translation_ = rotation_ = nullptr;
  for (const scene::Channel& ch : a.channels) {
    if (ch.node != root || !is_usable_trs_channel(asset, a, ch)) continue;
    if (ch.path == scene::TargetPath::Translation) translation_ = &a.samplers[ch.sampler];
    if (ch.path == scene::TargetPath::Rotation) rotation_ = &a.samplers[ch.sampler];
  }

  // The parent chain at rest (a matrix node by its matrix), guarded against a malformed cycle.
  parent_ = glm::mat4(1.0f);
  for (int n = asset.nodes[root].parent, steps = 0; n >= 0 && n < count && steps < count;
       n = asset.nodes[n].parent, ++steps) {
    const scene::Node& node = asset.nodes[n];
    parent_ = (node.has_matrix ? node.matrix : node.rest.matrix()) * parent_;
  }
  parent_inverse_ = glm::inverse(parent_);
  const glm::mat3 r(glm::normalize(glm::vec3(parent_[0])), glm::normalize(glm::vec3(parent_[1])),
                    glm::normalize(glm::vec3(parent_[2])));
  parent_q_ = glm::normalize(glm::quat_cast(r));

  asset_ = &asset;
  start_q_inverse_ = glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
  scene::Transform first = rest_;
  if (translation_) anim::sample(*translation_, 0.0f, false, &first.translation.x);
  if (rotation_) {
    float q[4];
    anim::sample(*rotation_, 0.0f, true, q);
    first.rotation = glm::quat(q[3], q[0], q[1], q[2]);
  }
  start_q_inverse_ = glm::inverse(to_world(first).q);
  start_ = ground(0.0f);
  start_inverse_ = inverse(start_);
  loop_ = compose(ground(duration_), start_inverse_);
  return {};
}

RootMotion::World RootMotion::to_world(const scene::Transform& local) const {
  return {glm::vec3(parent_ * glm::vec4(local.translation, 1.0f)), parent_q_ * local.rotation};
}

void RootMotion::from_world(const World& w, scene::Transform& local) const {
  local.translation = glm::vec3(parent_inverse_ * glm::vec4(w.t, 1.0f));
  local.rotation = glm::normalize(glm::conjugate(parent_q_) * w.q);
}

PlanarMotion RootMotion::ground_of(const World& w) const {
  return {glm::vec2(w.t.x, w.t.z), twist_y(w.q * start_q_inverse_)};
}

RootMotion::World RootMotion::moved(const PlanarMotion& m, const World& w) {
  const glm::vec2 xz = m.xz + rotate_xz(m.yaw, glm::vec2(w.t.x, w.t.z));
  return {glm::vec3(xz.x, w.t.y, xz.y), yaw_quat(m.yaw) * w.q};
}

PlanarMotion RootMotion::ground(float clip_time) {
  if (!asset_) return {};
  scene::Transform local = rest_;
  if (translation_) anim::sample(*translation_, clip_time, false, &local.translation.x, translation_cursor_);
  if (rotation_) {
    float q[4];
    anim::sample(*rotation_, clip_time, true, q, rotation_cursor_);
    local.rotation = glm::quat(q[3], q[0], q[1], q[2]);
  }
  return ground_of(to_world(local));
}

PlanarMotion RootMotion::travelled(float t) {
  if (!asset_ || !(duration_ > 0.0f) || !std::isfinite(t)) return {};
  // Clamped so the loop count fits an int (2³¹ loops of any clip is beyond any sensible clock).
  const double loops = std::clamp(std::floor(static_cast<double>(t) / duration_), -1e9, 1e9);
  float within = static_cast<float>(t - loops * duration_);
  within = std::fmin(std::fmax(within, 0.0f), duration_);
  return compose(power(loop_, static_cast<int>(loops)), compose(ground(within), start_inverse_));
}

PlanarMotion RootMotion::between(float a, float b) {
  return compose(inverse(travelled(a)), travelled(b));
}

PlanarMotion RootMotion::step(float previous_time, const Playback& p, const PlaybackEvents& events) {
  switch (p.mode) {
    case PlayMode::Loop:
      return between(previous_time, p.time + static_cast<float>(events.wraps) * duration_);
    case PlayMode::Once:
      return between(previous_time, p.time);
    case PlayMode::PingPong: {
      if (events.bounces == 0) return between(previous_time, p.time);
      // Heading before the step: every bounce flipped it. Full legs in between come in pairs that
      // cancel (there and back), so only an odd leftover leg counts.
      const int before = (events.bounces % 2) ? -p.direction : p.direction;
      const float first_edge = before > 0 ? duration_ : 0.0f;
      const float last_edge = p.direction > 0 ? 0.0f : duration_;
      PlanarMotion m = between(previous_time, first_edge);
      if ((events.bounces - 1) % 2) m = compose(m, between(first_edge, last_edge));
      return compose(m, between(last_edge, p.time));
    }
  }
  return {};
}

void RootMotion::remove(std::vector<scene::Transform>& local) const {
  if (!asset_ || root_ >= static_cast<int>(local.size())) return;
  const World w = to_world(local[root_]);
  from_world(moved(compose(start_, inverse(ground_of(w))), w), local[root_]);
}

void RootMotion::apply(const PlanarMotion& m, std::vector<scene::Transform>& local) const {
  if (!asset_ || root_ >= static_cast<int>(local.size())) return;
  from_world(moved(m, to_world(local[root_])), local[root_]);
}

}  // namespace glskin::anim

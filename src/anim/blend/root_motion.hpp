// Root motion: the root joint's travel on the ground plane, taken out of a clip and handed to the
// character, so a looping walk moves forward instead of snapping back at every loop.
#pragma once

#include "anim/blend/playback.hpp"
#include "scene/asset.hpp"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace glskin::anim {

// A rigid motion of the ground plane: a turn by `yaw` radians about +Y, then a move by (x, z).
// As a matrix: T(xz.x, 0, xz.y) · Ry(yaw).
struct PlanarMotion {
  glm::vec2 xz{0.0f};
  float yaw = 0.0f;
};

// (x, z) turned by yaw about +Y, right-handed: x' = x cos + z sin, z' = -x sin + z cos.
glm::vec2 rotate_xz(float yaw, const glm::vec2& xz);
PlanarMotion compose(const PlanarMotion& a, const PlanarMotion& b);  // a · b: b first, in a's frame
PlanarMotion inverse(const PlanarMotion& m);
PlanarMotion power(const PlanarMotion& m, int k);  // m^k by squaring; k < 0 gives inverse(m)^-k
glm::mat4 to_matrix(const PlanarMotion& m);

// The root a clip's motion is taken from: skin 0's `skeleton`, else skin 0's topmost joint, else the
// first node (in node_order) any clip translates; -1 when there is none.
int default_root_joint(const scene::Asset& asset);

// The motion of one clip's root, in model space (the root's parent chain at rest, so a Z-up → Y-up
// node above the skeleton is taken into account): ground(t) = O(t) = the root's world X, Z and its
// yaw relative to the clip's start (the twist about +Y of q_world(t)·q_world(0)⁻¹, swing-twist).
// With D the clip duration and L = O(D)·O(0)⁻¹ the motion of one loop, the character's transform at
// unwrapped clip time t is F(t) = L^⌊t/D⌋ · O(t mod D)·O(0)⁻¹ (F(0) = identity, continuous across
// loops), and the root drawn on it is O(0)·O(t)⁻¹ applied to the sampled root (remove()): F · that is
// the clip's own root during the first loop, and keeps going after it.
class RootMotion {
 public:
  // Returns "" or a one-line reason. root = -1 picks default_root_joint(). The asset must outlive
  // this object (it keeps pointers to the clip's samplers). Allocates; nothing else here does.
  std::string init(const scene::Asset& asset, int clip, int root = -1);
  bool ready() const { return asset_ != nullptr; }
  int root() const { return root_; }
  float duration() const { return duration_; }

  PlanarMotion ground(float clip_time);    // O(t), t clamped to the keys
  PlanarMotion travelled(float t);         // F(t), t unwrapped (any real)
  PlanarMotion between(float a, float b);  // F(a)⁻¹·F(b): the move from a to b, in a's frame
  const PlanarMotion& loop() const { return loop_; }

  // The move over one Playback::advance, from `previous_time` to p.time, given its events: Loop
  // counts the wraps, Once stops at the end, PingPong walks back the way it came after a bounce.
  PlanarMotion step(float previous_time, const Playback& p, const PlaybackEvents& events);

  // local[root] (sampled from this clip) made in place: its ground-plane motion relative to the
  // clip's start taken out (O(0)·O⁻¹ in model space); the height and the other rotations stay.
  void remove(std::vector<scene::Transform>& local) const;
  // local[root] carried by the character's motion m (applied in model space).
  void apply(const PlanarMotion& m, std::vector<scene::Transform>& local) const;

 private:
  struct World {
    glm::vec3 t;
    glm::quat q;
  };
  World to_world(const scene::Transform& local) const;
  void from_world(const World& w, scene::Transform& local) const;
  PlanarMotion ground_of(const World& w) const;
  static World moved(const PlanarMotion& m, const World& w);

  const scene::Asset* asset_ = nullptr;
  int root_ = -1;
  float duration_ = 0.0f;
  glm::mat4 parent_{1.0f}, parent_inverse_{1.0f};
  glm::quat parent_q_{1.0f, 0.0f, 0.0f, 0.0f};
  scene::Transform rest_;
  const scene::Sampler* translation_ = nullptr;
  const scene::Sampler* rotation_ = nullptr;
  int translation_cursor_ = 0, rotation_cursor_ = 0;
  glm::quat start_q_inverse_{1.0f, 0.0f, 0.0f, 0.0f};
  PlanarMotion start_, start_inverse_, loop_;
};

}  // namespace glskin::anim

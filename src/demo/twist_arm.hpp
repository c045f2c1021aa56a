// The limb of the twist demo: a striped cylinder along +X over two joints (the root at x = 0, the
// second at x = kTwistJoint), weights blended linearly across the middle, skinned on the CPU by linear
// blending or dual quaternions after the second joint is twisted about the bone or bent at the elbow.
// No GL; the tests check the picture's claims on it.
#pragma once

#include "scene/asset.hpp"

#include <glm/glm.hpp>

#include <vector>

namespace glskin::demo {

constexpr float kTwistLength = 2.4f;  // the cylinder, x in [0, kTwistLength]
constexpr float kTwistJoint = 1.2f;   // the second joint's x
constexpr float kTwistRadius = 0.3f;
constexpr float kTwistBlend = 0.5f;  // weights go from joint 0 to joint 1 over x in joint ± this
constexpr int kTwistStripes = 8;     // stripes around the cylinder, alternating two colours

enum class Skinning { Lbs, Dqs };

struct TwistLimb {
  // Two triangle lists with normals (the even and the odd stripes), in the limb's frame.
  scene::Primitive stripes[2];
  // The skinned ring at the joint (x = kTwistJoint in the rest pose): its mean distance from the joint.
  float joint_ring_radius = 0.0f;
};

// `twist_degrees` turns joint 1 about the bone (+X); `bend_degrees` then bends it about +Z.
TwistLimb skin_limb(Skinning skinning, float twist_degrees, float bend_degrees);

}  // namespace glskin::demo

#include "demo/twist_arm.hpp"

#include "skin/dqs.hpp"
#include "skin/lbs.hpp"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace glskin::demo {
namespace {

constexpr int kRings = 97;  // along the cylinder (one exactly at the joint)
constexpr int kSectors = kTwistStripes * 6;

// The rest cylinder, skinned to joints 0 and 1; one primitive per stripe colour (shared vertices
// duplicated so each stripe list stands alone).
scene::Primitive rest_stripe(int parity) {
  scene::Primitive p;
  for (int r = 0; r < kRings; ++r) {
    const float x = kTwistLength * static_cast<float>(r) / static_cast<float>(kRings - 1);
    const float w1 = std::clamp((x - (kTwistJoint - kTwistBlend)) / (2.0f * kTwistBlend), 0.0f, 1.0f);
    for (int s = 0; s <= kSectors; ++s) {
      const float a = glm::two_pi<float>() * static_cast<float>(s) / static_cast<float>(kSectors);
      const glm::vec3 n(0.0f, std::cos(a), std::sin(a));
      p.positions.push_back(glm::vec3(x, 0.0f, 0.0f) + kTwistRadius * n);
      p.normals.push_back(n);
      p.joints0.push_back(glm::u16vec4(0, 1, 0, 0));
      p.weights0.push_back(glm::vec4(1.0f - w1, w1, 0.0f, 0.0f));
    }
  }
  const int sectors_per_stripe = kSectors / kTwistStripes;
  for (int r = 0; r + 1 < kRings; ++r)
    for (int s = 0; s < kSectors; ++s) {
      if ((s / sectors_per_stripe) % 2 != parity) continue;
      const auto v = [&](int ring, int sector) {
        return static_cast<uint32_t>(ring * (kSectors + 1) + sector);
      };
      p.indices.insert(p.indices.end(),
                       {v(r, s), v(r + 1, s), v(r + 1, s + 1), v(r, s), v(r + 1, s + 1), v(r, s + 1)});
    }
  return p;
}

}  // namespace

TwistLimb skin_limb(Skinning skinning, float twist_degrees, float bend_degrees) {
  const glm::vec3 joint(kTwistJoint, 0.0f, 0.0f);
  const glm::mat4 motion = glm::translate(glm::mat4(1.0f), joint) *
                           glm::rotate(glm::mat4(1.0f), glm::radians(bend_degrees), glm::vec3(0, 0, 1)) *
                           glm::rotate(glm::mat4(1.0f), glm::radians(twist_degrees), glm::vec3(1, 0, 0)) *
                           glm::translate(glm::mat4(1.0f), -joint);
  const std::vector<glm::mat4> palette = {glm::mat4(1.0f), motion};
  TwistLimb limb;
  for (int parity = 0; parity < 2; ++parity) {
    const scene::Primitive rest = rest_stripe(parity);
    scene::Primitive& out = limb.stripes[parity];
    if (skinning == Skinning::Lbs) {
      skin::skin_primitive(rest, palette, {}, out.positions, &out.normals);
    } else {
      skin::skin_primitive_dqs(rest, palette, {}, out.positions, &out.normals);
    }
    out.indices = rest.indices;
    if (parity == 0) {
      const size_t ring = (kRings - 1) / 2;
      float sum = 0.0f;
      for (int s = 0; s < kSectors; ++s)
        sum += glm::distance(out.positions[ring * (kSectors + 1) + static_cast<size_t>(s)], joint);
      limb.joint_ring_radius = sum / kSectors;
    }
  }
  return limb;
}

}  // namespace glskin::demo

// Root motion and blending on CesiumMan (label `samples`), checked against the Evaluator's own world
// matrices of the skeleton root: an independent path (matrices, not TRS) to the same numbers.
#include "anim/blend/blend_evaluator.hpp"
#include "anim/blend/root_motion.hpp"
#include "anim/evaluator.hpp"
#include "gltf/load.hpp"
#include "scene/hierarchy.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <string>

namespace {

using namespace glskin;

class CesiumMan : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(gltf::load(std::string(GLSKIN_SAMPLES_DIR) + "/CesiumMan/CesiumMan.gltf", asset), "");
    ASSERT_EQ(scene::compute_hierarchy(asset), "");
    ASSERT_FALSE(asset.animations.empty());
    root = anim::default_root_joint(asset);
    ASSERT_GE(root, 0);
  }
  // The root's ground-plane transform from the Evaluator's world matrix: X, Z of the origin and the
  // heading change of the world rotation since t = 0 (twist about +Y).
  anim::PlanarMotion ground(anim::Evaluator& ev, float t, const glm::quat& start) {
    const glm::mat4 w = ev.evaluate(0, t).world[root];
    const glm::quat q = glm::quat_cast(glm::mat3(
        glm::normalize(glm::vec3(w[0])), glm::normalize(glm::vec3(w[1])), glm::normalize(glm::vec3(w[2]))));
    const glm::quat d = q * glm::inverse(start);
    return {glm::vec2(w[3].x, w[3].z), 2.0f * std::atan2(d.y, d.w)};
  }
  glm::quat world_rotation(anim::Evaluator& ev, float t) {
    const glm::mat4 w = ev.evaluate(0, t).world[root];
    return glm::quat_cast(glm::mat3(glm::normalize(glm::vec3(w[0])), glm::normalize(glm::vec3(w[1])),
                                    glm::normalize(glm::vec3(w[2]))));
  }
  scene::Asset asset;
  int root = -1;
};

TEST_F(CesiumMan, WalkLoopMotionMatchesTheEvaluatorsRoot) {
  anim::RootMotion m;
  ASSERT_EQ(m.init(asset, 0), "");
  EXPECT_EQ(m.root(), asset.skins[0].skeleton);
  anim::Evaluator ev(asset);
  const float d = asset.animations[0].duration;
  const glm::quat start = world_rotation(ev, 0.0f);
  const anim::PlanarMotion o0 = ground(ev, 0.0f, start), od = ground(ev, d, start);
  // L = O(D)·O(0)⁻¹; O(0) has no yaw, so L = (p(D) - R(θ_D)·p(0), θ_D).
  const anim::PlanarMotion want{od.xz - anim::rotate_xz(od.yaw, o0.xz), od.yaw};
  EXPECT_NEAR(m.loop().xz.x, want.xz.x, 1e-4f);
  EXPECT_NEAR(m.loop().xz.y, want.xz.y, 1e-4f);
  EXPECT_NEAR(m.loop().yaw, want.yaw, 1e-4f);
  std::printf("CesiumMan walk: %.3f s loop, root travels (%.4f, %.4f) m, yaw %.4f rad\n", d, m.loop().xz.x,
              m.loop().xz.y, m.loop().yaw);
}

TEST_F(CesiumMan, RootMotionAccumulatesOverLoops) {
  anim::BlendOptions options;
  options.clip = 0;
  options.root_motion = true;
  anim::BlendEvaluator blended;
  ASSERT_EQ(blended.init(asset, options), "");
  anim::RootMotion m;
  ASSERT_EQ(m.init(asset, 0), "");
  anim::Evaluator ev(asset);
  const float d = asset.animations[0].duration;
  for (float tau : {0.1f, 0.9f * d}) {
    // Two loops on, the root is where the first loop put it, carried twice by the loop's motion.
    const glm::vec4 first = ev.evaluate(0, tau).world[root][3];
    const glm::vec4 want = anim::to_matrix(anim::power(m.loop(), 2)) * first;
    const glm::vec4 got = blended.evaluate(2 * d + tau).world[root][3];
    EXPECT_NEAR(got.x, want.x, 1e-4f) << tau;
    EXPECT_NEAR(got.y, want.y, 1e-4f) << tau;
    EXPECT_NEAR(got.z, want.z, 1e-4f) << tau;
    // And in the first loop the pose is the clip's own.
    const glm::vec4 same = blended.evaluate(tau).world[root][3];
    EXPECT_NEAR(same.x, first.x, 1e-4f);
    EXPECT_NEAR(same.z, first.z, 1e-4f);
  }
}

TEST_F(CesiumMan, AWalkMadeToTravelGoesForwardInWorldSpace) {
  // CesiumMan walks on the spot. Push its root forward at 0.8 m/s along world +Z, written in the
  // root's local frame (below the Z_UP matrix node): the loop then travels 0.8·D along +Z, and two
  // loops on the root is 2·0.8·D ahead of where the first loop had it.
  anim::Evaluator rest(asset);
  const int parent = asset.nodes[root].parent;
  ASSERT_GE(parent, 0);
  const glm::mat3 to_local = glm::inverse(glm::mat3(rest.evaluate(-1, 0).world[parent]));
  const glm::vec3 forward = to_local * glm::vec3(0, 0, 1);
  const float speed = 0.8f;
  scene::Animation& walk = asset.animations[0];
  for (const scene::Channel& ch : walk.channels) {
    if (ch.node != root || ch.path != scene::TargetPath::Translation) continue;
    scene::Sampler& s = walk.samplers[ch.sampler];
    ASSERT_EQ(s.interpolation, scene::Interpolation::Linear);
    for (size_t k = 0; k < s.times.size(); ++k)
      for (int c = 0; c < 3; ++c) s.values[3 * k + c] += speed * s.times[k] * forward[c];
  }
  anim::RootMotion m;
  ASSERT_EQ(m.init(asset, 0), "");
  const float d = walk.duration;
  EXPECT_NEAR(m.loop().xz.x, 0.0f, 1e-4f);
  EXPECT_NEAR(m.loop().xz.y, speed * d, 1e-4f);
  EXPECT_NEAR(m.loop().yaw, 0.0f, 1e-4f);

  anim::BlendOptions options;
  options.clip = 0;
  options.root_motion = true;
  anim::BlendEvaluator blended;
  ASSERT_EQ(blended.init(asset, options), "");
  anim::Evaluator ev(asset);
  const glm::vec4 first = ev.evaluate(0, 0.5f).world[root][3];
  const glm::vec4 got = blended.evaluate(2 * d + 0.5f).world[root][3];
  EXPECT_NEAR(got.x, first.x, 1e-4f);
  EXPECT_NEAR(got.y, first.y, 1e-4f);
  EXPECT_NEAR(got.z, first.z + 2 * speed * d, 1e-4f);
}

TEST_F(CesiumMan, BlendWithItselfIsTheClip) {
  anim::BlendOptions options;
  options.blend = {{0, 0.3f}, {0, 0.7f}};
  anim::BlendEvaluator blended;
  ASSERT_EQ(blended.init(asset, options), "");
  anim::Evaluator ev(asset);
  const anim::Pose& got = blended.evaluate(0.77f);
  const anim::Pose& want = ev.evaluate(0, 0.77f);
  for (size_t j = 0; j < want.palettes[0].size(); ++j)
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) EXPECT_NEAR(got.palettes[0][j][c][r], want.palettes[0][j][c][r], 1e-4f);
}

}  // namespace

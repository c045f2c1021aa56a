// Root motion: planar motion algebra, a straight walk over N loops, a turning clip that walks a
// circle, the in-place root, ping-pong steps and a Z-up parent above the skeleton.
#include "anim/blend/blend_evaluator.hpp"
#include "anim/blend/local_sampler.hpp"
#include "anim/blend/playback.hpp"
#include "anim/blend/root_motion.hpp"
#include "expect.hpp"
#include "rig.hpp"

#include <gtest/gtest.h>

namespace {

using namespace glskin;
using namespace blend_test;

void expect_motion(const anim::PlanarMotion& got, glm::vec2 xz, float yaw, float eps = 1e-4f) {
  EXPECT_NEAR(got.xz.x, xz.x, eps);
  EXPECT_NEAR(got.xz.y, xz.y, eps);
  EXPECT_NEAR(std::remainder(got.yaw - yaw, 2 * std::numbers::pi_v<float>), 0.0f, eps);
}

TEST(PlanarMotion, AlgebraAgreesWithMatrices) {
  const anim::PlanarMotion a{{1, 2}, deg(30)}, b{{-0.5f, 3}, deg(-100)};
  const glm::vec4 p(0.3f, 7.0f, -1.2f, 1.0f);
  const glm::vec4 want = anim::to_matrix(a) * (anim::to_matrix(b) * p);
  const glm::vec4 got = anim::to_matrix(anim::compose(a, b)) * p;
  expect_vec(glm::vec3(got), glm::vec3(want));
  EXPECT_NEAR(got.y, 7.0f, 1e-6f);  // planar: height untouched
  expect_motion(anim::compose(a, anim::inverse(a)), {0, 0}, 0);
  expect_motion(anim::power(a, 3), anim::compose(a, anim::compose(a, a)).xz, deg(90));
  expect_motion(anim::power(a, -2), anim::inverse(anim::compose(a, a)).xz, deg(-60));
  expect_motion(anim::power(a, 0), {0, 0}, 0);
  // Yaw by the right hand about +Y: +Z turns towards +X.
  const glm::vec2 r = anim::rotate_xz(deg(90), {0, 1});
  EXPECT_NEAR(r.x, 1.0f, 1e-6f);
  EXPECT_NEAR(r.y, 0.0f, 1e-6f);
  expect_vec(glm::vec3(anim::to_matrix({{0, 0}, deg(90)}) * glm::vec4(0, 0, 1, 0)), {1, 0, 0});
}

TEST(RootMotion, DefaultRootIsTheSkeleton) {
  scene::Asset asset = robot();
  EXPECT_EQ(anim::default_root_joint(asset), kHips);
  asset.skins[0].skeleton = -1;
  EXPECT_EQ(anim::default_root_joint(asset), kHips);  // the topmost joint
  asset.skins.clear();
  EXPECT_EQ(anim::default_root_joint(asset), kHips);  // the first translated node
  anim::RootMotion m;
  EXPECT_EQ(m.init(asset, 7), "root motion: animation 7 out of range (4 animations)");
  EXPECT_FALSE(m.ready());
}

TEST(RootMotion, StraightWalkAccumulatesOverLoops) {
  const scene::Asset asset = robot();
  anim::RootMotion m;
  ASSERT_EQ(m.init(asset, kWalk), "");
  expect_motion(m.loop(), {0, kWalkStride}, 0);
  expect_motion(m.travelled(0.25f), {0, 0.25f * kWalkStride}, 0);
  expect_motion(m.travelled(3.5f), {0, 3.5f * kWalkStride}, 0);
  expect_motion(m.travelled(-1.25f), {0, -1.25f * kWalkStride}, 0);
  expect_motion(m.between(0.75f, 2.25f), {0, 1.5f * kWalkStride}, 0);

  // Played frame by frame at 30 fps for N loops, the steps add up to N strides.
  const int loops = 5;
  anim::Playback p;
  p.clip = kWalk;
  anim::PlanarMotion total;
  int wraps = 0;
  for (int frame = 0; frame < 30 * loops; ++frame) {
    const float before = p.time;
    const anim::PlaybackEvents e = anim::advance(p, asset.animations[kWalk], 1.0f / 30.0f);
    wraps += e.wraps;
    total = anim::compose(total, m.step(before, p, e));
  }
  EXPECT_EQ(wraps, loops);
  expect_motion(total, {0, loops * kWalkStride}, 0, 1e-3f);
}

TEST(RootMotion, InPlaceRootStaysAtTheStartAndKeepsItsHeight) {
  const scene::Asset asset = robot();
  anim::RootMotion m;
  ASSERT_EQ(m.init(asset, kWalk), "");
  anim::LocalSampler s(asset, kWalk);
  std::vector<scene::Transform> local;
  s.sample(0.25f, local);  // the bob's top: y = 1.05
  m.remove(local);
  expect_vec(local[kHips].translation, {0, 1.05f, 0});
  // Carried by F(t) a loop and a quarter on, the root is a stride and a quarter ahead.
  m.apply(m.travelled(1.25f), local);
  expect_vec(local[kHips].translation, {0, 1.05f, 1.25f * kWalkStride});
}

TEST(RootMotion, TurningClipWalksACircle) {
  const scene::Asset asset = robot();
  anim::RootMotion m;
  ASSERT_EQ(m.init(asset, kTurn), "");
  // One loop: a quarter circle of radius 1, heading 0 → 90°.
  expect_motion(m.loop(), {1, 1}, deg(90));
  expect_motion(m.travelled(2 * kTurnDuration), {2, 0}, deg(180));
  expect_motion(m.travelled(4 * kTurnDuration), {0, 0}, 0, 1e-3f);
  // Halfway through loop 2 (a key: 45° into it): at 135° round the circle centred on (1, 0).
  expect_motion(m.travelled(1.5f * kTurnDuration), {1 + std::sin(deg(135)) * 1, -std::cos(deg(135))},
                deg(135));
  // The in-place root neither turns nor moves on the ground, whatever the time.
  anim::LocalSampler s(asset, kTurn);
  std::vector<scene::Transform> local;
  s.sample(0.625f, local);
  m.remove(local);
  expect_vec(local[kHips].translation, {0, kHipHeight, 0});
  expect_rotation(local[kHips].rotation, glm::quat(1, 0, 0, 0), 1e-4f);
}

TEST(RootMotion, OnceStopsAndBackwardsLoopsWalkBackwards) {
  const scene::Asset asset = robot();
  anim::RootMotion m;
  ASSERT_EQ(m.init(asset, kWalk), "");
  anim::Playback once;
  once.mode = anim::PlayMode::Once;
  once.time = 0.8f;
  anim::PlaybackEvents e = anim::advance(once, kWalkDuration, 0.5f);  // 0.8 → the end at 1.0
  EXPECT_TRUE(e.ended);
  expect_motion(m.step(0.8f, once, e), {0, 0.2f * kWalkStride}, 0);
  e = anim::advance(once, kWalkDuration, 0.5f);  // stays at the end: no motion
  expect_motion(m.step(1.0f, once, e), {0, 0}, 0);

  anim::Playback back;
  back.time = 0.2f;
  back.speed = -1.0f;
  e = anim::advance(back, kWalkDuration, 0.4f);  // 0.2 → -0.2 = 0.8 of the loop before
  EXPECT_EQ(e.wraps, -1);
  expect_motion(m.step(0.2f, back, e), {0, -0.4f * kWalkStride}, 0);
}

TEST(RootMotion, PingPongWalksBackTheWayItCame) {
  const scene::Asset asset = robot();
  anim::RootMotion m;
  ASSERT_EQ(m.init(asset, kWalk), "");
  anim::Playback p;
  p.mode = anim::PlayMode::PingPong;
  p.time = 0.5f;
  anim::PlanarMotion total;
  for (int i = 0; i < 3; ++i) {  // 0.5 → 1 → 0.5, then 0.5 → 0 → 0.5 backwards and forwards
    const float before = p.time;
    const anim::PlaybackEvents e = anim::advance(p, kWalkDuration, 1.0f);
    total = anim::compose(total, m.step(before, p, e));
  }
  // There and back, back and forth, there and back: 0.5 → 1 → 0.5 → 0 → 0.5 → 1 → 0.5: net 0.
  expect_motion(total, {0, 0}, 0);
  const float before = p.time;
  const anim::PlaybackEvents e = anim::advance(p, kWalkDuration, 0.75f);  // 0.5 → 0 → 0.25
  EXPECT_EQ(e.bounces, 1);
  expect_motion(m.step(before, p, e), {0, -0.25f * kWalkStride}, 0);
}

TEST(RootMotion, ZUpParentAboveTheSkeleton) {
  // A node above the hips turns the rig's +Y (local) into world +Z... as CesiumMan's Z_UP node does:
  // Rx(-90°) maps local (0, -1, 0) to world (0, 0, 1), so the hips walking along local -Y go forward.
  scene::Asset asset = robot();
  scene::Node up;
  up.name = "z_up";
  up.rest.rotation = axis_angle({1, 0, 0}, deg(-90));
  up.children = {kHips};
  asset.nodes.push_back(up);
  scene::Animation& walk = asset.animations[kWalk];
  scene::Sampler& hips = walk.samplers[walk.channels[0].sampler];
  for (size_t i = 0; i < hips.values.size(); i += 3) {
    const float y = hips.values[i + 1], z = hips.values[i + 2];
    hips.values[i + 1] = -z;  // forward along local -Y
    hips.values[i + 2] = y;   // height along local +Z
  }
  ASSERT_EQ(scene::compute_hierarchy(asset), "");
  anim::RootMotion m;
  ASSERT_EQ(m.init(asset, kWalk), "");
  expect_motion(m.loop(), {0, kWalkStride}, 0);
  anim::LocalSampler s(asset, kWalk);
  std::vector<scene::Transform> local;
  s.sample(0.5f, local);
  m.remove(local);
  expect_vec(local[kHips].translation, {0, 0, kHipHeight});  // in place, height kept (local +Z)
}

TEST(RootMotion, EvaluatorMovesTheCharacterOnAcrossLoops) {
  const scene::Asset asset = robot();
  anim::BlendOptions options;
  options.clip = kWalk;
  options.root_motion = true;
  anim::BlendEvaluator ev;
  ASSERT_EQ(ev.init(asset, options), "");
  // 2.5 loops: 2.5 strides on, at the half-loop height (a key: y = 1).
  expect_vec(glm::vec3(ev.evaluate(2.5f).world[kHips][3]), {0, kHipHeight, 2.5f * kWalkStride});
  options.root_motion = false;
  ASSERT_EQ(ev.init(asset, options), "");
  expect_vec(glm::vec3(ev.evaluate(2.5f).world[kHips][3]),
             {0, kHipHeight, 0.5f * kWalkStride});  // snaps back
}

TEST(RootMotion, CrossFadeTravelIsTheIntegralOfTheBlendedSpeed) {
  // Unsynced walk (1.2 m/s) → run (3 m/s) over [1, 1.5]: the speed ramps linearly in between, so the
  // distance at 2.2 s is 1.2·1 + 0.5·(1.2 + 3)/2 + 3·0.7.
  const scene::Asset asset = robot();
  anim::BlendOptions options;
  options.has_crossfade = true;
  options.crossfade = {kWalk, kRun, 1.0f, 0.5f, false};
  options.root_motion = true;
  anim::BlendEvaluator ev;
  ASSERT_EQ(ev.init(asset, options), "");
  ev.evaluate(2.2f);
  expect_motion(ev.character(), {0, 1.2f + 0.5f * 2.1f + 2.1f}, 0, 1e-4f);
  ev.evaluate(1.25f);  // halfway: 1.2 + 0.25·(1.2 + (1.2 + 0.9)) / 2
  expect_motion(ev.character(), {0, 1.2f + 0.25f * (1.2f + 2.1f) / 2}, 0, 1e-4f);
  ev.evaluate(0.4f);
  expect_motion(ev.character(), {0, 0.48f}, 0, 1e-5f);
}

}  // namespace

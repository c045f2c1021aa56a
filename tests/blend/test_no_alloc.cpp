// After warm-up nothing on the per-frame path allocates: sampling, blending, cross-fades, additive and
// masked layers, root motion and finish_pose. A counting global operator new proves it.
#include "anim/blend/additive.hpp"
#include "anim/blend/blend.hpp"
#include "anim/blend/blend_evaluator.hpp"
#include "anim/blend/finish_pose.hpp"
#include "anim/blend/local_sampler.hpp"
#include "anim/blend/playback.hpp"
#include "anim/blend/root_motion.hpp"
#include "rig.hpp"

#include <gtest/gtest.h>

#include "../support/count_allocations.hpp"

#include <vector>

using glskin_test::g_allocations;

namespace {

using namespace glskin;
using namespace blend_test;

TEST(NoAlloc, TheCounterSeesAllocations) {
  const size_t before = g_allocations;
  std::vector<int>* v = new std::vector<int>(10);
  delete v;
  EXPECT_EQ(g_allocations - before, 2u);
}

TEST(NoAlloc, BlendEvaluatorAllocatesNothingAfterInit) {
  const scene::Asset asset = robot();
  std::vector<anim::BlendTexts> setups(4);
  setups[0].blend = "walk:1,run:0.5,wave:1";
  setups[0].mask = "shoulder";
  setups[0].root_motion = true;
  setups[1].crossfade = "walk,run,0.7,0.9,sync";
  setups[1].root_motion = true;
  setups[2].additive = "wave:0.5";
  setups[2].mask = "spine";
  setups[3].blend = "walk:1,run:1,sync";
  setups[3].additive = "turn:0.3:rest";
  setups[3].root_motion = true;
  for (const anim::BlendTexts& texts : setups) {
    anim::BlendOptions options;
    ASSERT_EQ(anim::parse_blend_options(asset, texts, kWalk, options), "");
    anim::BlendEvaluator ev;
    ASSERT_EQ(ev.init(asset, options), "");
    float checksum = 0.0f;
    const size_t before = g_allocations;
    for (float t = 0.0f; t < 4.0f; t += 1.0f / 60.0f) checksum += ev.evaluate(t).palettes[0][3][3].z;
    for (float t : {3.0f, 0.2f, 1.2f, 0.0f}) checksum += ev.evaluate(t).world[kHand][3].x;  // seeks
    EXPECT_EQ(g_allocations - before, 0u) << texts.blend << texts.crossfade << texts.additive;
    EXPECT_TRUE(std::isfinite(checksum));
  }
}

TEST(NoAlloc, ThePiecesAllocateNothingAfterWarmUp) {
  const scene::Asset asset = robot();
  anim::LocalSampler walk(asset, kWalk), wave(asset, kWave);
  std::vector<scene::Transform> a, b, delta(kNodeCount), out(kNodeCount);
  const std::vector<float> mask = {0, 0, 1, 1, 0, 0, 0};
  anim::RootMotion motion;
  ASSERT_EQ(motion.init(asset, kWalk), "");
  anim::Pose pose;
  walk.sample(0.0f, a);
  wave.sample(0.0f, b);
  anim::finish_pose(asset, a, pose);
  anim::Playback playback;
  anim::PlanarMotion total;

  const size_t before = g_allocations;
  for (int frame = 0; frame < 300; ++frame) {
    const float previous = playback.time;
    const anim::PlaybackEvents events = anim::advance(playback, asset.animations[kWalk], 1.0f / 60.0f);
    total = anim::compose(total, motion.step(previous, playback, events));
    walk.sample(playback.time, a);
    wave.sample(anim::wrap_time(frame / 60.0f, kWaveDuration), b);
    motion.remove(a);
    const anim::BlendLayer layers[] = {{a, 0.6f, {}}, {b, 0.4f, mask}};
    anim::blend_poses(layers, out);
    anim::blend_over(out, b, 0.5f, mask);
    anim::make_additive_delta(b, wave.rest(), delta);
    anim::add_layer(out, delta, 0.3f, mask);
    motion.apply(total, out);
    anim::finish_pose(asset, out, pose);
  }
  EXPECT_EQ(g_allocations - before, 0u);
  EXPECT_GT(pose.world[kHips][3].z, 4.0f * kWalkStride);  // five loops walked
}

}  // namespace

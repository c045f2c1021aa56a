// The CLI option parsers (one-line errors naming what is wrong) and BlendEvaluator, the one call
// the CLI makes per frame.
#include "anim/blend/blend_evaluator.hpp"
#include "anim/blend/blend_options.hpp"
#include "anim/blend/local_sampler.hpp"
#include "anim/evaluator.hpp"
#include "expect.hpp"
#include "rig.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

using namespace glskin;
using namespace blend_test;

std::string blend_error(const scene::Asset& asset, const std::string& text) {
  std::vector<anim::ClipWeight> out;
  bool sync = false;
  return anim::parse_blend(asset, text, out, sync);
}

TEST(BlendOptions, BlendByNameAndIndex) {
  const scene::Asset asset = robot();
  std::vector<anim::ClipWeight> out;
  bool sync = true;
  ASSERT_EQ(anim::parse_blend(asset, "walk:0.25, run:0.75", out, sync), "");
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].clip, kWalk);
  EXPECT_EQ(out[0].weight, 0.25f);
  EXPECT_EQ(out[1].clip, kRun);
  EXPECT_EQ(out[1].weight, 0.75f);
  EXPECT_FALSE(sync);
  ASSERT_EQ(anim::parse_blend(asset, "2:1,0:3,sync", out, sync), "");
  EXPECT_EQ(out[0].clip, kWave);
  EXPECT_EQ(out[1].weight, 3.0f);
  EXPECT_TRUE(sync);
}

TEST(BlendOptions, BlendErrorsNameWhatIsWrong) {
  const scene::Asset asset = robot();
  EXPECT_EQ(blend_error(asset, "walk:x"), "--blend 'walk:x': weight 'x' is not a number >= 0");
  EXPECT_EQ(blend_error(asset, "walk:-1,run:1"), "--blend 'walk:-1,run:1': weight '-1' is not a number >= 0");
  EXPECT_EQ(blend_error(asset, "walk,run:1"), "--blend 'walk,run:1': 'walk' needs CLIP:WEIGHT");
  EXPECT_EQ(blend_error(asset, "jog:1"),
            "--blend 'jog:1': no animation 'jog' (there are 4: walk, run, wave, turn)");
  EXPECT_EQ(blend_error(asset, "7:1"),
            "--blend '7:1': no animation '7' (there are 4: walk, run, wave, turn)");
  EXPECT_EQ(blend_error(asset, "walk:0,run:0"), "--blend 'walk:0,run:0': the weights sum to 0");
  EXPECT_EQ(blend_error(asset, ""), "--blend '': expected CLIP:WEIGHT,CLIP:WEIGHT");
  scene::Asset empty;
  EXPECT_EQ(blend_error(empty, "walk:1"),
            "--blend 'walk:1': no animation 'walk': the file has no animations");
}

TEST(BlendOptions, CrossFade) {
  const scene::Asset asset = robot();
  anim::CrossFade f;
  ASSERT_EQ(anim::parse_crossfade(asset, "walk,1,2.5,0.5", f), "");
  EXPECT_EQ(f.from, kWalk);
  EXPECT_EQ(f.to, kRun);
  EXPECT_EQ(f.start, 2.5f);
  EXPECT_EQ(f.duration, 0.5f);
  EXPECT_FALSE(f.sync);
  ASSERT_EQ(anim::parse_crossfade(asset, "walk,run,0,1,sync", f), "");
  EXPECT_TRUE(f.sync);
  EXPECT_EQ(anim::parse_crossfade(asset, "walk,run,1", f),
            "--crossfade 'walk,run,1': expected FROM,TO,START,DURATION[,sync]");
  EXPECT_EQ(anim::parse_crossfade(asset, "walk,run,soon,1", f),
            "--crossfade 'walk,run,soon,1': START 'soon' is not a time in seconds");
  EXPECT_EQ(anim::parse_crossfade(asset, "walk,run,1,-2", f),
            "--crossfade 'walk,run,1,-2': DURATION '-2' is not a time >= 0 in seconds");
  EXPECT_EQ(anim::parse_crossfade(asset, "walk,sprint,1,2", f),
            "--crossfade 'walk,sprint,1,2': no animation 'sprint' (there are 4: walk, run, wave, turn)");
}

TEST(BlendOptions, Additive) {
  const scene::Asset asset = robot();
  anim::ClipWeight cw;
  anim::AdditiveReference ref = anim::AdditiveReference::RestPose;
  ASSERT_EQ(anim::parse_additive(asset, "wave:0.5", cw, ref), "");
  EXPECT_EQ(cw.clip, kWave);
  EXPECT_EQ(cw.weight, 0.5f);
  EXPECT_EQ(ref, anim::AdditiveReference::FirstFrame);
  ASSERT_EQ(anim::parse_additive(asset, "wave:1:rest", cw, ref), "");
  EXPECT_EQ(ref, anim::AdditiveReference::RestPose);
  EXPECT_EQ(anim::parse_additive(asset, "wave", cw, ref), "--additive 'wave': 'wave' needs CLIP:WEIGHT");
}

TEST(BlendOptions, HowTheyCombine) {
  const scene::Asset asset = robot();
  anim::BlendOptions o;
  anim::BlendTexts t;
  EXPECT_FALSE(t.any());
  t.blend = "walk:1,wave:1";
  t.mask = "shoulder";
  t.root_motion = true;
  EXPECT_TRUE(t.any());
  ASSERT_EQ(anim::parse_blend_options(asset, t, -1, o), "");
  EXPECT_EQ(o.mask_root, kShoulder);
  EXPECT_TRUE(o.root_motion);
  t.crossfade = "walk,run,1,1";
  EXPECT_EQ(anim::parse_blend_options(asset, t, -1, o),
            "--blend and --crossfade cannot be combined: give one of them");
  t = {};
  t.mask = "elbow";
  EXPECT_EQ(anim::parse_blend_options(asset, t, kWalk, o), "--mask 'elbow': no node named 'elbow' (7 nodes)");
  t.mask = "shoulder";
  EXPECT_EQ(anim::parse_blend_options(asset, t, kWalk, o),
            "--mask 'shoulder': needs --additive or at least two --blend clips (the layer it restricts)");
  t.additive = "wave:1";
  EXPECT_EQ(anim::parse_blend_options(asset, t, kWalk, o), "");
  t = {};
  t.root_motion = true;
  EXPECT_EQ(anim::parse_blend_options(asset, t, -1, o),
            "--root-motion needs an animation (--animation, --blend or --crossfade)");
  EXPECT_EQ(anim::parse_blend_options(asset, t, kWalk, o), "");
}

anim::BlendEvaluator evaluator(const scene::Asset& asset, const anim::BlendTexts& texts, int clip = -1) {
  anim::BlendOptions o;
  EXPECT_EQ(anim::parse_blend_options(asset, texts, clip, o), "");
  anim::BlendEvaluator ev;
  EXPECT_EQ(ev.init(asset, o), "");
  return ev;
}

TEST(BlendEvaluator, APlainClipIsTheEvaluatorsPose) {
  const scene::Asset asset = robot();
  anim::BlendEvaluator ev = evaluator(asset, {}, kRun);
  anim::Evaluator reference(asset);
  for (float t : {0.1f, 0.45f}) {  // within the first loop: the Evaluator clamps, we loop
    const anim::Pose& got = ev.evaluate(t);
    const anim::Pose& want = reference.evaluate(kRun, t);
    for (int n = 0; n < kNodeCount; ++n) expect_matrix(got.world[n], want.world[n]);
    for (size_t j = 0; j < want.palettes[0].size(); ++j)
      expect_matrix(got.palettes[0][j], want.palettes[0][j]);
  }
  // Past the end it loops.
  const anim::Pose& looped = ev.evaluate(0.1f + 2 * kRunDuration);
  expect_vec(glm::vec3(looped.world[kHips][3]), glm::vec3(reference.evaluate(kRun, 0.1f).world[kHips][3]),
             1e-5f);
}

TEST(BlendEvaluator, BlendOneZeroIsTheFirstClip) {
  const scene::Asset asset = robot();
  anim::BlendTexts t;
  t.blend = "walk:1,run:0";
  anim::BlendEvaluator ev = evaluator(asset, t);
  anim::Evaluator reference(asset);
  const anim::Pose& got = ev.evaluate(0.3f);
  const anim::Pose& want = reference.evaluate(kWalk, 0.3f);
  for (int n = 0; n < kNodeCount; ++n) expect_matrix(got.world[n], want.world[n]);
}

TEST(BlendEvaluator, SyncedBlendSharesThePhase) {
  // walk:1,run:1,sync: the blended loop lasts (1 + 0.6)/2 = 0.8 s; at t = 0.2 both are a quarter in,
  // where walk's leg is at +30° and run's at +60°: nlerp of the two at ½ = 45°.
  const scene::Asset asset = robot();
  anim::BlendTexts t;
  t.blend = "walk:1,run:1,sync";
  anim::BlendEvaluator ev = evaluator(asset, t);
  expect_rotation(ev.evaluate(0.2f).local[kLegL].rotation, axis_angle({1, 0, 0}, deg(45)), 1e-5f);
  expect_rotation(ev.evaluate(0.2f + 0.8f * 3).local[kLegL].rotation, axis_angle({1, 0, 0}, deg(45)), 1e-4f);
}

TEST(BlendEvaluator, MaskLaysTheLastClipOverTheSubtree) {
  const scene::Asset asset = robot();
  anim::BlendTexts t;
  t.blend = "walk:1,wave:1";
  t.mask = "shoulder";
  anim::BlendEvaluator ev = evaluator(asset, t);
  anim::LocalSampler walk(asset, kWalk), wave(asset, kWave);
  std::vector<scene::Transform> a, b;
  walk.sample(0.7f, a);
  wave.sample(0.7f, b);
  const anim::Pose& got = ev.evaluate(0.7f);
  for (int n : {kHips, kSpine, kLegL, kLegR}) expect_same(got.local[n], a[n]);
  for (int n : {kShoulder, kHand}) expect_same(got.local[n], b[n]);
}

TEST(BlendEvaluator, AdditiveWaveOnTheWalk) {
  // wave:0.5 against its first frame: at t = 1 the shoulder is at 90° against -80° (170° about Z), so
  // half of it (nlerp about one axis at ½ is exactly half the angle) turns the walk's -80° to +5°;
  // the hand: half of 40° = 20°.
  const scene::Asset asset = robot();
  anim::BlendTexts t;
  t.additive = "wave:0.5";
  anim::BlendEvaluator ev = evaluator(asset, t, kWalk);
  const anim::Pose& got = ev.evaluate(1.0f);
  expect_rotation(got.local[kShoulder].rotation, axis_angle({0, 0, 1}, deg(5)), 1e-5f);
  expect_rotation(got.local[kHand].rotation, axis_angle({0, 0, 1}, deg(20)), 1e-5f);
  // With the mask on the legs the wave does nothing to the arm.
  t.mask = "leg_l";
  anim::BlendEvaluator masked = evaluator(asset, t, kWalk);
  expect_same(masked.evaluate(1.0f).local[kShoulder], asset.nodes[kShoulder].rest);
}

TEST(BlendEvaluator, BadInputIsAValue) {
  const scene::Asset asset = robot();
  anim::BlendOptions o;
  o.blend = {{kWalk, 1.0f}, {42, 1.0f}};
  anim::BlendEvaluator ev;
  EXPECT_EQ(ev.init(asset, o), "animation 42 out of range");
  EXPECT_EQ(ev.evaluate(1.0f).world.size(), 0u);  // not initialized: an empty pose, no crash
  o = {};
  o.clip = kWalk;
  o.root_motion = true;
  ASSERT_EQ(ev.init(asset, o), "");
  const anim::Pose& p = ev.evaluate(NAN);
  for (const glm::mat4& m : p.world) EXPECT_TRUE(std::isfinite(m[3].x) && std::isfinite(m[3].z));
}

}  // namespace

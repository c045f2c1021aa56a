// Cross-fades: the weight ramp, the clip times with and without time-warp sync, and continuity of
// the blended pose at both ends of the fade.
#include "anim/blend/blend_evaluator.hpp"
#include "anim/blend/crossfade.hpp"
#include "anim/blend/local_sampler.hpp"
#include "anim/blend/playback.hpp"
#include "expect.hpp"
#include "rig.hpp"

#include <gtest/gtest.h>

namespace {

using namespace glskin;
using namespace blend_test;

TEST(CrossFade, WeightRampsLinearly) {
  const anim::CrossFade fade{kWalk, kRun, 2.0f, 0.5f, false};
  EXPECT_EQ(anim::crossfade_at(fade, 1, 0.6f, 1.0f).weight, 0.0f);
  EXPECT_EQ(anim::crossfade_at(fade, 1, 0.6f, 2.0f).weight, 0.0f);
  EXPECT_FLOAT_EQ(anim::crossfade_at(fade, 1, 0.6f, 2.125f).weight, 0.25f);
  EXPECT_EQ(anim::crossfade_at(fade, 1, 0.6f, 2.5f).weight, 1.0f);
  EXPECT_EQ(anim::crossfade_at(fade, 1, 0.6f, 9.0f).weight, 1.0f);
  const anim::CrossFade cut{kWalk, kRun, 2.0f, 0.0f, false};  // no duration: a cut at START
  EXPECT_EQ(anim::crossfade_at(cut, 1, 0.6f, 1.999f).weight, 0.0f);
  EXPECT_EQ(anim::crossfade_at(cut, 1, 0.6f, 2.0f).weight, 1.0f);
}

TEST(CrossFade, WithoutSyncTheTargetStartsAtZero) {
  const anim::CrossFade fade{kWalk, kRun, 2.0f, 0.5f, false};
  const anim::CrossFadeState s = anim::crossfade_at(fade, 1, 0.6f, 2.3f);
  EXPECT_FLOAT_EQ(s.from_time, 2.3f);
  EXPECT_NEAR(s.to_time, 0.3f, 1e-6f);
}

TEST(CrossFade, SyncKeepsOnePhaseAndItsFormula) {
  const float df = kWalkDuration, dt = kRunDuration;
  const anim::CrossFade fade{kWalk, kRun, 2.25f, 0.8f, true};
  for (float t = 0.0f; t < 5.0f; t += 0.05f) {
    const anim::CrossFadeState s = anim::crossfade_at(fade, df, dt, t);
    EXPECT_NEAR(s.from_time / df, s.to_time / dt, 1e-5f) << t;
  }
  // Before the fade the walk runs at its own time; halfway through, φ by the formula in crossfade.hpp:
  // 2.25 + 0.4 + 0.16/1.6·(1/0.6 - 1) = 2.65 + 0.0666…; after it φ grows at 1/0.6 per second.
  EXPECT_FLOAT_EQ(anim::crossfade_at(fade, df, dt, 1.5f).from_time, 1.5f);
  const double mid = 2.25 + 0.4 + 0.4 * 0.4 / (2 * 0.8) * (1 / 0.6 - 1);
  EXPECT_NEAR(anim::crossfade_at(fade, df, dt, 2.65f).from_time, mid, 1e-5);
  const double end = 2.25 + 0.8 * (1 + 1 / 0.6) / 2;
  EXPECT_NEAR(anim::crossfade_at(fade, df, dt, 3.05f).from_time, end, 1e-5);
  EXPECT_NEAR(anim::crossfade_at(fade, df, dt, 4.05f).to_time / dt, end + 1 / 0.6, 1e-5);
}

TEST(CrossFade, SyncedFeetAreInPhase) {
  // Walk legs swing ±30°, run legs ±60° at the same normalized key times: in phase, the run's
  // angle is twice the walk's at every moment of a synced fade.
  const scene::Asset asset = robot();
  anim::LocalSampler walk(asset, kWalk), run(asset, kRun);
  std::vector<scene::Transform> a, b;
  const anim::CrossFade fade{kWalk, kRun, 1.1f, 1.3f, true};
  for (float t = 1.1f; t <= 2.4f; t += 0.01f) {
    const anim::CrossFadeState s = anim::crossfade_at(fade, kWalkDuration, kRunDuration, t);
    walk.sample(anim::wrap_time(s.from_time, kWalkDuration), a);
    run.sample(anim::wrap_time(s.to_time, kRunDuration), b);
    const glm::quat qa = a[kLegL].rotation, qb = b[kLegL].rotation;
    const float angle_a = 2 * std::atan2(qa.x, qa.w), angle_b = 2 * std::atan2(qb.x, qb.w);
    EXPECT_NEAR(angle_b, 2 * angle_a, 2e-3f) << t;  // slerp is not linear in angle, so close
  }
}

anim::BlendEvaluator fading(const scene::Asset& asset, bool sync, bool root_motion) {
  anim::BlendOptions options;
  options.has_crossfade = true;
  options.crossfade = {kWalk, kRun, 1.3f, 0.7f, sync};
  options.root_motion = root_motion;
  anim::BlendEvaluator ev;
  EXPECT_EQ(ev.init(asset, options), "");
  return ev;
}

void expect_continuous_at(anim::BlendEvaluator& ev, float t, float eps) {
  const std::vector<scene::Transform> before = ev.evaluate(t - eps).local;
  const std::vector<scene::Transform> at = ev.evaluate(t).local;
  const std::vector<scene::Transform> after = ev.evaluate(t + eps).local;
  // The fastest joint (run legs, 240°/0.6 s·… ≈ 7 rad/s; hips ≤ 3 m/s) moves well under 10·eps.
  EXPECT_LT(pose_distance(before, at), 10 * eps) << t;
  EXPECT_LT(pose_distance(at, after), 10 * eps) << t;
}

TEST(CrossFade, ThePoseIsContinuousAtStartAndEnd) {
  const scene::Asset asset = robot();
  for (bool sync : {false, true})
    for (bool root_motion : {false, true}) {
      anim::BlendEvaluator ev = fading(asset, sync, root_motion);
      for (float eps : {1e-3f, 1e-4f}) {
        expect_continuous_at(ev, 1.3f, eps);
        expect_continuous_at(ev, 2.0f, eps);
      }
    }
}

TEST(CrossFade, AtItsEndsThePoseIsEachClip) {
  const scene::Asset asset = robot();
  anim::BlendEvaluator ev = fading(asset, false, false);
  anim::LocalSampler walk(asset, kWalk), run(asset, kRun);
  std::vector<scene::Transform> want;
  walk.sample(anim::wrap_time(1.3f, kWalkDuration), want);
  const std::vector<scene::Transform> start = ev.evaluate(1.3f).local;
  for (int n = 0; n < kNodeCount; ++n) expect_same(start[n], want[n]);
  run.sample(anim::wrap_time(2.0f - 1.3f, kRunDuration), want);
  const std::vector<scene::Transform> end = ev.evaluate(2.0f).local;
  for (int n = 0; n < kNodeCount; ++n) expect_near(end[n], want[n], 1e-5f);
  // Halfway the run's spine lean (15°, the walk has none) is half in: nlerp of 0° and 15° at ½ = 7.5°.
  const std::vector<scene::Transform> mid = ev.evaluate(1.65f).local;
  expect_rotation(mid[kSpine].rotation, axis_angle({1, 0, 0}, deg(7.5f)), 1e-5f);
}

TEST(CrossFade, ACutJumpsAndTheTestSeesIt) {
  // The continuity check above can fail: a zero-length fade from walk to run jumps at START.
  const scene::Asset asset = robot();
  anim::BlendOptions options;
  options.has_crossfade = true;
  options.crossfade = {kWalk, kRun, 1.3f, 0.0f, false};
  anim::BlendEvaluator ev;
  ASSERT_EQ(ev.init(asset, options), "");
  const std::vector<scene::Transform> before = ev.evaluate(1.3f - 1e-3f).local;
  const std::vector<scene::Transform> at = ev.evaluate(1.3f).local;
  EXPECT_GT(pose_distance(before, at), 0.1f);
}

}  // namespace

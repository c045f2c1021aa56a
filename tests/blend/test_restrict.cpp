// BlendEvaluator::restrict_world: the render path computes world matrices only for the nodes it draws (and
// their ancestors), with the same bits as the full pass; the other nodes keep what they last held.
#include "anim/blend/blend_evaluator.hpp"
#include "anim/blend/finish_pose.hpp"
#include "rig.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

namespace {

using namespace blend_test;

bool same_bits(const glm::mat4& a, const glm::mat4& b) {
  return std::memcmp(&a[0][0], &b[0][0], sizeof(glm::mat4)) == 0;
}

anim::BlendOptions crossfade() {
  anim::BlendOptions o;
  o.has_crossfade = true;
  o.crossfade = {kWalk, kRun, 0.2f, 0.6f, false};
  return o;
}
anim::BlendOptions blend() {
  anim::BlendOptions o;
  o.blend = {{kWalk, 0.7f}, {kRun, 0.3f}};
  return o;
}
anim::BlendOptions masked() {
  anim::BlendOptions o;
  o.blend = {{kWalk, 0.5f}, {kWave, 0.5f}};
  o.mask_root = kSpine;
  return o;
}

TEST(BlendRestrictWorld, TheSubsetIsTheNodesAndTheirAncestorsInHierarchyOrder) {
  const scene::Asset asset = robot();
  const anim::WorldSubset s = anim::world_subset(asset, {kHand, 99, -3});  // out-of-range ones ignored
  EXPECT_EQ(s.order, (std::vector<int>{kHips, kSpine, kShoulder, kHand}));
  EXPECT_TRUE(s.unlisted.empty());
  EXPECT_EQ(s.needed, (std::vector<uint8_t>{1, 1, 1, 1, 0, 0, 0}));
}

TEST(BlendRestrictWorld, NeededNodesMatchTheFullPassBitForBitAndTheRestStayStale) {
  const scene::Asset asset = robot();
  for (const anim::BlendOptions& options : {crossfade(), blend(), masked()}) {
    anim::BlendEvaluator full, restricted;
    ASSERT_EQ(full.init(asset, options), "");
    ASSERT_EQ(restricted.init(asset, options), "");
    const std::vector<glm::mat4> at_init = restricted.pose().world;  // init evaluates every node at t = 0
    restricted.restrict_world({kHand});
    ASSERT_NE(restricted.world_subset(), nullptr);
    int moved = 0;
    for (float t = 0.05f; t < 1.5f; t += 0.1f) {
      const anim::Pose& want = full.evaluate(t);
      const anim::Pose& got = restricted.evaluate(t);
      for (int n : {kHips, kSpine, kShoulder, kHand})
        EXPECT_TRUE(same_bits(got.world[n], want.world[n])) << n << " " << t;
      for (int n : {kLegL, kLegR, kBody}) {
        EXPECT_TRUE(same_bits(got.world[n], at_init[n])) << n << " " << t;
        if (!same_bits(want.world[n], at_init[n])) ++moved;
      }
      // Palette entries: the needed joints' as the full pass, the legs' as at init.
      const std::vector<int>& joints = asset.skins[0].joints;
      for (size_t j = 0; j < joints.size(); ++j) {
        const bool needed =
            joints[j] == kHips || joints[j] == kSpine || joints[j] == kShoulder || joints[j] == kHand;
        if (needed) EXPECT_TRUE(same_bits(got.palettes[0][j], want.palettes[0][j])) << j << " " << t;
      }
      EXPECT_EQ(got.local.size(), want.local.size());
    }
    EXPECT_GT(moved, 0);  // the legs do move in the full pass: the restriction is what kept them still
  }
}

TEST(BlendRestrictWorld, AnEmptyListRestoresEveryNodeAndInitDropsTheRestriction) {
  const scene::Asset asset = robot();
  anim::BlendEvaluator full, ev;
  ASSERT_EQ(full.init(asset, crossfade()), "");
  ASSERT_EQ(ev.init(asset, crossfade()), "");
  ev.restrict_world({kHand});
  ev.evaluate(0.7f);
  ev.restrict_world({});
  EXPECT_EQ(ev.world_subset(), nullptr);
  const anim::Pose& want = full.evaluate(0.9f);
  const anim::Pose& got = ev.evaluate(0.9f);
  for (int n = 0; n < kNodeCount; ++n) EXPECT_TRUE(same_bits(got.world[n], want.world[n])) << n;
  ev.restrict_world({kHand});
  ASSERT_EQ(ev.init(asset, blend()), "");
  EXPECT_EQ(ev.world_subset(), nullptr);
}

}  // namespace

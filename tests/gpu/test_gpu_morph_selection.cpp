// Which morph targets a draw applies (skin.vert has room for kMaxMorphTargets), by hand.
#include "gpu/morph_selection.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace glskin::gpu {
namespace {

std::vector<int> indices(const MorphSelection& s) {
  return std::vector<int>(s.index, s.index + s.count);
}

TEST(MorphSelection, UpToTheLimitEveryTargetIsKeptZerosIncluded) {
  const std::vector<float> w = {0.0f, 0.5f, -0.25f};
  MorphSelection s;
  select_morph_targets(w.data(), 3, s);
  EXPECT_EQ(indices(s), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(std::vector<float>(s.weight, s.weight + 3), w);
  select_morph_targets(nullptr, 0, s);
  EXPECT_EQ(s.count, 0);
}

TEST(MorphSelection, ManyTargetsFewActiveAreAllKept) {
  std::vector<float> w(100, 0.0f);
  w[3] = 0.2f;
  w[71] = -0.9f;
  w[99] = 1.0f;
  MorphSelection s;
  select_morph_targets(w.data(), 100, s);
  EXPECT_EQ(indices(s), (std::vector<int>{3, 71, 99}));
  EXPECT_EQ(std::vector<float>(s.weight, s.weight + 3), (std::vector<float>{0.2f, -0.9f, 1.0f}));
}

TEST(MorphSelection, MoreActiveThanSlotsKeepsTheLargestMagnitudes) {
  // 40 targets, |w_t| = t + 1 with alternating signs: the 32 largest are targets 8..39.
  std::vector<float> w(40);
  for (int t = 0; t < 40; ++t) w[t] = (t % 2 == 0 ? 1.0f : -1.0f) * static_cast<float>(t + 1);
  MorphSelection s;
  select_morph_targets(w.data(), 40, s);
  ASSERT_EQ(s.count, kMaxMorphTargets);
  for (int k = 0; k < kMaxMorphTargets; ++k) {
    EXPECT_EQ(s.index[k], 8 + k);
    EXPECT_EQ(s.weight[k], w[8 + k]);
  }
}

TEST(MorphSelection, TiesKeepTheLowerIndex) {
  std::vector<float> w(33, 0.5f);  // 33 equal weights for 32 slots: target 32 is the one left out
  MorphSelection s;
  select_morph_targets(w.data(), 33, s);
  ASSERT_EQ(s.count, kMaxMorphTargets);
  EXPECT_EQ(s.index[0], 0);
  EXPECT_EQ(s.index[kMaxMorphTargets - 1], 31);
}

}  // namespace
}  // namespace glskin::gpu

// Animated bounds on hand-built scenes.
#include "skin/bounds.hpp"

#include "scene/hierarchy.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace {

using namespace glskin;

void expect_vec(const glm::vec3& got, const glm::vec3& want) {
  EXPECT_NEAR(got.x, want.x, 1e-5f);
  EXPECT_NEAR(got.y, want.y, 1e-5f);
  EXPECT_NEAR(got.z, want.z, 1e-5f);
}

scene::Primitive cube() {
  scene::Primitive prim;
  for (int i = 0; i < 8; ++i)
    prim.positions.push_back({i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f, i & 4 ? 1.0f : -1.0f});
  return prim;
}

// Scene 0: node 0 (cube mesh 0 at T(10,0,0)), node 1 (a joint at T(0,5,0)), node 2 (skinned cube
// mesh 1 with skin 0 = {node 1}, at T(100,0,0), which skinning ignores).
// Scene 1: node 3, a cube far away. Animation 0 moves node 0 in x: 10 → 20 → 10 at t = 0, 1, 2.
scene::Asset asset_with_scenes() {
  scene::Asset asset;
  asset.meshes.resize(2);
  asset.meshes[0].primitives = {cube()};
  scene::Primitive skinned = cube();
  skinned.joints0.assign(8, glm::u16vec4(0));
  skinned.weights0.assign(8, glm::vec4(1, 0, 0, 0));
  asset.meshes[1].primitives = {skinned};
  asset.nodes.resize(4);
  asset.nodes[0].mesh = 0;
  asset.nodes[0].rest.translation = {10, 0, 0};
  asset.nodes[1].rest.translation = {0, 5, 0};
  asset.nodes[2].mesh = 1;
  asset.nodes[2].skin = 0;
  asset.nodes[2].rest.translation = {100, 0, 0};
  asset.nodes[3].mesh = 0;
  asset.nodes[3].rest.translation = {-1000, 0, 0};
  scene::Skin skin;
  skin.joints = {1};
  skin.inverse_bind_matrices = {glm::mat4(1.0f)};
  asset.skins.push_back(skin);
  asset.scenes.push_back({"main", {0, 1, 2}});
  asset.scenes.push_back({"other", {3}});
  scene::Animation a;
  scene::Sampler s;
  s.times = {0, 1, 2};
  s.values = {10, 0, 0, 20, 0, 0, 10, 0, 0};
  s.components = 3;
  a.samplers.push_back(s);
  a.channels.push_back({0, 0, scene::TargetPath::Translation});
  a.duration = 2;
  asset.animations.push_back(a);
  EXPECT_EQ(scene::compute_hierarchy(asset), "");
  return asset;
}

TEST(Bounds, RestPoseSkinnedAndUnskinned) {
  const scene::Asset asset = asset_with_scenes();
  glm::vec3 lo, hi;
  ASSERT_TRUE(skin::animated_bounds(asset, 0, -1, 10, lo, hi));
  // Unskinned cube at x ∈ [9, 11]; skinned cube through T(0,5,0): y ∈ [4, 6], x ∈ [-1, 1].
  expect_vec(lo, {-1, -1, -1});
  expect_vec(hi, {11, 6, 1});
}

TEST(Bounds, SamplesAreSpreadOverTheClipIncludingBothEnds) {
  const scene::Asset asset = asset_with_scenes();
  glm::vec3 lo, hi;
  ASSERT_TRUE(skin::animated_bounds(asset, 0, 0, 3, lo, hi));  // t = 0, 1, 2: reaches x = 20 + 1
  expect_vec(hi, {21, 6, 1});
  ASSERT_TRUE(skin::animated_bounds(asset, 0, 0, 2, lo, hi));  // t = 0, 2 only: the peak is missed
  expect_vec(hi, {11, 6, 1});
  ASSERT_TRUE(skin::animated_bounds(asset, 0, 0, 5, lo, hi));  // t = 0, 0.5, 1, 1.5, 2
  expect_vec(hi, {21, 6, 1});
}

TEST(Bounds, OnlyTheRequestedScene) {
  const scene::Asset asset = asset_with_scenes();
  glm::vec3 lo, hi;
  ASSERT_TRUE(skin::animated_bounds(asset, 1, -1, 1, lo, hi));
  expect_vec(lo, {-1001, -1, -1});
  expect_vec(hi, {-999, 1, 1});
}

TEST(Bounds, MorphTargetsCount) {
  scene::Asset asset = asset_with_scenes();
  asset.meshes[0].primitives[0].targets.resize(1);
  asset.meshes[0].primitives[0].targets[0].positions.assign(8, glm::vec3(0, 0, 4));
  asset.meshes[0].weights = {0.5f};
  glm::vec3 lo, hi;
  ASSERT_TRUE(skin::animated_bounds(asset, 1, -1, 1, lo, hi));
  expect_vec(lo, {-1001, -1, 1});
  expect_vec(hi, {-999, 1, 3});
}

TEST(Bounds, NothingToBound) {
  scene::Asset asset = asset_with_scenes();
  glm::vec3 lo(7), hi(7);
  EXPECT_FALSE(skin::animated_bounds(asset, 5, 0, 3, lo, hi));
  EXPECT_FALSE(skin::animated_bounds(asset, -1, 0, 3, lo, hi));
  asset.scenes.push_back({"joint only", {1}});
  EXPECT_FALSE(skin::animated_bounds(asset, 2, 0, 3, lo, hi));
  EXPECT_EQ(lo, glm::vec3(7));  // untouched on failure
}

}  // namespace

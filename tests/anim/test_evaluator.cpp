// The evaluator on hand-built assets: hierarchy, palettes, rest pose, matrix nodes, morph weights.
#include "anim/evaluator.hpp"
#include "scene/hierarchy.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

namespace {

using namespace glskin;
using scene::Interpolation;
using scene::TargetPath;

constexpr float kEps = 1e-5f;
const float kHalfSqrt2 = std::sqrt(2.0f) / 2.0f;

void expect_mat(const glm::mat4& got, const glm::mat4& want, float eps = kEps) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(got[c][r], want[c][r], eps) << "column " << c << " row " << r;
}

glm::mat4 columns(glm::vec3 c0, glm::vec3 c1, glm::vec3 c2, glm::vec3 c3) {
  return glm::mat4(glm::vec4(c0, 0), glm::vec4(c1, 0), glm::vec4(c2, 0), glm::vec4(c3, 1));
}

glm::quat rot_z(float degrees) {
  return glm::angleAxis(glm::radians(degrees), glm::vec3(0, 0, 1));
}

int add_sampler(scene::Animation& a, std::vector<float> times, std::vector<float> values, int components,
                Interpolation mode = Interpolation::Linear) {
  scene::Sampler s;
  s.times = std::move(times);
  s.values = std::move(values);
  s.components = components;
  s.interpolation = mode;
  a.samplers.push_back(std::move(s));
  return static_cast<int>(a.samplers.size()) - 1;
}

void add_channel(scene::Animation& a, int sampler, int node, TargetPath path) {
  a.channels.push_back({sampler, node, path});
}

// Two joints and a skinned mesh node (whose own transform the spec ignores):
//   node 0 "hip":  T(1,0,0) Rz(90°)        node 1 "knee": child of 0, T(0,2,0)
//   node 2 mesh:   T(100,0,0), skin 0, a root
// Bind pose = rest pose, so by hand: W0 = T(1,0,0) Rz90, W1 = W0 T(0,2,0) = T(-1,0,0) Rz90,
//   inverse(W0) = Rz(-90) T(-1,0,0): columns (0,-1,0) (1,0,0) (0,0,1), translation (0,1,0)
//   inverse(W1) = Rz(-90) T(1,0,0):  same rotation, translation (0,-1,0).
// Animation 0 over [0, 2]: hip translation (1,0,0) → (1,0,4), knee rotation 0° → 90° about Z.
scene::Asset two_joint_rig() {
  scene::Asset asset;
  asset.nodes.resize(3);
  asset.nodes[0].name = "hip";
  asset.nodes[0].rest.translation = {1, 0, 0};
  asset.nodes[0].rest.rotation = rot_z(90);
  asset.nodes[0].children = {1};
  asset.nodes[1].name = "knee";
  asset.nodes[1].rest.translation = {0, 2, 0};
  asset.nodes[2].rest.translation = {100, 0, 0};
  asset.nodes[2].mesh = 0;
  asset.nodes[2].skin = 0;
  asset.meshes.resize(1);
  asset.meshes[0].primitives.resize(1);
  scene::Skin skin;
  skin.joints = {0, 1};
  skin.inverse_bind_matrices = {columns({0, -1, 0}, {1, 0, 0}, {0, 0, 1}, {0, 1, 0}),
                                columns({0, -1, 0}, {1, 0, 0}, {0, 0, 1}, {0, -1, 0})};
  asset.skins.push_back(skin);
  asset.scenes.push_back({"", {0, 2}});

  scene::Animation a;
  add_channel(a, add_sampler(a, {0, 2}, {1, 0, 0, 1, 0, 4}, 3), 0, TargetPath::Translation);
  const glm::quat q = rot_z(90);
  add_channel(a, add_sampler(a, {0, 2}, {0, 0, 0, 1, q.x, q.y, q.z, q.w}, 4), 1, TargetPath::Rotation);
  a.duration = 2;
  asset.animations.push_back(a);
  EXPECT_EQ(scene::compute_hierarchy(asset), "");
  return asset;
}

TEST(Rig, RestPoseWorldAndIdentityPalette) {
  const scene::Asset asset = two_joint_rig();
  anim::Evaluator ev(asset);
  const anim::Pose& pose = ev.evaluate(-1, 0.0f);
  expect_mat(pose.world[0], columns({0, 1, 0}, {-1, 0, 0}, {0, 0, 1}, {1, 0, 0}));
  expect_mat(pose.world[1], columns({0, 1, 0}, {-1, 0, 0}, {0, 0, 1}, {-1, 0, 0}));
  expect_mat(pose.world[2], columns({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {100, 0, 0}));
  ASSERT_EQ(pose.palettes.size(), 1u);
  ASSERT_EQ(pose.palettes[0].size(), 2u);
  for (const glm::mat4& m : pose.palettes[0]) expect_mat(m, glm::mat4(1.0f));
}

TEST(Rig, AnimatedHierarchyAndPaletteByHand) {
  const scene::Asset asset = two_joint_rig();
  anim::Evaluator ev(asset);
  // t = 1: hip at (1,0,2); knee rotated 45°, so W1 = T(1,0,2) Rz90 T(0,2,0) Rz45 = T(-1,0,2) Rz135.
  const anim::Pose& pose = ev.evaluate(0, 1.0f);
  EXPECT_NEAR(pose.local[0].translation.z, 2.0f, kEps);
  expect_mat(pose.world[0], columns({0, 1, 0}, {-1, 0, 0}, {0, 0, 1}, {1, 0, 2}));
  expect_mat(pose.world[1],
             columns({-kHalfSqrt2, kHalfSqrt2, 0}, {-kHalfSqrt2, -kHalfSqrt2, 0}, {0, 0, 1}, {-1, 0, 2}));
  // Palette 0 = W0 · inverse(W0 at bind) = T(0,0,2).
  expect_mat(pose.palettes[0][0], columns({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 2}));
  // Palette 1 = T(-1,0,2) Rz135 Rz(-90) T(1,0,0) = T(-1,0,2) Rz45 T(1,0,0):
  //   rotation Rz45, translation (-1 + √2/2, √2/2, 2).
  expect_mat(pose.palettes[0][1], columns({kHalfSqrt2, kHalfSqrt2, 0}, {-kHalfSqrt2, kHalfSqrt2, 0},
                                          {0, 0, 1}, {-1 + kHalfSqrt2, kHalfSqrt2, 2}));
  // The knee's bind position (-1,0,0) follows the knee to (-1,0,2).
  const glm::vec4 knee = pose.palettes[0][1] * glm::vec4(-1, 0, 0, 1);
  EXPECT_NEAR(knee.x, -1.0f, kEps);
  EXPECT_NEAR(knee.y, 0.0f, kEps);
  EXPECT_NEAR(knee.z, 2.0f, kEps);
}

TEST(Rig, TimeIsClampedAndRestPoseRestoresUnanimatedValues) {
  const scene::Asset asset = two_joint_rig();
  anim::Evaluator ev(asset);
  expect_mat(ev.evaluate(0, -3.0f).world[0], columns({0, 1, 0}, {-1, 0, 0}, {0, 0, 1}, {1, 0, 0}));
  expect_mat(ev.evaluate(0, 50.0f).world[1], columns({-1, 0, 0}, {0, -1, 0}, {0, 0, 1}, {-1, 0, 4}));
  // Back to the rest pose, then an out-of-range animation index (also the rest pose).
  expect_mat(ev.evaluate(-1, 1.0f).world[1], columns({0, 1, 0}, {-1, 0, 0}, {0, 0, 1}, {-1, 0, 0}));
  expect_mat(ev.evaluate(0, 2.0f).world[1], columns({-1, 0, 0}, {0, -1, 0}, {0, 0, 1}, {-1, 0, 4}));
  expect_mat(ev.evaluate(7, 1.0f).world[0], columns({0, 1, 0}, {-1, 0, 0}, {0, 0, 1}, {1, 0, 0}));
  expect_mat(ev.pose().world[1], columns({0, 1, 0}, {-1, 0, 0}, {0, 0, 1}, {-1, 0, 0}));
}

TEST(Rig, ForwardPlaybackMatchesFreshEvaluationsAtEveryTime) {
  // Cursors remembered between calls must give exactly what a fresh evaluator (binary search) gives.
  scene::Asset asset = two_joint_rig();
  scene::Animation& a = asset.animations[0];
  a.samplers[0].times = {0, 0.1f, 0.2f, 0.7f, 2};
  a.samplers[0].values = {1, 0, 0, 2, 0, 0, 1, 3, 0, 0, 0, 0, 1, 0, 4};
  anim::Evaluator playing(asset);
  for (float t = -0.1f; t < 2.2f; t += 0.03f) {
    const glm::mat4 got = playing.evaluate(0, t).palettes[0][1];
    anim::Evaluator fresh(asset);
    EXPECT_EQ(got, fresh.evaluate(0, t).palettes[0][1]) << "t = " << t;
  }
  for (float t : {1.5f, 0.05f, 0.15f, 2.0f, 0.0f}) {
    const glm::mat4 got = playing.evaluate(0, t).world[1];
    anim::Evaluator fresh(asset);
    EXPECT_EQ(got, fresh.evaluate(0, t).world[1]) << "seek to t = " << t;
  }
}

TEST(Rig, ScaleChannelAndStepInterpolation) {
  scene::Asset asset = two_joint_rig();
  scene::Animation& a = asset.animations[0];
  add_channel(a, add_sampler(a, {0, 1}, {1, 1, 1, 2, 3, 4}, 3, Interpolation::Step), 1, TargetPath::Scale);
  anim::Evaluator ev(asset);
  // At t = 1 the knee is Rz135 with scale (2,3,4): columns scaled 2, 3, 4.
  expect_mat(ev.evaluate(0, 1.0f).world[1],
             columns({-2 * kHalfSqrt2, 2 * kHalfSqrt2, 0}, {-3 * kHalfSqrt2, -3 * kHalfSqrt2, 0}, {0, 0, 4},
                     {-1, 0, 2}));
  EXPECT_EQ(ev.evaluate(0, 0.5f).local[1].scale, glm::vec3(1, 1, 1));
}

TEST(Rig, MalformedChannelsAreSkipped) {
  scene::Asset asset = two_joint_rig();
  scene::Animation& a = asset.animations[0];
  const int bad_rotation = add_sampler(a, {0, 1}, {0, 0, 0, 5, 5, 5}, 3);  // 3 components for a rotation
  add_channel(a, bad_rotation, 0, TargetPath::Rotation);
  add_channel(a, 0, 99, TargetPath::Translation);                                // node out of range
  add_channel(a, 42, 0, TargetPath::Translation);                                // sampler out of range
  add_channel(a, add_sampler(a, {}, {}, 3), 0, TargetPath::Scale);               // no keys
  add_channel(a, add_sampler(a, {0, 1}, {0.5f, 1}, 1), 0, TargetPath::Weights);  // node has no mesh
  anim::Evaluator ev(asset);
  expect_mat(ev.evaluate(0, 1.0f).world[0], columns({0, 1, 0}, {-1, 0, 0}, {0, 0, 1}, {1, 0, 2}));
}

TEST(MatrixNodes, UseTheirMatrixUnlessAnimated) {
  scene::Asset asset;
  asset.nodes.resize(2);
  asset.nodes[0].has_matrix = true;
  asset.nodes[0].matrix = columns({2, 0, 0}, {0, 2, 0}, {0, 0, 2}, {0, 5, 0});  // S(2) then T(0,5,0)
  asset.nodes[0].children = {1};
  asset.nodes[1].rest.translation = {1, 0, 0};
  scene::Animation a;
  add_channel(a, add_sampler(a, {0, 1}, {0, 0, 7, 0, 0, 7}, 3), 0, TargetPath::Translation);
  asset.animations.push_back(a);
  ASSERT_EQ(scene::compute_hierarchy(asset), "");

  anim::Evaluator ev(asset);
  // Rest: child world = M · (1,0,0) = (2,5,0).
  expect_mat(ev.evaluate(-1, 0.0f).world[1], columns({2, 0, 0}, {0, 2, 0}, {0, 0, 2}, {2, 5, 0}));
  // Animated (invalid glTF, handled): the node's rest TRS (identity here) with the channel applied.
  expect_mat(ev.evaluate(0, 0.5f).world[1], columns({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 7}));
  expect_mat(ev.evaluate(-1, 0.0f).world[0], asset.nodes[0].matrix);
}

TEST(MorphWeights, DefaultsOverridesAndChannels) {
  scene::Asset asset;
  asset.meshes.resize(2);
  asset.meshes[0].weights = {0.5f, 0.25f};
  asset.meshes[0].primitives.resize(1);
  asset.meshes[0].primitives[0].targets.resize(2);
  asset.meshes[1].primitives.resize(1);
  asset.meshes[1].primitives[0].targets.resize(3);  // no default weights: zeros
  asset.nodes.resize(4);
  asset.nodes[0].mesh = 0;
  asset.nodes[1].mesh = 0;
  asset.nodes[1].weights = {1.0f, 0.0f};
  asset.nodes[2].mesh = 1;
  scene::Animation a;
  add_channel(a, add_sampler(a, {0, 1}, {0, 0, 1, 0.5f}, 2), 0, TargetPath::Weights);
  add_channel(a, add_sampler(a, {0, 1}, {0, 1, 0, 1, 0, 0}, 3, Interpolation::Step), 2, TargetPath::Weights);
  asset.animations.push_back(a);
  ASSERT_EQ(scene::compute_hierarchy(asset), "");

  anim::Evaluator ev(asset);
  const anim::Pose& rest = ev.evaluate(-1, 0.0f);
  EXPECT_EQ(rest.morph_weights[0], (std::vector<float>{0.5f, 0.25f}));
  EXPECT_EQ(rest.morph_weights[1], (std::vector<float>{1.0f, 0.0f}));
  EXPECT_EQ(rest.morph_weights[2], (std::vector<float>{0.0f, 0.0f, 0.0f}));
  EXPECT_TRUE(rest.morph_weights[3].empty());

  const anim::Pose& pose = ev.evaluate(0, 0.5f);
  ASSERT_EQ(pose.morph_weights[0].size(), 2u);
  EXPECT_NEAR(pose.morph_weights[0][0], 0.5f, kEps);
  EXPECT_NEAR(pose.morph_weights[0][1], 0.25f, kEps);
  EXPECT_EQ(pose.morph_weights[1], (std::vector<float>{1.0f, 0.0f}));  // not animated
  EXPECT_EQ(pose.morph_weights[2], (std::vector<float>{0.0f, 1.0f, 0.0f}));
  EXPECT_NEAR(ev.evaluate(0, 0.75f).morph_weights[0][1], 0.375f, kEps);
  EXPECT_EQ(ev.evaluate(-1, 0.75f).morph_weights[0], (std::vector<float>{0.5f, 0.25f}));
}

TEST(DeepChain, HundredThousandNodesWithoutRecursion) {
  constexpr int kCount = 100000;
  scene::Asset asset;
  asset.nodes.resize(kCount);
  for (int n = 0; n < kCount; ++n) {
    asset.nodes[n].rest.translation = {0, 1, 0};
    if (n + 1 < kCount) asset.nodes[n].children = {n + 1};
  }
  scene::Animation a;
  add_channel(a, add_sampler(a, {0, 1}, {0, 1, 0, 8, 1, 0}, 3), 0, TargetPath::Translation);
  asset.animations.push_back(a);
  ASSERT_EQ(scene::compute_hierarchy(asset), "");
  anim::Evaluator ev(asset);
  // Integer sums are exact in float: the last node is at y = 100 000 (the root's own 1 included).
  const glm::vec4 last = ev.evaluate(0, 0.5f).world[kCount - 1][3];
  EXPECT_EQ(last, glm::vec4(4, kCount, 0, 1));
  EXPECT_EQ(ev.evaluate(-1, 0.0f).world[kCount / 2][3], glm::vec4(0, kCount / 2 + 1, 0, 1));
}

TEST(Empty, AnAssetWithNothingEvaluates) {
  scene::Asset asset;
  anim::Evaluator ev(asset);
  EXPECT_TRUE(ev.evaluate(0, 1.0f).world.empty());
}

}  // namespace

namespace {

// sample_local + finish is evaluate; an edit between them shows in world and palette; finish_from
// takes another local pose. By hand for the rig at t = 1: hip at (1,0,2), knee rotated 45°.
TEST(Split, SampleLocalThenFinishEqualsEvaluate) {
  const scene::Asset asset = two_joint_rig();
  anim::Evaluator a(asset), b(asset);
  for (float t : {0.0f, 0.5f, 1.0f, 1.7f, 0.2f}) {
    const anim::Pose& want = a.evaluate(0, t);
    b.sample_local(0, t);
    const anim::Pose& got = b.finish();
    for (size_t n = 0; n < want.world.size(); ++n) expect_mat(got.world[n], want.world[n]);
    for (size_t j = 0; j < want.palettes[0].size(); ++j) expect_mat(got.palettes[0][j], want.palettes[0][j]);
  }
}

TEST(Split, SampleLocalLeavesWorldAloneAndAnEditShowsAfterFinish) {
  const scene::Asset asset = two_joint_rig();
  anim::Evaluator ev(asset);
  ev.evaluate(-1, 0.0f);
  const glm::mat4 rest_world0 = ev.pose().world[0];
  ev.sample_local(0, 1.0f);
  EXPECT_NEAR(ev.pose().local[0].translation.z, 2.0f, kEps);
  expect_mat(ev.pose().world[0], rest_world0);  // not yet finished

  // Move the hip to (5,0,0) by hand: W0 = T(5,0,0) Rz90, knee at W0 T(0,2,0) = T(3,0,0) Rz90 Rz45.
  ev.mutable_pose().local[0].translation = {5, 0, 0};
  const anim::Pose& p = ev.finish();
  EXPECT_NEAR(p.world[0][3].x, 5.0f, kEps);
  EXPECT_NEAR(p.world[1][3].x, 3.0f, kEps);
  EXPECT_NEAR(p.world[1][3].y, 0.0f, kEps);
  // Knee world x axis: Rz(135°) → (-√2/2, √2/2, 0).
  EXPECT_NEAR(p.world[1][0].x, -kHalfSqrt2, kEps);
  EXPECT_NEAR(p.world[1][0].y, kHalfSqrt2, kEps);
  // Palette 0 = W0 × inverse(bind W0) = T(4,0,0).
  expect_mat(p.palettes[0][0], columns({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {4, 0, 0}));
}

TEST(Split, FinishFromCopiesAnotherLocalPose) {
  const scene::Asset asset = two_joint_rig();
  anim::Evaluator ev(asset);
  std::vector<scene::Transform> local(3);
  local[0].translation = {0, 0, 7};  // hip: no rotation now
  local[1].translation = {0, 2, 0};
  const anim::Pose& p = ev.finish_from(local);
  EXPECT_NEAR(p.local[0].translation.z, 7.0f, kEps);
  expect_mat(p.world[1], columns({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 2, 7}));
  // A shorter pose copies what it has and keeps the rest.
  const anim::Pose& q = ev.finish_from(std::vector<scene::Transform>(1));
  expect_mat(q.world[1], columns({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 2, 0}));
}

}  // namespace

namespace {

// restrict_world: the two-joint rig plus a helper node under the knee that nothing renders. The joints'
// world matrices and palettes and the mesh node's are exactly those of the full pass; the helper keeps its
// old matrix; an empty list brings it back.
TEST(RestrictWorld, RenderNodesGetTheFullPassValuesOthersKeepTheirOld) {
  scene::Asset asset = two_joint_rig();
  asset.nodes.resize(4);
  asset.nodes[3].rest.translation = {0, 0, 5};
  asset.nodes[1].children = {3};
  ASSERT_EQ(scene::compute_hierarchy(asset), "");
  EXPECT_EQ(anim::render_nodes(asset), (std::vector<int>{0, 1, 2}));  // joints, then the mesh node
  anim::Evaluator full(asset), restricted(asset);
  restricted.restrict_world(anim::render_nodes(asset));
  const glm::mat4 helper_rest = restricted.evaluate(-1, 0.0f).world[3];
  EXPECT_EQ(helper_rest, glm::mat4(1.0f));  // never computed: the evaluator's initial identity
  for (float t : {0.3f, 1.0f, 1.7f}) {
    const anim::Pose& want = full.evaluate(0, t);
    const anim::Pose& got = restricted.evaluate(0, t);
    for (int n : {0, 1, 2}) EXPECT_EQ(got.world[n], want.world[n]) << "node " << n << " t " << t;
    EXPECT_EQ(got.palettes, want.palettes) << "t " << t;
    EXPECT_EQ(got.world[3], glm::mat4(1.0f));
  }
  // The helper by hand at t = 1.7 with every node back: W1 · T(0,0,5).
  restricted.restrict_world({});
  const anim::Pose& all = restricted.evaluate(0, 1.7f);
  expect_mat(all.world[3], all.world[1] * glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 5)));
  EXPECT_EQ(all.world[3], full.evaluate(0, 1.7f).world[3]);
}

}  // namespace

// A matrix-node chain above the animated joint (as RiggedSimple: Z_UP, Armature, Bone): the world pass
// computes those nodes once per selected clip and keeps them; a clip that drives one of them, a restriction
// or update_world() before finish() must still give every node's and palette entry's right value.
TEST(MatrixNodes, StaticChainsFollowClipChangesAndRestrictions) {
  scene::Asset asset;
  asset.nodes.resize(5);
  const glm::mat4 m0 = columns({1, 0, 0}, {0, 0, -1}, {0, 1, 0}, {0, 0, 0});  // Z up: Rx(-90°)
  const glm::mat4 m1 = columns({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 1, 0});   // T(0,1,0)
  const glm::mat4 m2 = columns({2, 0, 0}, {0, 2, 0}, {0, 0, 2}, {0, 0, 3});   // T(0,0,3) S(2)
  for (int n = 0; n < 3; ++n) asset.nodes[n].has_matrix = true;
  asset.nodes[0].matrix = m0;
  asset.nodes[1].matrix = m1;
  asset.nodes[2].matrix = m2;
  asset.nodes[0].children = {1, 4};
  asset.nodes[1].children = {2};
  asset.nodes[2].children = {3};
  asset.nodes[3].rest.translation = {0, 1, 0};
  asset.nodes[4].mesh = 0;
  asset.nodes[4].skin = 0;
  asset.meshes.resize(1);
  asset.meshes[0].primitives.resize(1);
  scene::Skin skin;
  skin.joints = {2, 3};
  const glm::mat4 ib0 = columns({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, -3});
  const glm::mat4 ib1 = columns({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, -1, -3});
  skin.inverse_bind_matrices = {ib0, ib1};
  asset.skins.push_back(skin);
  asset.scenes.push_back({"", {0}});
  scene::Animation a0;  // the joint below the chain turns about Z
  const glm::quat q = rot_z(90);
  add_channel(a0, add_sampler(a0, {0, 2}, {0, 0, 0, 1, q.x, q.y, q.z, q.w}, 4), 3, TargetPath::Rotation);
  scene::Animation a1;  // the chain's middle node moves (a TRS node while this clip plays)
  add_channel(a1, add_sampler(a1, {0, 2}, {0, 0, 0, 0, 0, 8}, 3), 1, TargetPath::Translation);
  asset.animations = {a0, a1};
  ASSERT_EQ(scene::compute_hierarchy(asset), "");

  const auto check = [&](const anim::Pose& pose, const glm::mat4& w1, const glm::mat4& local3, float t) {
    SCOPED_TRACE(t);
    expect_mat(pose.world[0], m0);
    expect_mat(pose.world[1], m0 * w1);
    expect_mat(pose.world[2], m0 * w1 * m2);
    expect_mat(pose.world[3], m0 * w1 * m2 * local3);
    expect_mat(pose.palettes[0][0], m0 * w1 * m2 * ib0);
    expect_mat(pose.palettes[0][1], m0 * w1 * m2 * local3 * ib1);
  };
  const auto turned = [&](float t) {
    return glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0)) *
           glm::mat4_cast(glm::slerp(glm::quat(1, 0, 0, 0), q, t / 2));
  };
  const glm::mat4 rest3 = glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0));
  anim::Evaluator ev(asset);
  for (float t : {0.0f, 0.5f, 1.0f, 1.5f}) check(ev.evaluate(0, t), m1, turned(t), t);
  for (float t : {0.0f, 1.0f})
    check(ev.evaluate(1, t), glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 4 * t)), rest3, t);
  check(ev.evaluate(0, 1.0f), m1, turned(1.0f), 1.0f);  // back: the chain's matrix again
  check(ev.evaluate(-1, 0.0f), m1, rest3, 0.0f);

  // World without palettes first, then the palettes (the chain's entries too).
  anim::Evaluator halves(asset);
  halves.sample_local(0, 1.0f);
  halves.update_world();
  check(halves.finish(), m1, turned(1.0f), 1.0f);

  // Restricted to the joints after a clip change; and every value the same bits as a fresh evaluator's.
  anim::Evaluator restricted(asset);
  restricted.evaluate(1, 1.0f);
  restricted.restrict_world(anim::render_nodes(asset));
  check(restricted.evaluate(0, 0.5f), m1, turned(0.5f), 0.5f);
  anim::Evaluator fresh(asset);
  const anim::Pose& want = fresh.evaluate(0, 0.5f);
  const anim::Pose& got = ev.evaluate(0, 0.5f);
  for (int n = 0; n < 5; ++n)
    EXPECT_EQ(std::memcmp(&got.world[n], &want.world[n], sizeof(glm::mat4)), 0) << n;
  for (int j = 0; j < 2; ++j)
    EXPECT_EQ(std::memcmp(&got.palettes[0][j], &want.palettes[0][j], sizeof(glm::mat4)), 0) << j;
}

// The world pass writes palettes through pointers it keeps: a copy of an evaluator must write its own.
TEST(Evaluator, ACopyWritesItsOwnPalettes) {
  const scene::Asset asset = two_joint_rig();
  anim::Evaluator original(asset);
  const glm::mat4 at_half = original.evaluate(0, 0.5f).palettes[0][1];
  anim::Evaluator copy = original;
  const glm::mat4 at_two = copy.evaluate(0, 2.0f).palettes[0][1];
  EXPECT_NE(at_two, at_half);  // the knee turns between the two times
  EXPECT_EQ(original.pose().palettes[0][1], at_half);
  anim::Evaluator fresh(asset);
  EXPECT_EQ(at_two, fresh.evaluate(0, 2.0f).palettes[0][1]);
}

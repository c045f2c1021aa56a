// The generated 100 000-level node chain (make_cases.cpp) loads, evaluates and skins in-process with
// the right numbers: the chain's end is at y = 1 at rest, and node 1's quarter turn about +Z carries
// it to x = -1. Nothing on the way may recurse per level (a stack overflow would crash the test).
// Also the wide-morph file: nodes x morph targets past the decode budget is refused.
#include "anim/evaluator.hpp"
#include "gltf/load.hpp"
#include "skin/lbs.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using namespace glskin;

constexpr int kDepth = 100000;

TEST(RobustnessDeepChain, LoadsEvaluatesAndSkins) {
  scene::Asset asset;
  ASSERT_EQ(gltf::load(std::string(GLSKIN_ROBUSTNESS_GENERATED) + "/deep_chain.gltf", asset), "");
  ASSERT_EQ(asset.nodes.size(), size_t(kDepth) + 1);
  ASSERT_EQ(asset.node_order.size(), asset.nodes.size());
  EXPECT_EQ(asset.nodes[kDepth].parent, kDepth - 1);

  anim::Evaluator evaluator(asset);
  std::vector<glm::vec3> positions;
  // Float rounding over 100 000 products: a few 1e-3 at most.
  const float tolerance = 1e-2f;
  const glm::vec3 expected_tip[] = {{0.0f, 1.0f, 0.0f}, {-1.0f, 0.0f, 0.0f}};
  for (int i = 0; i < 2; ++i) {
    const anim::Pose& pose = evaluator.evaluate(0, float(i));
    const glm::vec3 tip(pose.world[kDepth][3]);
    EXPECT_NEAR(tip.x, expected_tip[i].x, tolerance) << "t = " << i;
    EXPECT_NEAR(tip.y, expected_tip[i].y, tolerance) << "t = " << i;
    EXPECT_NEAR(tip.z, 0.0f, tolerance) << "t = " << i;
    skin::skin_primitive(asset.meshes[0].primitives[0], pose.palettes[0], pose.morph_weights[0], positions,
                         nullptr);
    ASSERT_EQ(positions.size(), 3u);
    EXPECT_NEAR(positions[0].x, expected_tip[i].x, tolerance) << "t = " << i;
    EXPECT_NEAR(positions[0].y, expected_tip[i].y, tolerance) << "t = " << i;
  }
}

// 5000 nodes instancing a mesh with 5000 morph targets: a small file, a huge pose. Refused by the
// decode budget at the first node past it.
TEST(RobustnessWideMorph, IsRefusedBeforeThePoseIsAllocated) {
  scene::Asset asset;
  const std::string path = std::string(GLSKIN_ROBUSTNESS_GENERATED) + "/wide_morph.gltf";
  const std::string error = gltf::load(path, asset);
  EXPECT_EQ(error.rfind(path + ": /nodes/", 0), 0u) << error;
  EXPECT_NE(error.find("/mesh: decoding needs 20000 more bytes"), std::string::npos) << error;
}

}  // namespace

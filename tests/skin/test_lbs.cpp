// Linear blend skinning against vertices and normals computed by hand.
#include "skin/lbs.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <vector>

namespace {

using namespace glskin;
using skin::skin_primitive;

constexpr float kEps = 1e-5f;

void expect_vec(const glm::vec3& got, const glm::vec3& want, float eps = kEps) {
  EXPECT_NEAR(got.x, want.x, eps);
  EXPECT_NEAR(got.y, want.y, eps);
  EXPECT_NEAR(got.z, want.z, eps);
}

glm::mat4 translate(float x, float y, float z) {
  return glm::translate(glm::mat4(1.0f), {x, y, z});
}
glm::mat4 scale(float x, float y, float z) {
  return glm::scale(glm::mat4(1.0f), {x, y, z});
}
const glm::mat4 kRz90 = glm::mat4(glm::vec4(0, 1, 0, 0), glm::vec4(-1, 0, 0, 0), glm::vec4(0, 0, 1, 0),
                                  glm::vec4(0, 0, 0, 1));  // (x, y) → (−y, x)

scene::Primitive one_vertex(glm::vec3 p, glm::vec3 n, glm::u16vec4 joints, glm::vec4 weights) {
  scene::Primitive prim;
  prim.positions = {p};
  prim.normals = {n};
  prim.joints0 = {joints};
  prim.weights0 = {weights};
  return prim;
}

TEST(Lbs, TwoInfluencesBlendTheMatrices) {
  // M = 0.25 T(0,0,2) + 0.75 Rz90; M (1,0,0) = 0.25 (1,0,2) + 0.75 (0,1,0) = (0.25, 0.75, 0.5).
  const scene::Primitive prim = one_vertex({1, 0, 0}, {0, 0, 1}, {0, 1, 0, 0}, {0.25f, 0.75f, 0, 0});
  std::vector<glm::vec3> positions, normals;
  skin_primitive(prim, {translate(0, 0, 2), kRz90}, {}, positions, &normals);
  ASSERT_EQ(positions.size(), 1u);
  expect_vec(positions[0], {0.25f, 0.75f, 0.5f});
  ASSERT_EQ(normals.size(), 1u);
  expect_vec(normals[0], {0, 0, 1});
}

TEST(Lbs, NormalsUseTheInverseTranspose) {
  // M = 0.5 S(2,1,1) + 0.5 I = diag(1.5, 1, 1). Position (1,1,0) → (1.5, 1, 0). Normal (1,1,0)/√2:
  // M⁻ᵀ n ∝ (1/1.5, 1, 0) = (2, 3, 0)/√13 (M n would give (1.5, 1, 0), the wrong direction).
  const glm::vec3 n = glm::normalize(glm::vec3(1, 1, 0));
  const scene::Primitive prim = one_vertex({1, 1, 0}, n, {0, 1, 0, 0}, {0.5f, 0.5f, 0, 0});
  std::vector<glm::vec3> positions, normals;
  skin_primitive(prim, {scale(2, 1, 1), glm::mat4(1.0f)}, {}, positions, &normals);
  expect_vec(positions[0], {1.5f, 1, 0});
  expect_vec(normals[0], glm::vec3(2, 3, 0) / std::sqrt(13.0f));
}

TEST(Lbs, MirroredJointKeepsNormalsOutward) {
  // S(-1,1,1): the vertex (1,0,0) with outward normal +X lands at (-1,0,0) with outward normal -X.
  const scene::Primitive prim = one_vertex({1, 0, 0}, {1, 0, 0}, {0, 0, 0, 0}, {1, 0, 0, 0});
  std::vector<glm::vec3> positions, normals;
  skin_primitive(prim, {scale(-1, 1, 1)}, {}, positions, &normals);
  expect_vec(positions[0], {-1, 0, 0});
  expect_vec(normals[0], {-1, 0, 0});
}

TEST(Lbs, EightInfluences) {
  // palette[k] = T(0, k, 0); joints 7..0 with weights summing to 1:
  // Σ w·k = 0.1·7 + 0.2·6 + 0.05·5 + 0.15·4 + 0.1·3 + 0.1·2 + 0.2·1 + 0.1·0 = 3.45.
  scene::Primitive prim = one_vertex({1, 2, 3}, {0, 1, 0}, {7, 6, 5, 4}, {0.1f, 0.2f, 0.05f, 0.15f});
  prim.joints1 = {{3, 2, 1, 0}};
  prim.weights1 = {{0.1f, 0.1f, 0.2f, 0.1f}};
  std::vector<glm::mat4> palette;
  for (int k = 0; k < 8; ++k) palette.push_back(translate(0, static_cast<float>(k), 0));
  std::vector<glm::vec3> positions, normals;
  skin_primitive(prim, palette, {}, positions, &normals);
  expect_vec(positions[0], {1, 5.45f, 3});
  expect_vec(normals[0], {0, 1, 0});
}

TEST(Lbs, MorphTargetsBeforeSkinning) {
  // Base (1,0,0) + 0.5·(0,1,0) + 0.25·(0,0,2) = (1, 0.5, 0.5); Rz90 → (-0.5, 1, 0.5).
  // Normal (0,0,1) + 0.5·(1,0,0) = (0.5, 0, 1); Rz90 → (0, 0.5, 1) / √1.25.
  scene::Primitive prim = one_vertex({1, 0, 0}, {0, 0, 1}, {0, 0, 0, 0}, {1, 0, 0, 0});
  prim.targets.resize(2);
  prim.targets[0].positions = {{0, 1, 0}};
  prim.targets[0].normals = {{1, 0, 0}};
  prim.targets[1].positions = {{0, 0, 2}};
  std::vector<glm::vec3> positions, normals;
  skin_primitive(prim, {kRz90}, {0.5f, 0.25f}, positions, &normals);
  expect_vec(positions[0], {-0.5f, 1, 0.5f});
  expect_vec(normals[0], glm::vec3(0, 0.5f, 1) / std::sqrt(1.25f));
}

TEST(Lbs, UnskinnedPrimitiveIsMorphedButNotMoved) {
  scene::Primitive prim;
  prim.positions = {{1, 2, 3}, {4, 5, 6}};
  prim.targets.resize(1);
  prim.targets[0].positions = {{1, 0, 0}, {0, 0, -2}};
  std::vector<glm::vec3> positions, normals(5);
  skin_primitive(prim, {translate(9, 9, 9)}, {0.5f}, positions, &normals);
  ASSERT_EQ(positions.size(), 2u);
  expect_vec(positions[0], {1.5f, 2, 3});
  expect_vec(positions[1], {4, 5, 5});
  EXPECT_TRUE(normals.empty());  // the primitive has no normals
}

TEST(Lbs, JointOutsideThePaletteContributesNothing) {
  const scene::Primitive prim = one_vertex({1, 0, 0}, {0, 1, 0}, {0, 40, 0, 0}, {0.5f, 0.5f, 0, 0});
  std::vector<glm::vec3> positions;
  skin_primitive(prim, {translate(0, 2, 0)}, {}, positions, nullptr);
  expect_vec(positions[0], {0.5f, 1, 0});  // 0.5 · (1, 2, 0)
}

TEST(Lbs, ReusesCapacity) {
  scene::Primitive prim = one_vertex({1, 0, 0}, {0, 1, 0}, {0, 0, 0, 0}, {1, 0, 0, 0});
  std::vector<glm::vec3> positions, normals;
  positions.reserve(4);
  normals.reserve(4);
  const glm::vec3* p = positions.data();
  const glm::vec3* n = normals.data();
  for (int i = 0; i < 3; ++i) skin_primitive(prim, {glm::mat4(1.0f)}, {}, positions, &normals);
  EXPECT_EQ(positions.data(), p);
  EXPECT_EQ(normals.data(), n);
}

}  // namespace

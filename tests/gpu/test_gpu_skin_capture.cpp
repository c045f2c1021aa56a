// skin.vert's linear blend skinning, read back by transform feedback, against the formula computed
// here on the CPU: p' = sum_i w_i * palette[j_i] * p (4 influences), n' = inverse-transpose of the
// blended matrix times n.
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <vector>

#include "gpu/skin_capture.hpp"
#include "gpu_test_util.hpp"

namespace glskin::gpu {
namespace {

class GpuSkinCapture : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(test::gpu().error, "");
    ASSERT_NE(test::gpu().context, nullptr);
  }
  const GlApi& gl() { return test::gpu().gl; }
};

glm::mat4 blended(const std::vector<glm::mat4>& palette, glm::u16vec4 joints, glm::vec4 weights) {
  glm::mat4 m(0.0f);
  for (int i = 0; i < 4; ++i) m += weights[i] * palette[joints[i]];
  return m;
}

void expect_close(const glm::vec3& got, const glm::vec3& want, size_t vertex) {
  // float32 arithmetic on values of magnitude ~10: a few ulps.
  const float tolerance = 1e-5f * std::max(1.0f, glm::length(want));
  EXPECT_LE(glm::length(got - want), tolerance)
      << "vertex " << vertex << ": got (" << got.x << ", " << got.y << ", " << got.z << "), want (" << want.x
      << ", " << want.y << ", " << want.z << ")";
}

// Five different joints: rotations about several axes, translations, a non-uniform scale.
std::vector<glm::mat4> palette() {
  const glm::mat4 i(1.0f);
  return {
      glm::translate(i, glm::vec3(1, 2, 3)),
      glm::rotate(i, 0.7f, glm::normalize(glm::vec3(1, 1, 0))),
      glm::scale(glm::rotate(glm::translate(i, glm::vec3(-2, 0.5f, 1)), 1.9f, glm::vec3(0, 0, 1)),
                 glm::vec3(1.5f, 0.5f, 2.0f)),
      glm::rotate(glm::translate(i, glm::vec3(0, -3, 0)), -2.4f, glm::vec3(0, 1, 0)),
      glm::scale(i, glm::vec3(2.0f)),
  };
}

scene::Primitive four_influence_primitive() {
  scene::Primitive p;
  for (int v = 0; v < 12; ++v) {
    const float t = static_cast<float>(v);
    p.positions.emplace_back(std::sin(t) * 2.0f, t * 0.25f - 1.0f, std::cos(1.3f * t));
    p.normals.push_back(glm::normalize(glm::vec3(std::cos(t), 0.5f, std::sin(2.0f * t))));
    p.joints0.emplace_back(v % 5, (v + 1) % 5, (v + 3) % 5, (v + 2) % 5);
    // Four non-zero weights summing to 1, different for every vertex.
    glm::vec4 w(1.0f + t, 2.0f + std::fmod(3.0f * t, 5.0f), 0.5f + std::fmod(t, 3.0f), 1.5f);
    p.weights0.push_back(w / (w.x + w.y + w.z + w.w));
  }
  return p;
}

TEST_F(GpuSkinCapture, FourInfluencesMatchTheCpuFormula) {
  const scene::Primitive p = four_influence_primitive();
  const std::vector<glm::mat4> joints = palette();
  std::vector<glm::vec3> positions, normals;
  ASSERT_EQ(capture_skinned_positions(gl(), p, joints, positions, &normals), "");
  ASSERT_EQ(positions.size(), p.positions.size());
  ASSERT_EQ(normals.size(), p.positions.size());
  for (size_t v = 0; v < p.positions.size(); ++v) {
    const glm::mat4 m = blended(joints, p.joints0[v], p.weights0[v]);
    expect_close(positions[v], glm::vec3(m * glm::vec4(p.positions[v], 1.0f)), v);
    const glm::vec3 n = glm::transpose(glm::inverse(glm::mat3(m))) * p.normals[v];
    expect_close(normals[v], n, v);
    // Really a blend: the result differs from every single joint's transform.
    for (int i = 0; i < 4; ++i) {
      const glm::vec3 single(joints[p.joints0[v][i]] * glm::vec4(p.positions[v], 1.0f));
      EXPECT_GT(glm::length(positions[v] - single), 1e-3f) << v << " joint slot " << i;
    }
  }
}

TEST_F(GpuSkinCapture, IndicesAreIgnoredAndEveryVertexIsCapturedInOrder) {
  scene::Primitive p = four_influence_primitive();
  p.indices = {0, 0, 0};
  const std::vector<glm::mat4> joints = palette();
  std::vector<glm::vec3> positions;
  ASSERT_EQ(capture_skinned_positions(gl(), p, joints, positions), "");
  ASSERT_EQ(positions.size(), p.positions.size());
  expect_close(positions[7],
               glm::vec3(blended(joints, p.joints0[7], p.weights0[7]) * glm::vec4(p.positions[7], 1)), 7);
}

TEST_F(GpuSkinCapture, PaletteBeyondAUniformBlockReachesJoint1500) {
  // 2000 joints = 128 000 bytes: 8x a uniform block's guaranteed 16 KB.
  std::vector<glm::mat4> joints(2000, glm::mat4(1.0f));
  joints[1500] = glm::translate(glm::mat4(1.0f), glm::vec3(10, 20, 30));
  joints[1999] = glm::scale(glm::mat4(1.0f), glm::vec3(3.0f));
  scene::Primitive p;
  p.positions = {{1, 1, 1}, {1, 2, 3}};
  p.joints0 = {{1500, 0, 0, 0}, {1999, 1500, 0, 0}};
  p.weights0 = {{1, 0, 0, 0}, {0.5f, 0.5f, 0, 0}};
  std::vector<glm::vec3> positions;
  ASSERT_EQ(capture_skinned_positions(gl(), p, joints, positions), "");
  ASSERT_EQ(positions.size(), 2u);
  expect_close(positions[0], {11, 21, 31}, 0);
  // 0.5 * (3, 6, 9) + 0.5 * (11, 22, 33)
  expect_close(positions[1], {7, 14, 21}, 1);
}

TEST_F(GpuSkinCapture, UnskinnedPrimitiveUsesTheModelMatrix) {
  scene::Primitive p;
  p.positions = {{1, 0, 0}, {0, 1, 0}};
  p.normals = {{1, 0, 0}, {0, 1, 0}};
  const glm::mat4 model = glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 5)), glm::vec3(2, 4, 1));
  std::vector<glm::vec3> positions, normals;
  ASSERT_EQ(capture_skinned_positions(gl(), p, {}, positions, &normals, model), "");
  ASSERT_EQ(positions.size(), 2u);
  expect_close(positions[0], {2, 0, 5}, 0);
  expect_close(positions[1], {0, 4, 5}, 1);
  // inverse transpose of diag(2, 4, 1): normals scale by 1/2 and 1/4.
  expect_close(normals[0], {0.5f, 0, 0}, 0);
  expect_close(normals[1], {0, 0.25f, 0}, 1);
}

TEST_F(GpuSkinCapture, JointsOneAddFourMoreInfluences) {
  scene::Primitive p = four_influence_primitive();
  const std::vector<glm::mat4> joints = palette();
  for (size_t v = 0; v < p.positions.size(); ++v) {
    // Halve the first set and give the other half to JOINTS_1 (reversed joint order).
    p.weights0[v] *= 0.5f;
    p.joints1.emplace_back(p.joints0[v].w, p.joints0[v].z, (v + 4) % 5, p.joints0[v].x);
    p.weights1.emplace_back(0.1f, 0.2f, 0.15f, 0.05f);
  }
  std::vector<glm::vec3> positions;
  ASSERT_EQ(capture_skinned_positions(gl(), p, joints, positions), "");
  ASSERT_EQ(positions.size(), p.positions.size());
  for (size_t v = 0; v < p.positions.size(); ++v) {
    const glm::mat4 m =
        blended(joints, p.joints0[v], p.weights0[v]) + blended(joints, p.joints1[v], p.weights1[v]);
    expect_close(positions[v], glm::vec3(m * glm::vec4(p.positions[v], 1.0f)), v);
  }
}

TEST_F(GpuSkinCapture, MorphTargetsApplyBeforeSkinning) {
  scene::Primitive p = four_influence_primitive();
  p.targets.resize(2);
  for (size_t v = 0; v < p.positions.size(); ++v) {
    const float t = static_cast<float>(v);
    p.targets[0].positions.emplace_back(0.5f, -0.25f * t, 1.0f);
    p.targets[0].normals.emplace_back(0.0f, 0.3f, 0.0f);
    p.targets[1].positions.emplace_back(std::cos(t), 0.0f, -2.0f);
  }
  const std::vector<float> weights = {0.3f, -0.5f};
  const std::vector<glm::mat4> joints = palette();
  std::vector<glm::vec3> positions, normals;
  ASSERT_EQ(capture_skinned_positions(gl(), p, joints, positions, &normals, glm::mat4(1.0f), weights), "");
  ASSERT_EQ(positions.size(), p.positions.size());
  for (size_t v = 0; v < p.positions.size(); ++v) {
    const glm::vec3 morphed =
        p.positions[v] + weights[0] * p.targets[0].positions[v] + weights[1] * p.targets[1].positions[v];
    const glm::vec3 morphed_normal = p.normals[v] + weights[0] * p.targets[0].normals[v];
    const glm::mat4 m = blended(joints, p.joints0[v], p.weights0[v]);
    expect_close(positions[v], glm::vec3(m * glm::vec4(morphed, 1.0f)), v);
    expect_close(normals[v], glm::transpose(glm::inverse(glm::mat3(m))) * morphed_normal, v);
  }
  // Without weights the targets are not applied.
  ASSERT_EQ(capture_skinned_positions(gl(), p, joints, positions), "");
  expect_close(positions[3],
               glm::vec3(blended(joints, p.joints0[3], p.weights0[3]) * glm::vec4(p.positions[3], 1)), 3);
}

TEST_F(GpuSkinCapture, BeyondThirtyTwoTargetsTheActiveOnesAreApplied) {
  // 40 targets, only 33 and 39 weighted: both lie past the shader's 32 slots and must still apply,
  // as the CPU reference applies them.
  scene::Primitive p = four_influence_primitive();
  p.targets.resize(40);
  for (size_t t = 0; t < p.targets.size(); ++t)
    for (size_t v = 0; v < p.positions.size(); ++v)
      p.targets[t].positions.emplace_back(0.01f * static_cast<float>(t), 0.1f * static_cast<float>(v), -1.0f);
  std::vector<float> weights(40, 0.0f);
  weights[33] = 0.5f;
  weights[39] = -0.25f;
  const std::vector<glm::mat4> joints = palette();
  std::vector<glm::vec3> positions;
  ASSERT_EQ(capture_skinned_positions(gl(), p, joints, positions, nullptr, glm::mat4(1.0f), weights), "");
  ASSERT_EQ(positions.size(), p.positions.size());
  for (size_t v = 0; v < p.positions.size(); ++v) {
    const glm::vec3 morphed =
        p.positions[v] + weights[33] * p.targets[33].positions[v] + weights[39] * p.targets[39].positions[v];
    expect_close(positions[v],
                 glm::vec3(blended(joints, p.joints0[v], p.weights0[v]) * glm::vec4(morphed, 1.0f)), v);
  }
}

TEST_F(GpuSkinCapture, MismatchedAttributesAreAnError) {
  scene::Primitive p = four_influence_primitive();
  p.weights0.pop_back();
  std::vector<glm::vec3> positions;
  const std::string error = capture_skinned_positions(gl(), p, palette(), positions);
  EXPECT_NE(error.find("WEIGHTS_0 has 11"), std::string::npos) << error;
  EXPECT_TRUE(positions.empty());
}

}  // namespace
}  // namespace glskin::gpu

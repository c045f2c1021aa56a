// skin.vert's TANGENT path (xyz + handedness w), read back by transform feedback, against the CPU
// reference skin::skin_tangents / skin_tangents_dqs: LBS and DQS, 4 and 8 influences, TANGENT morph
// targets, and a mirroring joint whose blend flips the handedness of some vertices and not others.
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <vector>

#include "gpu/skin_capture.hpp"
#include "gpu_test_util.hpp"
#include "skin/tangents.hpp"

namespace glskin::gpu {
namespace {

class GpuTangentCapture : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(test::gpu().error, "");
    ASSERT_NE(test::gpu().context, nullptr);
  }
  const GlApi& gl() { return test::gpu().gl; }
};

constexpr int kVertices = 24;

// Positions, normals and TANGENT (w alternating +1 / -1, as mirrored UV islands have) on 4 influences.
scene::Primitive tangent_primitive(bool eight_influences) {
  scene::Primitive p;
  for (int v = 0; v < kVertices; ++v) {
    const float t = static_cast<float>(v);
    p.positions.emplace_back(std::sin(t) * 2.0f, t * 0.25f - 1.0f, std::cos(1.3f * t));
    const glm::vec3 n = glm::normalize(glm::vec3(std::cos(t), 0.5f, std::sin(2.0f * t)));
    p.normals.push_back(n);
    // Any unit direction perpendicular to n.
    const glm::vec3 tangent = glm::normalize(glm::cross(n, glm::vec3(std::sin(3.0f * t), 1.0f, 0.3f)));
    p.tangents.emplace_back(tangent, v % 2 == 0 ? 1.0f : -1.0f);
    p.joints0.emplace_back(v % 5, (v + 1) % 5, (v + 3) % 5, (v + 2) % 5);
    glm::vec4 w(1.0f + t, 2.0f + std::fmod(3.0f * t, 5.0f), v % 3 == 0 ? 0.0f : 0.5f, 1.5f);
    w /= w.x + w.y + w.z + w.w;
    if (eight_influences) {
      p.weights0.push_back(0.6f * w);
      p.joints1.emplace_back((v + 4) % 5, (v + 2) % 5, v % 5, (v + 1) % 5);
      p.weights1.emplace_back(0.1f, 0.15f, 0.05f, 0.1f);  // the other 0.4
    } else {
      p.weights0.push_back(w);
    }
  }
  return p;
}

// Two TANGENT targets (xyz displacements; the handedness is not morphed, glTF 2.0 3.7.2.2).
void add_tangent_targets(scene::Primitive& p) {
  p.targets.resize(2);
  for (int v = 0; v < kVertices; ++v) {
    const float t = static_cast<float>(v);
    p.targets[0].positions.emplace_back(0.1f, 0.0f, 0.0f);
    p.targets[0].tangents.emplace_back(0.4f * std::cos(t), 0.3f, -0.2f);
    p.targets[1].positions.emplace_back(0.0f, 0.0f, 0.0f);
    p.targets[1].tangents.emplace_back(0.0f, -0.5f * std::sin(2.0f * t), 0.6f);
  }
}

// Rigid joints (rotations and translations): DQS has no per-vertex LBS fallback here.
std::vector<glm::mat4> rigid_palette() {
  const glm::mat4 i(1.0f);
  return {glm::translate(i, glm::vec3(1, 2, 3)), glm::rotate(i, 2.7f, glm::normalize(glm::vec3(1, 1, 0))),
          glm::rotate(glm::translate(i, glm::vec3(-2, 0.5f, 1)), -2.9f, glm::vec3(0, 0, 1)),
          glm::rotate(glm::translate(i, glm::vec3(0, -3, 0)), -2.4f, glm::vec3(0, 1, 0)),
          glm::rotate(i, 1.1f, glm::vec3(0, 0.6f, 0.8f))};
}

// Joint 4 mirrors (scale -3 on X): a blend's determinant is negative where joint 4 dominates, so
// LBS flips w on some vertices only.
std::vector<glm::mat4> mirroring_palette() {
  std::vector<glm::mat4> palette = rigid_palette();
  palette[4] = glm::scale(glm::mat4(1.0f), glm::vec3(-3.0f, 1.0f, 1.0f));
  return palette;
}

struct Comparison {
  float worst_direction = 0.0f;  // |gpu xyz / |gpu xyz| - cpu xyz|, over the vertices
  int handedness_mismatches = 0;
  int flipped = 0;  // vertices whose skinned w differs from the input w (on the CPU)
};

Comparison compare(const GlApi& gl, const scene::Primitive& p, const std::vector<glm::mat4>& palette,
                   const std::vector<float>& morph_weights, Skinning method) {
  std::vector<glm::vec4> cpu;
  if (method == Skinning::Dqs)
    skin::skin_tangents_dqs(p, palette, morph_weights, cpu);
  else
    skin::skin_tangents(p, palette, morph_weights, cpu);
  std::vector<glm::vec3> positions;
  std::vector<glm::vec4> gpu;
  Comparison c;
  const std::string error = capture_skinned_positions(gl, p, palette, positions, nullptr, glm::mat4(1.0f),
                                                      morph_weights, method, &gpu);
  EXPECT_EQ(error, "");
  EXPECT_EQ(gpu.size(), p.positions.size());
  EXPECT_EQ(cpu.size(), p.positions.size());
  if (!error.empty() || gpu.size() != cpu.size()) {
    c.worst_direction = 1e9f;
    return c;
  }
  for (size_t v = 0; v < cpu.size(); ++v) {
    // The shader leaves tangents unnormalized (the fragment shader normalizes): compare directions.
    const glm::vec3 g(gpu[v]);
    const float len = glm::length(g);
    c.worst_direction =
        std::max(c.worst_direction, len > 0.0f ? glm::length(g / len - glm::vec3(cpu[v])) : 1e9f);
    if (gpu[v].w != cpu[v].w) ++c.handedness_mismatches;
    if (cpu[v].w != p.tangents[v].w) ++c.flipped;
  }
  return c;
}

// float32 on both sides on values ~5 (plus, for DQS, the matrix → quaternion round trip), as the
// position/normal comparisons of test_gpu_dqs.
constexpr float kDirectionTolerance = 2e-4f;

TEST_F(GpuTangentCapture, LinearBlendFourInfluences) {
  const Comparison c = compare(gl(), tangent_primitive(false), rigid_palette(), {}, Skinning::Lbs);
  EXPECT_LT(c.worst_direction, kDirectionTolerance);
  EXPECT_EQ(c.handedness_mismatches, 0);
  // Blending rotations 2.7 rad apart folds a few vertices' matrices inside out (det < 0): LBS's
  // collapse flips w there too, on the GPU as on the CPU.
  EXPECT_GT(c.flipped, 0);
}

TEST_F(GpuTangentCapture, LinearBlendEightInfluences) {
  const Comparison c = compare(gl(), tangent_primitive(true), rigid_palette(), {}, Skinning::Lbs);
  EXPECT_LT(c.worst_direction, kDirectionTolerance);
  EXPECT_EQ(c.handedness_mismatches, 0);
}

TEST_F(GpuTangentCapture, MirroringBlendFlipsTheHandednessWhereTheCpuDoes) {
  for (bool eight : {false, true}) {
    const Comparison c = compare(gl(), tangent_primitive(eight), mirroring_palette(), {}, Skinning::Lbs);
    EXPECT_LT(c.worst_direction, kDirectionTolerance) << "eight " << eight;
    EXPECT_EQ(c.handedness_mismatches, 0) << "eight " << eight;
    // Some vertices flipped and some not: the sign is per vertex, not a constant.
    EXPECT_GT(c.flipped, 0) << "eight " << eight;
    EXPECT_LT(c.flipped, kVertices) << "eight " << eight;
  }
}

TEST_F(GpuTangentCapture, DualQuaternionFourAndEightInfluences) {
  for (bool eight : {false, true}) {
    const Comparison c = compare(gl(), tangent_primitive(eight), rigid_palette(), {}, Skinning::Dqs);
    EXPECT_LT(c.worst_direction, kDirectionTolerance) << "eight " << eight;
    EXPECT_EQ(c.handedness_mismatches, 0) << "eight " << eight;
  }
}

TEST_F(GpuTangentCapture, TangentMorphTargetsApplyBeforeSkinning) {
  const std::vector<float> weights = {0.7f, -0.4f};
  for (Skinning method : {Skinning::Lbs, Skinning::Dqs})
    for (bool eight : {false, true}) {
      scene::Primitive p = tangent_primitive(eight);
      add_tangent_targets(p);
      const Comparison c = compare(gl(), p, rigid_palette(), weights, method);
      EXPECT_LT(c.worst_direction, kDirectionTolerance)
          << "dqs " << (method == Skinning::Dqs) << " eight " << eight;
      EXPECT_EQ(c.handedness_mismatches, 0);
      // The targets really move the tangents: without the weights the result is different.
      const Comparison unmorphed = compare(gl(), p, rigid_palette(), {}, method);
      std::vector<glm::vec4> with, without;
      skin::skin_tangents(p, rigid_palette(), weights, with);
      skin::skin_tangents(p, rigid_palette(), {}, without);
      float moved = 0.0f;
      for (size_t v = 0; v < with.size(); ++v) moved = std::max(moved, glm::length(with[v] - without[v]));
      EXPECT_GT(moved, 0.1f);
      EXPECT_LT(unmorphed.worst_direction, kDirectionTolerance);
    }
}

TEST_F(GpuTangentCapture, NoTangentGivesTheShaderDefault) {
  scene::Primitive p = tangent_primitive(false);
  p.tangents.clear();
  std::vector<glm::vec3> positions;
  std::vector<glm::vec4> tangents;
  // Translations only (det 1 everywhere): the default's w comes through unflipped.
  std::vector<glm::mat4> palette;
  for (int j = 0; j < 5; ++j) palette.push_back(glm::translate(glm::mat4(1.0f), glm::vec3(j, -j, 2.0f * j)));
  ASSERT_EQ(capture_skinned_positions(gl(), p, palette, positions, nullptr, glm::mat4(1.0f), {},
                                      Skinning::Lbs, &tangents),
            "");
  ASSERT_EQ(tangents.size(), p.positions.size());
  for (const glm::vec4& t : tangents) {
    EXPECT_EQ(glm::vec3(t), glm::vec3(0.0f));
    EXPECT_EQ(t.w, 1.0f);
  }
}

}  // namespace
}  // namespace glskin::gpu

// Every file under cases/ (malformed inputs and fuzzer findings) loads to its expected outcome: the
// expected one-line error (file, JSON pointer, reason), or success, after which evaluating every
// clip and skinning every primitive gives finite numbers. Never a crash: the ASan build runs this too.
#include "anim/evaluator.hpp"
#include "gltf/load.hpp"
#include "skin/lbs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <ostream>
#include <set>
#include <string>
#include <vector>

namespace {

using namespace glskin;

const std::string kCases = GLSKIN_ROBUSTNESS_CASES;

struct Case {
  const char* file;
  const char* error;    // a text the error must contain; nullptr: the file must load
  const char* warning;  // on success, a text one warning must contain (nullptr: none required)
};

// One entry per file in cases/; the test below fails when a file has no entry, so a new fuzzer
// finding cannot be dropped in without saying what it must give.
const Case kTable[] = {
    {"valid_skinned_triangle.gltf", nullptr, nullptr},
    // Non-unit rotations: zero becomes the identity, others are normalized, each with a warning.
    {"zero_rotation_node.gltf", nullptr, "/nodes/1/rotation: rotation [0, 0, 0, 0]"},
    {"long_rotation_node.gltf", nullptr, "/nodes/1/rotation: rotation of length 2"},
    {"zero_rotation_keys.gltf", nullptr, "/animations/0/samplers/0/output: 2 rotation keys"},
    {"long_rotation_keys.gltf", nullptr, "/animations/0/samplers/0/output: 2 rotation keys"},
    {"weights_without_joints.gltf", "/meshes/0/primitives/0/attributes/WEIGHTS_0: WEIGHTS_0 without JOINTS_0",
     nullptr},
    {"one_vertex_unnormalized.gltf", nullptr, ": 1 vertex had weights not summing to 1"},
    {"nan_inverse_bind_matrix.gltf", "/skins/0/inverseBindMatrices: matrix 0 is not finite", nullptr},
    {"inf_inverse_bind_matrix.gltf", "/skins/0/inverseBindMatrices: matrix 0 is not finite", nullptr},
    {"count_2pow31.gltf", "/accessors/0/count: value 2147483648 is out of range", nullptr},
    {"count_2pow31_minus_1.gltf", "/accessors/0: 2147483647 elements of 12 bytes", nullptr},
    // Zeros claimed without bytes (no bufferView): bounded by the decode budget, not allocated.
    {"unbacked_positions_2pow24.gltf", "/accessors/0: decoding needs", nullptr},
    {"unbacked_inverse_binds_2pow24.gltf", "/accessors/5: decoding needs", nullptr},
    {"reused_unbacked_positions.gltf", "/accessors/0: decoding needs", nullptr},
    // Loads (10^6 unbacked vertices are within the budget); `pose` refuses its 2·10^8 instanced vertices.
    {"instanced_mesh_200_nodes.gltf", nullptr, "1000000 vertices had all-zero weights"},
    {"glb_3_bytes.glb", "truncated GLB header (3 of 20 bytes)", nullptr},
    {"glb_magic_only.glb", "truncated GLB header (4 of 20 bytes)", nullptr},
    {"empty.glb", "truncated GLB header (0 of 20 bytes)", nullptr},
};

// gtest prints a parameter with this (not as raw bytes) when a case fails.
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.file;
}

bool finite(const glm::mat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

// Rest pose and every clip at a few times: world matrices, palettes and skinned positions are finite.
void expect_finite_evaluation(const scene::Asset& asset, const std::string& file) {
  anim::Evaluator evaluator(asset);
  std::vector<glm::vec3> positions, normals;
  for (int a = -1; a < int(asset.animations.size()); ++a) {
    const float end = a >= 0 ? asset.animations[size_t(a)].duration : 0.0f;
    for (float t : {0.0f, 0.25f * end, 0.5f * end, end, end + 1.0f}) {
      const anim::Pose& pose = evaluator.evaluate(a, t);
      for (size_t n = 0; n < pose.world.size(); ++n)
        ASSERT_TRUE(finite(pose.world[n])) << file << ": node " << n << " world, clip " << a << " t " << t;
      for (size_t n = 0; n < asset.nodes.size(); ++n) {
        const scene::Node& node = asset.nodes[n];
        if (node.mesh < 0) continue;
        static const std::vector<glm::mat4> kNone;
        const auto& palette = node.skin >= 0 ? pose.palettes[size_t(node.skin)] : kNone;
        for (const scene::Primitive& prim : asset.meshes[size_t(node.mesh)].primitives) {
          skin::skin_primitive(prim, palette, pose.morph_weights[n], positions, &normals);
          for (const glm::vec3& p : positions)
            ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
                << file << ": skinned position, clip " << a << " t " << t;
        }
      }
    }
  }
}

TEST(RobustnessCases, EveryFileHasAnEntry) {
  std::set<std::string> listed;
  for (const Case& c : kTable) listed.insert(c.file);
  size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kCases)) {
    ++files;
    EXPECT_TRUE(listed.count(entry.path().filename().string()))
        << entry.path().filename() << " has no entry in kTable";
  }
  EXPECT_EQ(files, listed.size()) << "kTable lists files that are not in " << kCases;
}

class RobustnessCase : public testing::TestWithParam<Case> {};

TEST_P(RobustnessCase, GivesTheExpectedOutcome) {
  const Case& c = GetParam();
  const std::string path = kCases + "/" + c.file;
  scene::Asset asset;
  const std::string error = gltf::load(path, asset);
  if (c.error) {
    ASSERT_FALSE(error.empty()) << c.file << " loaded, expected an error containing: " << c.error;
    EXPECT_EQ(error.rfind(path + ": ", 0), 0u) << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
    EXPECT_NE(error.find(c.error), std::string::npos) << "got: " << error << "\nexpected: " << c.error;
    return;
  }
  ASSERT_EQ(error, "");
  if (c.warning) {
    bool found = false;
    for (const std::string& w : asset.warnings) found = found || w.find(c.warning) != std::string::npos;
    std::string all;
    for (const std::string& w : asset.warnings) all += "\n  " + w;
    EXPECT_TRUE(found) << "no warning contains: " << c.warning << "; warnings:" << all;
  }
  expect_finite_evaluation(asset, c.file);
}

INSTANTIATE_TEST_SUITE_P(Cases, RobustnessCase, testing::ValuesIn(kTable),
                         [](const testing::TestParamInfo<Case>& info) {
                           std::string name = info.param.file;
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

// Non-unit rotations come out of the loader as unit quaternions (identity for zero), so nothing
// downstream normalizes a zero vector.
TEST(RobustnessRotations, AreUnitAfterLoading) {
  for (const char* file : {"zero_rotation_node.gltf", "long_rotation_node.gltf"}) {
    scene::Asset asset;
    ASSERT_EQ(gltf::load(kCases + "/" + file, asset), "");
    const glm::quat q = asset.nodes[1].rest.rotation;
    EXPECT_NEAR(glm::length(q), 1.0f, 1e-6f) << file;
    EXPECT_NEAR(q.w, 1.0f, 1e-6f) << file;  // [0,0,0,0] → identity; [0,0,0,2] → identity too
  }
  for (const char* file : {"zero_rotation_keys.gltf", "long_rotation_keys.gltf"}) {
    scene::Asset asset;
    ASSERT_EQ(gltf::load(kCases + "/" + file, asset), "");
    const std::vector<float>& v = asset.animations[0].samplers[0].values;
    ASSERT_EQ(v.size(), 8u);
    for (int k = 0; k < 2; ++k)
      EXPECT_NEAR(v[4 * k] * v[4 * k] + v[4 * k + 1] * v[4 * k + 1] + v[4 * k + 2] * v[4 * k + 2] +
                      v[4 * k + 3] * v[4 * k + 3],
                  1.0f, 1e-5f)
          << file << " key " << k;
  }
}

// The evaluator itself never makes NaN from a zero quaternion, whatever a caller puts in the pose.
TEST(RobustnessRotations, EvaluatorSurvivesAZeroQuaternion) {
  scene::Asset asset;
  ASSERT_EQ(gltf::load(kCases + "/valid_skinned_triangle.gltf", asset), "");
  anim::Evaluator evaluator(asset);
  evaluator.sample_local(-1, 0.0f);
  evaluator.mutable_pose().local[1].rotation = glm::quat(0.0f, 0.0f, 0.0f, 0.0f);
  const anim::Pose& pose = evaluator.finish();
  EXPECT_TRUE(finite(pose.world[1]));
  EXPECT_TRUE(finite(pose.palettes[0][0]));
}

}  // namespace

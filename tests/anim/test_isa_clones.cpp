// The evaluator's and CPU skinning's passes are built for AVX and for baseline x86-64 (anim/hot.hpp); the two
// must give the same bits. Each test runs the same work with the AVX builds and with the baseline forced
// (hot::force_baseline) on the bundled assets, and compares every float bit for bit.
#include "anim/evaluator.hpp"
#include "anim/hot.hpp"
#include "gltf/load.hpp"
#include "skin/dqs.hpp"
#include "skin/lbs.hpp"
#include "skin/lbs_grouped.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace glskin {
namespace {

// Restores the CPU's choice when a test ends, failed or not.
struct BaselineScope {
  explicit BaselineScope(bool on) { hot::force_baseline(on); }
  ~BaselineScope() { hot::force_baseline(false); }
};

scene::Asset load_asset(const std::string& name) {
  scene::Asset asset;
  const std::string error = gltf::load(std::string(GLSKIN_ASSETS_DIR) + "/" + name, asset);
  EXPECT_EQ(error, "") << name;
  return asset;
}

// Appends the floats of a pose's world matrices, palettes, local TRS and morph weights.
void append_pose(const anim::Pose& pose, std::vector<float>& out) {
  for (const glm::mat4& m : pose.world) out.insert(out.end(), &m[0][0], &m[0][0] + 16);
  for (const auto& skin : pose.palettes)
    for (const glm::mat4& m : skin) out.insert(out.end(), &m[0][0], &m[0][0] + 16);
  for (const scene::Transform& t : pose.local) {
    out.insert(out.end(), &t.translation.x, &t.translation.x + 3);
    out.insert(out.end(), &t.rotation.x, &t.rotation.x + 4);
    out.insert(out.end(), &t.scale.x, &t.scale.x + 3);
  }
  for (const auto& w : pose.morph_weights) out.insert(out.end(), w.begin(), w.end());
}

// The times of one run: 60 Hz forward over the clip and a little past both ends, then random seeks.
std::vector<float> run_times(const scene::Animation& clip) {
  std::vector<float> times;
  for (float t = -0.05f; t <= clip.duration + 0.05f; t += 1.0f / 60.0f) times.push_back(t);
  std::mt19937 rng(14);
  std::uniform_real_distribution<float> seek(-0.1f, clip.duration + 0.1f);
  for (int i = 0; i < 200; ++i) times.push_back(seek(rng));
  return times;
}

enum class Finish { kEvaluate, kWorldThenPalettes, kRestricted };

// Every clip of `asset` over run_times, finished as `how`, its poses back to back.
std::vector<float> evaluate_all(const scene::Asset& asset, Finish how) {
  anim::Evaluator ev(asset);
  if (how == Finish::kRestricted) ev.restrict_world(anim::render_nodes(asset));
  std::vector<float> out;
  for (size_t a = 0; a < asset.animations.size(); ++a) {
    for (float t : run_times(asset.animations[a])) {
      if (how == Finish::kWorldThenPalettes) {
        ev.sample_local(static_cast<int>(a), t);
        ev.update_world();
        ev.update_palettes();
      } else {
        ev.evaluate(static_cast<int>(a), t);
      }
      append_pose(ev.pose(), out);
    }
  }
  return out;
}

// Bit-for-bit equality, reporting the first float that differs.
void expect_same_bits(const std::vector<float>& avx, const std::vector<float>& baseline) {
  ASSERT_EQ(avx.size(), baseline.size());
  for (size_t i = 0; i < avx.size(); ++i) {
    if (std::memcmp(&avx[i], &baseline[i], sizeof(float)) != 0) {
      ADD_FAILURE() << "float " << i << " of " << avx.size() << ": AVX " << avx[i] << ", baseline "
                    << baseline[i];
      return;
    }
  }
}

class IsaClones : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    if (!hot::avx_available()) GTEST_SKIP() << "no AVX builds here (not GCC x86-64) or no AVX on this CPU";
  }
};

TEST_P(IsaClones, EvaluatorGivesTheSameBits) {
  const scene::Asset asset = load_asset(GetParam());
  ASSERT_FALSE(asset.animations.empty());
  for (Finish how : {Finish::kEvaluate, Finish::kWorldThenPalettes, Finish::kRestricted}) {
    std::vector<float> avx, baseline;
    {
      BaselineScope scope(false);
      ASSERT_TRUE(hot::use_avx());
      avx = evaluate_all(asset, how);
    }
    {
      BaselineScope scope(true);
      ASSERT_FALSE(hot::use_avx());
      baseline = evaluate_all(asset, how);
    }
    ASSERT_GT(avx.size(), 1000u);
    SCOPED_TRACE(static_cast<int>(how));
    expect_same_bits(avx, baseline);
  }
}

// Positions and normals of every skinned primitive by LBS, grouped LBS and DQS, at frames of every clip.
std::vector<float> skin_all(const scene::Asset& asset) {
  anim::Evaluator ev(asset);
  std::vector<float> out;
  std::vector<glm::vec3> positions, normals;
  const auto append = [&] {
    for (const glm::vec3& p : positions) out.insert(out.end(), &p.x, &p.x + 3);
    for (const glm::vec3& n : normals) out.insert(out.end(), &n.x, &n.x + 3);
  };
  for (size_t a = 0; a < asset.animations.size(); ++a) {
    for (float t : {0.0f, 0.37f * asset.animations[a].duration, asset.animations[a].duration}) {
      const anim::Pose& pose = ev.evaluate(static_cast<int>(a), t);
      for (size_t n = 0; n < asset.nodes.size(); ++n) {
        const scene::Node& node = asset.nodes[n];
        if (node.mesh < 0 || node.skin < 0) continue;
        const std::vector<glm::mat4>& palette = pose.palettes[node.skin];
        for (const scene::Primitive& prim : asset.meshes[node.mesh].primitives) {
          skin::skin_primitive(prim, palette, pose.morph_weights[n], positions, &normals);
          append();
          skin::skin_primitive(prim, palette, pose.morph_weights[n], positions, nullptr);
          append();
          skin::skin_primitive_dqs(prim, palette, pose.morph_weights[n], positions, &normals);
          append();
          const skin::LbsGroups groups = skin::group_influences(prim, palette.size());
          skin::skin_primitive_grouped(prim, groups, palette, pose.morph_weights[n], positions, &normals);
          append();
        }
      }
    }
  }
  return out;
}

TEST_P(IsaClones, SkinningGivesTheSameBits) {
  const scene::Asset asset = load_asset(GetParam());
  std::vector<float> avx, baseline;
  {
    BaselineScope scope(false);
    avx = skin_all(asset);
  }
  {
    BaselineScope scope(true);
    baseline = skin_all(asset);
  }
  ASSERT_GT(avx.size(), 1000u);
  expect_same_bits(avx, baseline);
}

INSTANTIATE_TEST_SUITE_P(BundledAssets, IsaClones, ::testing::Values("humanoid.gltf", "tentacle.gltf"),
                         [](const auto& info) {
                           return std::string(info.param).substr(0, std::string(info.param).find('.'));
                         });

}  // namespace
}  // namespace glskin

// IK on a real glTF skeleton (label `samples`): RiggedFigure's arm and leg, with the file's own rest
// rotations, bone vectors and (near-unit) scales, posed by the evaluator.
#include "ik_test_util.hpp"

#include "anim/evaluator.hpp"
#include "gltf/load.hpp"
#include "scene/hierarchy.hpp"

#include <algorithm>

namespace {

using namespace ik_test;

class RiggedFigure : public ::testing::Test {
 protected:
  void SetUp() override {
    gltf::LoadOptions options;
    options.load_images = false;
    ASSERT_EQ(gltf::load(std::string(GLSKIN_SAMPLES_DIR) + "/RiggedFigure/RiggedFigure.gltf", asset, options),
              "");
    ASSERT_EQ(scene::compute_hierarchy(asset), "");
  }

  // The chain as the tests' TestChain, from the evaluator's pose at time `time` of clip 0.
  TestChain posed(const Chain& chain, float time) {
    anim::Evaluator evaluator(asset);
    const anim::Pose& pose = evaluator.evaluate(0, time);
    TestChain c;
    c.chain = chain;
    c.local = pose.local;
    c.parent = chain.root_parent >= 0 ? pose.world[chain.root_parent] : glm::mat4(1.0f);
    // The evaluator's own world matrices agree with the tests' forward kinematics of the chain.
    const std::vector<glm::mat4> w = fk(c);
    for (size_t i = 0; i < w.size(); ++i) {
      EXPECT_LE(glm::length(glm::vec3(w[i][3]) - glm::vec3(pose.world[chain.nodes[i]][3])), 1e-5f);
    }
    return c;
  }

  scene::Asset asset;
};

TEST_F(RiggedFigure, LegChainIsFoundByName) {
  Chain chain;
  ASSERT_EQ(find_chain(asset, "leg_joint_R_1", "leg_joint_R_5", chain), "");
  // Node indices from the file: leg_joint_R_1..3 are nodes 3, 4, 5, leg_joint_R_5 is node 6, under
  // torso_joint_1 (node 2).
  EXPECT_EQ(chain.nodes, (std::vector<int>{3, 4, 5, 6}));
  EXPECT_EQ(chain.root_parent, 2);
  EXPECT_NE(find_chain(asset, "leg_joint_R_1", "arm_joint_R_3", chain), "");
}

TEST_F(RiggedFigure, EverySolverReachesWithTheLeg) {
  Chain chain;
  ASSERT_EQ(find_chain(asset, "leg_joint_R_1", "leg_joint_R_5", chain), "");
  for (Solver s : kIterative) {
    for (unsigned seed = 1; seed <= 3; ++seed) {
      TestChain c = posed(chain, 0.3f * seed);
      const float length = chain_length(c);
      const glm::vec3 target = reachable_target(c, 1000 + seed);
      const Result r = solve_chain(c.chain, c.local, c.parent, Target{target}, s, options_for(s));
      SCOPED_TRACE(std::string(solver_name(s)) + " seed=" + std::to_string(seed));
      EXPECT_TRUE(r.reached) << r.error / length;
      EXPECT_LE(glm::length(tip(c) - target), 1e-4f * length);
    }
  }
}

TEST_F(RiggedFigure, TwoBoneArmWithAPoleMatchesDls) {
  Chain chain;
  ASSERT_EQ(find_chain(asset, "arm_joint_L_1", "arm_joint_L_3", chain), "");
  ASSERT_EQ(chain.nodes, (std::vector<int>{16, 17, 18}));
  TestChain base = posed(chain, 0.5f);
  const float length = chain_length(base);
  Target t{reachable_target(base, 77)};
  t.has_pole = true;
  t.pole = positions(base)[1] + glm::vec3(0.0f, -2.0f * length, 0.0f);  // elbow down
  TestChain analytic = base, dls = base;
  const Result a = solve_chain(analytic.chain, analytic.local, analytic.parent, t, Solver::TwoBone);
  const Result d =
      solve_chain(dls.chain, dls.local, dls.parent, t, Solver::JacobianDls, options_for(Solver::JacobianDls));
  EXPECT_TRUE(a.reached);
  EXPECT_TRUE(d.reached);
  EXPECT_LE(glm::length(tip(analytic) - t.position), 1e-4f * length);
  EXPECT_LE(glm::length(positions(analytic)[1] - positions(dls)[1]), 1e-3f * length);
  // The elbow is on the pole's side of the shoulder → target line.
  const std::vector<glm::vec3> p = positions(analytic);
  const glm::vec3 axis = glm::normalize(t.position - p[0]);
  auto perp = [&](const glm::vec3& v) { return v - glm::dot(v, axis) * axis; };
  EXPECT_GT(glm::dot(perp(p[1] - p[0]), perp(t.pole - p[0])), 0.0f);
}

// The application's path: evaluate, solve on the Pose itself, then forward kinematics from the
// Pose's own parent world reaches the target.
TEST_F(RiggedFigure, SolvePoseOnTheEvaluatorsPose) {
  Chain chain;
  ASSERT_EQ(find_chain(asset, "leg_joint_L_1", "leg_joint_L_5", chain), "");
  anim::Evaluator evaluator(asset);
  anim::Pose pose = evaluator.evaluate(0, 0.4f);
  TestChain c = posed(chain, 0.4f);
  const glm::vec3 target = reachable_target(c, 31);
  Workspace ws;
  const Result r = solve_pose(chain, pose, Target{target}, Solver::Fabrik, options_for(Solver::Fabrik), ws);
  EXPECT_TRUE(r.reached);
  c.local = pose.local;
  EXPECT_LE(glm::length(tip(c) - target), 1e-4f * chain_length(c));
  // Only the chain's rotations changed.
  const anim::Pose& before = evaluator.pose();
  for (size_t i = 0; i < pose.local.size(); ++i) {
    const bool on_chain =
        std::find(chain.nodes.begin(), chain.nodes.end(), static_cast<int>(i)) != chain.nodes.end();
    EXPECT_EQ(pose.local[i].translation, before.local[i].translation);
    EXPECT_EQ(pose.local[i].scale, before.local[i].scale);
    if (!on_chain) {
      EXPECT_EQ(pose.local[i].rotation, before.local[i].rotation);
    }
  }
}

// The wiring `glskin render --ik-chain` uses: sample the clip, world pass, IK on the evaluator's own
// pose, then finish() rebuilds world matrices and palettes from the edited local pose: the evaluator's
// world matrix of the tip is at the target.
TEST_F(RiggedFigure, EvaluatorFinishSeesTheSolvedPose) {
  Chain chain;
  ASSERT_EQ(find_chain(asset, "arm_joint_R_1", "arm_joint_R_3", chain), "");
  const TestChain c = posed(chain, 0.7f);
  const glm::vec3 target = reachable_target(c, 55);
  anim::Evaluator evaluator(asset);
  evaluator.sample_local(0, 0.7f);
  evaluator.update_world();
  Workspace ws;
  const Result r =
      solve_pose(chain, evaluator.mutable_pose(), Target{target}, Solver::TwoBone, Options{}, ws);
  EXPECT_TRUE(r.reached);
  const anim::Pose& pose = evaluator.finish();
  EXPECT_LE(glm::length(glm::vec3(pose.world[chain.nodes.back()][3]) - target), 1e-4f * chain_length(c));
}

}  // namespace

// Chains by joint name, the solver-name parser, blending with the animated pose, chain_world.
#include "ik_test_util.hpp"

#include "math/quaternion.hpp"

namespace {

using namespace ik_test;

// hips → (spine → neck), (thigh → shin → foot); "dup" twice; an unrelated root "prop".
scene::Asset skeleton() {
  scene::Asset a;
  auto add = [&](const char* name, std::vector<int> children) {
    scene::Node n;
    n.name = name;
    n.children = std::move(children);
    n.rest.rotation = glm::angleAxis(0.1f * static_cast<float>(a.nodes.size() + 1), glm::vec3(0, 0, 1));
    a.nodes.push_back(n);
  };
  add("hips", {1, 3});  // 0
  add("spine", {2});    // 1
  add("neck", {});      // 2
  add("thigh", {4});    // 3
  add("shin", {5});     // 4
  add("foot", {6});     // 5
  add("dup", {});       // 6
  add("dup", {});       // 7
  add("prop", {});      // 8
  return a;
}

TEST(Chain, FindsThePathFromRootToTip) {
  const scene::Asset a = skeleton();
  Chain c;
  ASSERT_EQ(find_chain(a, "hips", "foot", c), "");
  EXPECT_EQ(c.nodes, (std::vector<int>{0, 3, 4, 5}));
  EXPECT_EQ(c.root_parent, -1);
  ASSERT_EQ(c.limits.size(), 4u);
  EXPECT_EQ(c.limits[2].kind, LimitKind::None);
  EXPECT_EQ(c.limits[2].reference, a.nodes[4].rest.rotation);  // limits are relative to the rest pose
  ASSERT_EQ(find_chain(a, "thigh", "shin", c), "");
  EXPECT_EQ(c.nodes, (std::vector<int>{3, 4}));
  EXPECT_EQ(c.root_parent, 0);
}

TEST(Chain, ErrorsAreOneLineAndLeaveTheChainAlone) {
  const scene::Asset a = skeleton();
  Chain c;
  c.nodes = {42};
  EXPECT_EQ(find_chain(a, "hips", "hand", c), "ik chain: no node named 'hand'");
  EXPECT_EQ(find_chain(a, "spine", "foot", c),
            "ik chain: tip 'foot' (node 5) does not descend from root 'spine' (node 1)");
  EXPECT_EQ(find_chain(a, "foot", "hips", c),
            "ik chain: tip 'hips' (node 0) does not descend from root 'foot' (node 5)");
  EXPECT_EQ(find_chain(a, "prop", "neck", c),
            "ik chain: tip 'neck' (node 2) does not descend from root 'prop' (node 8)");
  EXPECT_EQ(find_chain(a, "hips", "dup", c),
            "ik chain: 'dup' names nodes 6 and 7; the joint names must be unique");
  EXPECT_EQ(find_chain(a, "shin", "shin", c),
            "ik chain: root and tip are the same node 'shin' (node 4); a chain needs at least two joints");
  EXPECT_EQ(make_chain(a, 0, 99, c), "ik chain: node index out of range (root 0, tip 99, 9 nodes)");
  EXPECT_EQ(c.nodes, (std::vector<int>{42}));
  // A cycle in the children lists (invalid glTF) ends the walk instead of looping.
  scene::Asset cyclic = a;
  cyclic.nodes[0].children = {1};
  cyclic.nodes[5].children = {3};  // thigh → shin → foot → thigh
  EXPECT_NE(find_chain(cyclic, "spine", "foot", c), "");
}

TEST(Chain, SolverNamesRoundTrip) {
  const Solver all[] = {Solver::TwoBone,
                        Solver::Ccd,
                        Solver::Fabrik,
                        Solver::JacobianTranspose,
                        Solver::JacobianPseudoInverse,
                        Solver::JacobianDls};
  std::string joined;
  for (Solver s : all) {
    EXPECT_EQ(parse_solver(solver_name(s)), s);
    joined += (joined.empty() ? "" : "|") + std::string(solver_name(s));
  }
  EXPECT_EQ(joined, kSolverNames);
  EXPECT_EQ(parse_solver("jacobian-dls"), Solver::JacobianDls);
  EXPECT_FALSE(parse_solver("dls").has_value());
  EXPECT_FALSE(parse_solver("CCD").has_value());
  EXPECT_FALSE(parse_solver("").has_value());
}

TEST(Blend, WeightZeroKeepsTheAnimationOneGivesTheSolvedPose) {
  for (Solver s : {Solver::Ccd, Solver::JacobianDls}) {
    TestChain animated = rig_chain(4, 9);
    const glm::vec3 target = reachable_target(animated, 900);
    TestChain solved = animated;
    ASSERT_TRUE(
        solve_chain(solved.chain, solved.local, solved.parent, Target{target}, s, options_for(s)).reached);

    TestChain zero = animated;
    Options o = options_for(s);
    o.weight = 0.0f;
    const Result r0 = solve_chain(zero.chain, zero.local, zero.parent, Target{target}, s, o);
    TestChain one = animated;
    o.weight = 1.0f;
    solve_chain(one.chain, one.local, one.parent, Target{target}, s, o);
    TestChain half = animated;
    o.weight = 0.5f;
    solve_chain(half.chain, half.local, half.parent, Target{target}, s, o);
    for (size_t i = 0; i < animated.local.size(); ++i) {
      EXPECT_EQ(zero.local[i].rotation, animated.local[i].rotation);
      EXPECT_EQ(one.local[i].rotation, solved.local[i].rotation);
      // Halfway along the arc between the two: half the angle from each end.
      const float whole = math::quat_angle_between(animated.local[i].rotation, solved.local[i].rotation);
      EXPECT_NEAR(math::quat_angle_between(animated.local[i].rotation, half.local[i].rotation), whole / 2,
                  1e-4f);
      EXPECT_NEAR(math::quat_angle_between(half.local[i].rotation, solved.local[i].rotation), whole / 2,
                  1e-4f);
    }
    EXPECT_FALSE(r0.reached);
    EXPECT_NEAR(r0.error, glm::length(tip(animated) - target), 1e-5f);  // the error of the pose returned
  }
}

TEST(Blend, BlendRotationsClampsTheWeight) {
  TestChain c = rig_chain(3, 4);
  const std::vector<glm::quat> animated = {glm::quat(1, 0, 0, 0), glm::quat(1, 0, 0, 0),
                                           glm::quat(1, 0, 0, 0)};
  const std::vector<scene::Transform> solved = c.local;
  std::vector<scene::Transform> l = solved;
  blend_rotations(c.chain, animated, l, 2.0f);  // clamped to 1: the solved pose
  for (int node : c.chain.nodes) EXPECT_EQ(l[node].rotation, solved[node].rotation);
  blend_rotations(c.chain, animated, l, NAN);  // NaN counts as 0: the animated pose
  for (int node : c.chain.nodes) EXPECT_EQ(l[node].rotation, glm::quat(1, 0, 0, 0));
}

TEST(Chain, ChainWorldIsTheForwardKinematics) {
  const TestChain c = rig_chain(5, 6);
  std::vector<glm::mat4> world;
  chain_world(c.chain, c.local, c.parent, world);
  const std::vector<glm::mat4> want = fk(c);
  ASSERT_EQ(world.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) {
    for (int col = 0; col < 4; ++col) {
      for (int row = 0; row < 4; ++row) EXPECT_NEAR(world[i][col][row], want[i][col][row], 1e-5f);
    }
  }
}

}  // namespace

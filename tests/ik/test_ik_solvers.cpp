// The solvers on hand-built chains: reach, unreachable targets, singular starts, agreement with the
// analytic two-bone solution (and its pole side), orientation targets, scale.
#include "ik_test_util.hpp"

#include <numbers>

namespace {

using namespace ik_test;

TEST(Solvers, ReachableTargetsAreReachedOnRigLikeChains) {
  for (int n : {3, 5, 10}) {
    for (unsigned seed = 1; seed <= 4; ++seed) {
      for (Solver s : kIterative) {
        TestChain c = rig_chain(n, seed);
        const float length = chain_length(c);
        const glm::vec3 target = reachable_target(c, 100 + seed);
        const Result r = solve_chain(c.chain, c.local, c.parent, Target{target}, s, options_for(s));
        SCOPED_TRACE(std::string(solver_name(s)) + " n=" + std::to_string(n) +
                     " seed=" + std::to_string(seed));
        EXPECT_TRUE(r.reached) << "error/length " << r.error / length << " after " << r.iterations;
        EXPECT_EQ(r.status, Status::Reached);
        EXPECT_LE(glm::length(tip(c) - target), 1e-4f * length);  // measured by the test's own FK
        EXPECT_NEAR(r.error, glm::length(tip(c) - target), 1e-5f * length);
        EXPECT_NEAR(chain_length(c), length, 1e-4f * length);  // bones keep their lengths
      }
    }
  }
}

TEST(Solvers, TwoBoneReachesOnRigLikeChains) {
  for (unsigned seed = 1; seed <= 8; ++seed) {
    TestChain c = rig_chain(3, seed);
    const float length = chain_length(c);
    const glm::vec3 target = reachable_target(c, 200 + seed);
    const Result r = solve_chain(c.chain, c.local, c.parent, Target{target}, Solver::TwoBone);
    EXPECT_TRUE(r.reached) << seed;
    EXPECT_EQ(r.iterations, 1);
    EXPECT_LE(glm::length(tip(c) - target), 1e-4f * length) << seed;
  }
}

// Unreachable: the chain straightens and points at the target (every joint on the root → target line,
// the tip at the chain's length along it).
TEST(Solvers, UnreachableTargetsGiveAStraightChainPointingAtThem) {
  const Solver all[] = {Solver::TwoBone,
                        Solver::Ccd,
                        Solver::Fabrik,
                        Solver::JacobianTranspose,
                        Solver::JacobianPseudoInverse,
                        Solver::JacobianDls};
  for (Solver s : all) {
    for (int n : {3, 6}) {
      if (s == Solver::TwoBone && n != 3) continue;
      TestChain c = rig_chain(n, 7);
      const float length = chain_length(c);
      const glm::vec3 root = positions(c).front();
      const glm::vec3 dir = glm::normalize(glm::vec3(0.3f, -1.0f, 0.5f));
      const glm::vec3 target = root + 2.0f * length * dir;
      const Options o = options_for(s);
      const Result r = solve_chain(c.chain, c.local, c.parent, Target{target}, s, o);
      SCOPED_TRACE(std::string(solver_name(s)) + " n=" + std::to_string(n));
      EXPECT_FALSE(r.reached);
      EXPECT_NE(r.status, Status::Reached);
      // The stall rule ends the solve long before the iteration budget.
      if (s != Solver::TwoBone) {
        EXPECT_EQ(r.status, Status::Stalled);
      }
      EXPECT_LE(r.iterations, o.stall_iterations + 2);  // the straight chain is the answer from the start
      for (const glm::vec3& p : positions(c)) {
        const glm::vec3 off = p - root;
        EXPECT_LE(glm::length(off - glm::dot(off, dir) * dir), 2e-3f * length);  // on the line
        EXPECT_GE(glm::dot(off, dir), -1e-4f * length);                          // on the target's side
      }
      EXPECT_LE(glm::length(tip(c) - (root + length * dir)), 2e-3f * length);
      EXPECT_NEAR(r.error, length, 2e-3f * length);
    }
  }
}

TEST(Solvers, StraightStartsAndTargetsAtTheRootGiveNoNaN) {
  const Solver all[] = {Solver::TwoBone,
                        Solver::Ccd,
                        Solver::Fabrik,
                        Solver::JacobianTranspose,
                        Solver::JacobianPseudoInverse,
                        Solver::JacobianDls};
  const glm::vec3 targets[] = {
      glm::vec3(0.0f),               // the root itself
      glm::vec3(0.0f, 1.0f, 0.0f),   // on the chain's own line, inside reach: the singular case
      glm::vec3(0.0f, -1.5f, 0.0f),  // behind the root, on the line
      glm::vec3(0.0f, 10.0f, 0.0f),  // beyond reach on the line
  };
  for (Solver s : all) {
    for (const glm::vec3& target : targets) {
      TestChain c = straight_chain(s == Solver::TwoBone ? 3 : 4);
      const Result r = solve_chain(c.chain, c.local, c.parent, Target{target}, s, options_for(s));
      SCOPED_TRACE(std::string(solver_name(s)) + " target y=" + std::to_string(target.y));
      EXPECT_TRUE(all_finite(c));
      EXPECT_TRUE(std::isfinite(r.error));
      if (target.y == 1.0f || target.y == -1.5f) {
        // Reachable: the singularity is left, not just survived.
        EXPECT_TRUE(r.reached);
        EXPECT_LE(glm::length(tip(c) - target), 1e-4f * chain_length(c));
      }
    }
  }
}

// A planar two-bone chain by hand: bones of length 1 from the origin along +Y, the target at
// (√2, 0, 0). The triangle has a right angle at the elbow, so the elbow is at (√2/2, ±√2/2, 0), the
// sign picked by the pole.
TEST(Solvers, TwoBoneMatchesTheHandSolutionAndThePoleSide) {
  const float h = std::sqrt(2.0f) / 2.0f;
  for (float side : {1.0f, -1.0f}) {
    TestChain c = straight_chain(3);
    c.local[1].rotation = glm::angleAxis(0.3f, glm::vec3(0, 0, 1));  // start bent toward -x
    Target t{glm::vec3(std::sqrt(2.0f), 0.0f, 0.0f)};
    t.has_pole = true;
    t.pole = glm::vec3(0.0f, 5.0f * side, 0.0f);
    const Result r = solve_chain(c.chain, c.local, c.parent, t, Solver::TwoBone);
    EXPECT_TRUE(r.reached);
    const std::vector<glm::vec3> p = positions(c);
    EXPECT_NEAR(p[1].x, h, 1e-5f);
    EXPECT_NEAR(p[1].y, side * h, 1e-5f);
    EXPECT_NEAR(p[1].z, 0.0f, 1e-5f);
    EXPECT_NEAR(p[2].x, std::sqrt(2.0f), 1e-5f);
  }
}

// Without a pole the two-bone solver keeps the current bend plane (here the x-y plane, bent to +x).
TEST(Solvers, TwoBoneWithoutPoleKeepsTheBendPlane) {
  TestChain c = straight_chain(3);
  c.local[0].rotation = glm::angleAxis(-0.4f, glm::vec3(0, 0, 1));  // the elbow leans to +x
  c.local[1].rotation = glm::angleAxis(0.8f, glm::vec3(0, 0, 1));
  const Result r =
      solve_chain(c.chain, c.local, c.parent, Target{glm::vec3(0.0f, 1.2f, 0.0f)}, Solver::TwoBone);
  EXPECT_TRUE(r.reached);
  const std::vector<glm::vec3> p = positions(c);
  EXPECT_NEAR(p[1].z, 0.0f, 1e-5f);
  // Law of cosines: the elbow sits at height d/2 = 0.6 and √(1 - 0.36) = 0.8 off the line, on +x.
  EXPECT_NEAR(p[1].y, 0.6f, 1e-5f);
  EXPECT_NEAR(p[1].x, 0.8f, 1e-5f);
}

// Every iterative solver, given the pole, lands on the analytic answer: the same tip, and the same
// elbow (on a two-bone chain the pole fixes the elbow uniquely).
TEST(Solvers, IterativeSolversAgreeWithTheAnalyticTwoBone) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    TestChain base = rig_chain(3, seed);
    const float length = chain_length(base);
    Target t{reachable_target(base, 300 + seed)};
    t.has_pole = true;
    t.pole = positions(base)[0] + glm::vec3(0.0f, 0.0f, 3.0f * length);
    TestChain analytic = base;
    ASSERT_TRUE(solve_chain(analytic.chain, analytic.local, analytic.parent, t, Solver::TwoBone).reached);
    const std::vector<glm::vec3> want = positions(analytic);
    // The analytic elbow is on the pole's side of the root → target line.
    const glm::vec3 axis = glm::normalize(t.position - want[0]);
    auto perp = [&](const glm::vec3& v) { return v - glm::dot(v, axis) * axis; };
    EXPECT_GT(glm::dot(perp(want[1] - want[0]), perp(t.pole - want[0])), 0.0f);
    for (Solver s : kIterative) {
      TestChain c = base;
      const Result r = solve_chain(c.chain, c.local, c.parent, t, s, options_for(s));
      SCOPED_TRACE(std::string(solver_name(s)) + " seed=" + std::to_string(seed));
      EXPECT_TRUE(r.reached) << "error/length " << r.error / length << " after " << r.iterations;
      const std::vector<glm::vec3> got = positions(c);
      EXPECT_LE(glm::length(got[2] - want[2]), 1e-4f * length);
      EXPECT_LE(glm::length(got[1] - want[1]), 1e-3f * length);
    }
  }
}

// On longer chains the pole is a swivel about the root → tip line: the inner joints lean to its side,
// and the tip is where it would be without it.
TEST(Solvers, PoleSwivelsLongerChainsWithoutMovingTheTip) {
  for (Solver s : kIterative) {
    TestChain c = rig_chain(5, 19);
    const float length = chain_length(c);
    const glm::vec3 root = positions(c).front();
    Target t{reachable_target(c, 1900)};
    t.has_pole = true;
    for (const glm::vec3 side : {glm::vec3(0, 0, 1), glm::vec3(0, 0, -1)}) {
      t.pole = root + 3.0f * length * side;
      TestChain solved = c;
      const Result r = solve_chain(solved.chain, solved.local, solved.parent, t, s, options_for(s));
      SCOPED_TRACE(solver_name(s));
      EXPECT_TRUE(r.reached);
      const std::vector<glm::vec3> p = positions(solved);
      const glm::vec3 axis = glm::normalize(p.back() - p.front());
      auto perp = [&](const glm::vec3& v) { return v - glm::dot(v, axis) * axis; };
      glm::vec3 lean(0.0f);
      for (size_t i = 1; i + 1 < p.size(); ++i) lean += perp(p[i] - p[0]);
      // The lean points at the pole: the angle between them (about the axis) is zero.
      EXPECT_GT(glm::dot(glm::normalize(lean), glm::normalize(perp(t.pole - p[0]))), 0.9999f);
    }
  }
}

// The lecture's (P, α) target: position and orientation of the end effector, by each Jacobian method
// on 3-, 4- and 6-joint chains.
TEST(Solvers, OrientationTargetsAreReachedByTheJacobianSolvers) {
  for (Solver s : {Solver::JacobianDls, Solver::JacobianPseudoInverse, Solver::JacobianTranspose}) {
    for (int n : {3, 4, 6}) {
      for (unsigned seed = 1; seed <= 3; ++seed) {
        TestChain c = rig_chain(n, seed);
        const float length = chain_length(c);
        Target t;
        t.position = reachable_target(c, 400 + seed, &t.orientation);
        t.has_orientation = true;
        Options o = options_for(s);
        const Result r = solve_chain(c.chain, c.local, c.parent, t, s, o);
        SCOPED_TRACE(std::string(solver_name(s)) + " n=" + std::to_string(n) +
                     " seed=" + std::to_string(seed));
        EXPECT_TRUE(r.reached);
        const glm::mat4 w = fk(c).back();
        EXPECT_LE(glm::length(glm::vec3(w[3]) - t.position), 1e-4f * length);
        // The tip's world axes are the target orientation's (scale divided out).
        const glm::mat3 want = glm::mat3_cast(t.orientation);
        for (int k = 0; k < 3; ++k) EXPECT_LE(glm::length(glm::normalize(glm::vec3(w[k])) - want[k]), 3e-4f);
      }
    }
  }
}

// CCD and FABRIK place the position and then turn the tip joint to the orientation.
TEST(Solvers, OtherSolversSetTheTipOrientationDirectly) {
  for (Solver s : {Solver::TwoBone, Solver::Ccd, Solver::Fabrik}) {
    TestChain c = rig_chain(3, 5);
    Target t;
    t.position = reachable_target(c, 500, &t.orientation);
    t.has_orientation = true;
    const Result r = solve_chain(c.chain, c.local, c.parent, t, s, options_for(s));
    EXPECT_TRUE(r.reached) << solver_name(s);
    EXPECT_LT(r.angle_error, 1e-4f) << solver_name(s);
    const glm::mat4 w = fk(c).back();
    const glm::mat3 want = glm::mat3_cast(t.orientation);
    for (int k = 0; k < 3; ++k) EXPECT_LE(glm::length(glm::normalize(glm::vec3(w[k])) - want[k]), 3e-4f);
  }
}

// Non-uniform scale on a joint (and in the root's parent): the iterative solvers still converge,
// since they measure the error through the true forward kinematics.
TEST(Solvers, NonUniformScaleStillConverges) {
  for (Solver s : {Solver::Ccd, Solver::Fabrik, Solver::JacobianDls, Solver::JacobianPseudoInverse}) {
    TestChain c = rig_chain(5, 11);
    c.local[c.chain.nodes[1]].scale = glm::vec3(1.0f, 1.6f, 0.7f);
    c.local[c.chain.nodes[3]].scale = glm::vec3(0.9f, 1.2f, 1.1f);
    c.parent = c.parent * glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, 1.3f, 0.9f));
    const glm::vec3 target = reachable_target(c, 600);
    const Result r = solve_chain(c.chain, c.local, c.parent, Target{target}, s, options_for(s));
    EXPECT_TRUE(r.reached) << solver_name(s);
    EXPECT_LE(glm::length(tip(c) - target), 1e-4f * chain_length(c)) << solver_name(s);
  }
}

// Step-size control: one Jacobian step turns no joint by more than max_joint_step.
TEST(Solvers, JacobianStepsRespectTheJointStepLimit) {
  for (Solver s : {Solver::JacobianTranspose, Solver::JacobianPseudoInverse, Solver::JacobianDls}) {
    const TestChain start = rig_chain(6, 13);
    TestChain c = start;
    Options o;
    o.max_iterations = 1;
    o.max_joint_step = 0.05f;
    o.max_step = 10.0f;  // no clamping of the task-space error: only the joint limit holds the step
    const glm::vec3 target = positions(c).front() + glm::vec3(0.5f, 0.2f, -0.4f);
    const Result r = solve_chain(c.chain, c.local, c.parent, Target{target}, s, o);
    EXPECT_EQ(r.iterations, 1);
    float largest = 0.0f;
    for (int node : c.chain.nodes) {
      const float turned =
          2.0f *
          std::acos(std::min(1.0f, std::abs(glm::dot(c.local[node].rotation, start.local[node].rotation))));
      largest = std::max(largest, turned);
      EXPECT_LE(turned, 0.05f + 1e-4f) << solver_name(s);
    }
    EXPECT_GT(largest, 0.01f) << solver_name(s);  // it did move
  }
}

// A mirroring root parent (negative determinant, as some exporters write for a left side): still exact.
TEST(Solvers, MirroredParentStillReaches) {
  const Solver all[] = {Solver::TwoBone, Solver::Ccd, Solver::Fabrik, Solver::JacobianPseudoInverse,
                        Solver::JacobianDls};
  for (Solver s : all) {
    TestChain c = rig_chain(3, 21);
    c.parent = c.parent * glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, 1.0f, 1.0f));
    const glm::vec3 target = reachable_target(c, 2100);
    const Result r = solve_chain(c.chain, c.local, c.parent, Target{target}, s, options_for(s));
    EXPECT_TRUE(r.reached) << solver_name(s);
    EXPECT_LE(glm::length(tip(c) - target), 1e-4f * chain_length(c)) << solver_name(s);
  }
}

TEST(Solvers, StopsOnTheIterationBudgetAndReportsIt) {
  TestChain c = rig_chain(10, 3);
  Options o;
  o.max_iterations = 2;
  const Result r =
      solve_chain(c.chain, c.local, c.parent, Target{reachable_target(c, 700)}, Solver::JacobianTranspose, o);
  EXPECT_EQ(r.iterations, 2);
  EXPECT_EQ(r.status, Status::MaxIterations);
  EXPECT_FALSE(r.reached);
}

TEST(Solvers, BadInputIsAValueAndLeavesThePoseAlone) {
  TestChain c = rig_chain(4, 2);
  const std::vector<scene::Transform> before = c.local;
  auto same = [&] {
    for (size_t i = 0; i < before.size(); ++i) {
      if (before[i].rotation != c.local[i].rotation) return false;
    }
    return true;
  };
  Result r = solve_chain(c.chain, c.local, c.parent, Target{glm::vec3(1, 0, 0)}, Solver::TwoBone);
  EXPECT_EQ(r.status, Status::InvalidInput);
  EXPECT_STRNE(r.message, "");
  EXPECT_TRUE(same());
  r = solve_chain(c.chain, c.local, c.parent, Target{glm::vec3(NAN, 0, 0)}, Solver::Ccd);
  EXPECT_EQ(r.status, Status::InvalidInput);
  EXPECT_TRUE(same());
  Chain outside = c.chain;
  outside.nodes.back() = 99;
  r = solve_chain(outside, c.local, c.parent, Target{glm::vec3(1, 0, 0)}, Solver::Fabrik);
  EXPECT_EQ(r.status, Status::InvalidInput);
  Chain one;
  one.nodes = {1};
  r = solve_chain(one, c.local, c.parent, Target{glm::vec3(1, 0, 0)}, Solver::JacobianDls);
  EXPECT_EQ(r.status, Status::InvalidInput);
  // Nonsense options fall back to sane values instead of producing NaN.
  Options o;
  o.damping = NAN;
  o.max_step = -1.0f;
  o.tolerance = INFINITY;
  r = solve_chain(c.chain, c.local, c.parent, Target{reachable_target(c, 3)}, Solver::JacobianDls, o);
  EXPECT_TRUE(all_finite(c));
  EXPECT_TRUE(std::isfinite(r.error));
}

}  // namespace

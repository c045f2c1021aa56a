// Joint limits: swing-twist decomposition, hinge and cone clamps against hand values, and every solver
// keeping every joint inside its limits after every iteration.
#include "ik_test_util.hpp"

#include <numbers>

namespace {

using namespace ik_test;
constexpr float kPi = std::numbers::pi_v<float>;

glm::quat aa(float angle, glm::vec3 axis) {
  return glm::angleAxis(angle, glm::normalize(axis));
}

void expect_same_rotation(const glm::quat& got, const glm::quat& want, float eps = 1e-5f) {
  EXPECT_NEAR(std::abs(glm::dot(glm::normalize(got), glm::normalize(want))), 1.0f, eps)
      << "got (" << got.w << ", " << got.x << ", " << got.y << ", " << got.z << ") want (" << want.w << ", "
      << want.x << ", " << want.y << ", " << want.z << ")";
}

TEST(Limits, SwingTwistRecomposesAndSplitsByAxis) {
  // q = swing(0.5 about x) · twist(0.8 about y): the decomposition about y gives both back.
  const glm::quat swing = aa(0.5f, {1, 0, 0}), twist = aa(0.8f, {0, 1, 0});
  const SwingTwist st = swing_twist(swing * twist, glm::vec3(0, 1, 0));
  expect_same_rotation(st.swing, swing);
  expect_same_rotation(st.twist, twist);
  EXPECT_NEAR(twist_angle(st.twist, glm::vec3(0, 1, 0)), 0.8f, 1e-5f);
  // The swing's axis is perpendicular to the twist axis.
  EXPECT_NEAR(st.swing.y, 0.0f, 1e-6f);
  // A half turn about a perpendicular axis: twist undefined, taken as the identity; no NaN.
  const SwingTwist half = swing_twist(aa(kPi, {1, 0, 0}), glm::vec3(0, 1, 0));
  expect_same_rotation(half.twist, glm::quat(1, 0, 0, 0));
  expect_same_rotation(half.swing, aa(kPi, {1, 0, 0}));
}

TEST(Limits, HingeKeepsOnlyItsAxisAndClampsTheAngle) {
  const glm::quat ref = aa(0.3f, {0, 0, 1});
  const JointLimit hinge = hinge_limit(ref, glm::vec3(1, 0, 0), -0.5f, 1.0f);
  // Inside: unchanged.
  expect_same_rotation(clamp_to_limit(hinge, ref * aa(0.7f, {1, 0, 0})), ref * aa(0.7f, {1, 0, 0}));
  // Above the range: the maximum; a swing about z is dropped.
  expect_same_rotation(clamp_to_limit(hinge, ref * aa(1.4f, {1, 0, 0})), ref * aa(1.0f, {1, 0, 0}));
  expect_same_rotation(clamp_to_limit(hinge, ref * aa(0.4f, {0, 0, 1}) * aa(0.2f, {1, 0, 0})),
                       ref * aa(0.2f, {1, 0, 0}));
  // -2.9 rad is 2.4 from the minimum but, around the circle, 2π - 3.9 = 2.38 from the maximum: it wins.
  expect_same_rotation(clamp_to_limit(hinge, ref * aa(-2.9f, {1, 0, 0})), ref * aa(1.0f, {1, 0, 0}));
  expect_same_rotation(clamp_to_limit(hinge, ref * aa(-1.0f, {1, 0, 0})), ref * aa(-0.5f, {1, 0, 0}));
  EXPECT_TRUE(satisfies_limit(hinge, ref * aa(0.9f, {1, 0, 0})));
  EXPECT_FALSE(satisfies_limit(hinge, ref * aa(1.1f, {1, 0, 0})));
  EXPECT_FALSE(satisfies_limit(hinge, ref * aa(0.1f, {0, 1, 0})));
}

TEST(Limits, ConeClampsTheSwingAndTheTwistSeparately) {
  const glm::quat ref = aa(-0.6f, {1, 1, 0});
  const JointLimit cone = cone_twist_limit(ref, glm::vec3(0, 1, 0), 0.4f, -0.2f, 0.3f);
  // Swing 0.9 about x (outside the 0.4 cone) with twist 0.1 (inside): the swing shrinks to 0.4 about x.
  const glm::quat clamped = clamp_to_limit(cone, ref * aa(0.9f, {1, 0, 0}) * aa(0.1f, {0, 1, 0}));
  expect_same_rotation(clamped, ref * aa(0.4f, {1, 0, 0}) * aa(0.1f, {0, 1, 0}));
  // Independent of the decomposition: the bone axis (y) is tilted by exactly the cone angle.
  const glm::vec3 bone = (glm::conjugate(ref) * clamped) * glm::vec3(0, 1, 0);
  EXPECT_NEAR(std::acos(glm::clamp(bone.y, -1.0f, 1.0f)), 0.4f, 1e-5f);
  // Twist 0.8 (above 0.3) with a small swing: the twist is clamped, the swing kept.
  expect_same_rotation(clamp_to_limit(cone, ref * aa(0.2f, {0, 0, 1}) * aa(0.8f, {0, 1, 0})),
                       ref * aa(0.2f, {0, 0, 1}) * aa(0.3f, {0, 1, 0}));
  EXPECT_TRUE(satisfies_limit(cone, ref * aa(0.35f, {1, 0, 1}) * aa(-0.15f, {0, 1, 0})));
  EXPECT_FALSE(satisfies_limit(cone, ref * aa(0.45f, {1, 0, 1})));
  EXPECT_FALSE(satisfies_limit(cone, ref * aa(-0.25f, {0, 1, 0})));
}

// Checks a joint against its limit without the library's decomposition: for a hinge, r = ref⁻¹ q must
// be a rotation about the axis within the range; for a cone, the axis may tilt at most the cone angle.
void expect_within(const JointLimit& limit, const glm::quat& q, float eps = 2e-3f) {
  const glm::quat r = glm::conjugate(limit.reference) * glm::normalize(q);
  if (limit.kind == LimitKind::Hinge) {
    const glm::vec3 v(r.x, r.y, r.z);
    EXPECT_LE(glm::length(glm::cross(v, limit.axis)), eps);
    const float angle = 2.0f * std::atan2(glm::dot(v, limit.axis), r.w);
    const float wrapped = std::remainder(angle, 2.0f * kPi);
    EXPECT_GE(wrapped, limit.min_angle - eps);
    EXPECT_LE(wrapped, limit.max_angle + eps);
  } else if (limit.kind == LimitKind::ConeTwist) {
    const glm::vec3 bone = r * limit.axis;
    EXPECT_LE(std::acos(glm::clamp(glm::dot(bone, limit.axis), -1.0f, 1.0f)), limit.cone_angle + eps);
    EXPECT_TRUE(satisfies_limit(limit, q, eps));  // the twist range
  }
}

TEST(Limits, EverySolverRespectsEveryLimitAfterEveryIteration) {
  const Solver all[] = {Solver::TwoBone,
                        Solver::Ccd,
                        Solver::Fabrik,
                        Solver::JacobianTranspose,
                        Solver::JacobianPseudoInverse,
                        Solver::JacobianDls};
  for (Solver s : all) {
    const int n = s == Solver::TwoBone ? 3 : 6;
    for (unsigned seed = 1; seed <= 3; ++seed) {
      TestChain base = rig_chain(n, seed);
      // Alternate hinges (about the joint's local x) and cones about the bone (local y); the rest pose
      // is inside every limit.
      for (int i = 0; i < n; ++i) {
        const glm::quat ref = base.local[base.chain.nodes[i]].rotation;
        base.chain.limits[i] = i % 2 == 1 ? hinge_limit(ref, glm::vec3(1, 0, 0), -0.1f, 1.2f)
                                          : cone_twist_limit(ref, glm::vec3(0, 1, 0), 0.6f, -0.3f, 0.3f);
      }
      for (unsigned t = 0; t < 3; ++t) {
        const glm::vec3 target = reachable_target(base, 800 + 10 * seed + t);
        for (int iterations : {1, 2, 5, 50}) {
          TestChain c = base;
          Options o = options_for(s);
          o.max_iterations = iterations;
          const Result r = solve_chain(c.chain, c.local, c.parent, Target{target}, s, o);
          SCOPED_TRACE(std::string(solver_name(s)) + " seed=" + std::to_string(seed) +
                       " iterations=" + std::to_string(iterations));
          EXPECT_TRUE(std::isfinite(r.error));
          for (int i = 0; i < n; ++i) expect_within(c.chain.limits[i], c.local[c.chain.nodes[i]].rotation);
        }
      }
    }
  }
}

// A knee hinge on a straight leg: the two-bone solver bends it the way the hinge allows and reaches.
TEST(Limits, TwoBoneBendsAStraightHingeTheAllowedWay) {
  for (float sense : {1.0f, -1.0f}) {
    TestChain c = straight_chain(3);
    // Knee about z, allowed only one way (0..2.5 or -2.5..0).
    c.chain.limits[1] = hinge_limit(glm::quat(1, 0, 0, 0), glm::vec3(0, 0, 1), sense > 0 ? 0.0f : -2.5f,
                                    sense > 0 ? 2.5f : 0.0f);
    const glm::vec3 target(0.3f, 1.2f, 0.4f);
    const Result r = solve_chain(c.chain, c.local, c.parent, Target{target}, Solver::TwoBone);
    EXPECT_TRUE(r.reached) << r.error;
    expect_within(c.chain.limits[1], c.local[1].rotation);
    // The knee angle from the law of cosines: d² = 2 - 2 cos β.
    const float d = glm::length(target);
    EXPECT_NEAR(2.0f * std::atan2(std::abs(c.local[1].rotation.z), c.local[1].rotation.w),
                kPi - std::acos(1.0f - d * d / 2.0f), 1e-4f);
  }
}

// A real knee's hinge axis is rarely square to the bones. The two-bone solver turns the knee about its
// hinge, so it still reaches exactly: the target is the tip of the same chain with the knee turned
// 0.9 rad about that hinge and the hip turned arbitrarily.
TEST(Limits, TwoBoneIsExactForATiltedHinge) {
  TestChain c = rig_chain(3, 17);
  const glm::quat knee_rest = c.local[c.chain.nodes[1]].rotation;
  const glm::vec3 axis = glm::normalize(glm::vec3(1.0f, 0.6f, 0.3f));  // in the knee's frame, tilted
  c.chain.limits[1] = hinge_limit(knee_rest, axis, -0.2f, 1.5f);
  TestChain posed = c;
  posed.local[c.chain.nodes[1]].rotation = knee_rest * glm::angleAxis(0.9f, axis);
  posed.local[c.chain.nodes[0]].rotation =
      aa(0.7f, {0.2f, 1.0f, -0.4f}) * posed.local[c.chain.nodes[0]].rotation;
  const glm::vec3 target = tip(posed);
  const Result r = solve_chain(c.chain, c.local, c.parent, Target{target}, Solver::TwoBone);
  EXPECT_TRUE(r.reached) << r.error;
  EXPECT_LE(glm::length(tip(c) - target), 1e-5f * chain_length(c));
  expect_within(c.chain.limits[1], c.local[c.chain.nodes[1]].rotation, 1e-4f);
}

}  // namespace

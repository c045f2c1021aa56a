// What the demo pictures claim, checked on the numbers behind them: the gimbal-lock keys really pass
// through the lock and are close as rotations; slerp turns at a constant rate and squad passes
// through every key; the speed rows space their markers as their legend says. No GL.
#include "demo/ik_arm.hpp"
#include "demo/orientation_paths.hpp"
#include "demo/speed_timing.hpp"
#include "demo/twist_arm.hpp"
#include "math/euler.hpp"
#include "math/quaternion.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace glskin::demo {
namespace {

// Steps of about a degree: quat_angle_between (an acos) loses precision on much smaller ones in float.
float total_turn(const Orientation& orientation, int steps = 100) {
  float sum = 0.0f;
  for (int i = 0; i < steps; ++i)
    sum += math::quat_angle_between(orientation(static_cast<float>(i) / steps),
                                    orientation(static_cast<float>(i + 1) / steps));
  return glm::degrees(sum);
}

TEST(DemoRotation, GimbalKeysPassThroughTheLockButAreFiftyDegreesApart) {
  const std::vector<glm::vec3>& keys = gimbal_lock_keys();
  ASSERT_EQ(keys.size(), 2u);
  const glm::vec3 middle = 0.5f * (keys[0] + keys[1]);
  EXPECT_NEAR(glm::degrees(middle.y), 90.0f, 1e-4f);
  const glm::quat at_middle = euler_interpolation(keys)(0.5f);
  EXPECT_TRUE(math::euler_from_quat(at_middle, kDemoEulerOrder, 1e-3f).gimbal_lock);

  const std::vector<glm::quat> q = key_quaternions(keys);
  EXPECT_NEAR(glm::degrees(math::quat_angle_between(q[0], q[1])), 50.0f, 1e-2f);
  // Slerp turns those 50 degrees; the Euler path goes a long way round.
  EXPECT_NEAR(total_turn(slerp_interpolation(keys)), 50.0f, 0.5f);
  EXPECT_GT(total_turn(euler_interpolation(keys)), 250.0f);
}

TEST(DemoRotation, SlerpTurnsAtAConstantRatePerSegment) {
  const Orientation slerp = slerp_interpolation(rotation_keys());
  const float segments = static_cast<float>(rotation_keys().size() - 1);
  // Within the first segment, equal steps of s are equal angles.
  const float a = math::quat_angle_between(slerp(0.0f), slerp(0.1f / segments));
  const float b = math::quat_angle_between(slerp(0.5f / segments), slerp(0.6f / segments));
  EXPECT_NEAR(a, b, 1e-4f);
}

TEST(DemoRotation, EveryInterpolationPassesThroughTheKeys) {
  const std::vector<glm::vec3>& keys = rotation_keys();
  const std::vector<glm::quat> q = key_quaternions(keys);
  for (const Orientation& o :
       {euler_interpolation(keys), slerp_interpolation(keys), squad_interpolation(keys)}) {
    for (size_t i = 0; i < keys.size(); ++i) {
      const float s = static_cast<float>(i) / static_cast<float>(keys.size() - 1);
      EXPECT_LT(glm::degrees(math::quat_angle_between(o(s), q[i])), 0.05f) << "key " << i;
    }
  }
}

// Arc length between the markers at t = i / 20 and (i + 1) / 20, as fractions of the whole length.
std::vector<float> marker_gaps(const SpeedTiming& timing, Timing which) {
  std::vector<float> gaps;
  for (int i = 0; i < 20; ++i)
    gaps.push_back(timing.distance_fraction(which, static_cast<float>(i + 1) / 20.0f) -
                   timing.distance_fraction(which, static_cast<float>(i) / 20.0f));
  return gaps;
}

TEST(DemoSpeed, ArcLengthRowIsEvenlySpaced) {
  const SpeedTiming timing;
  for (float gap : marker_gaps(timing, Timing::kArcLength)) EXPECT_NEAR(gap, 0.05f, 1e-4f);
}

TEST(DemoSpeed, RawRowBunchesWhereTheKeysAreClose) {
  const SpeedTiming timing;
  const std::vector<float> gaps = marker_gaps(timing, Timing::kRawParameter);
  // The first key interval is much shorter than the last, and takes as much time.
  EXPECT_GT(gaps.back(), 4.0f * gaps.front());
  EXPECT_NEAR(timing.distance_fraction(Timing::kRawParameter, 1.0f), 1.0f, 1e-5f);
}

TEST(DemoSpeed, EasedRowBunchesAtBothEnds) {
  const SpeedTiming timing;
  const std::vector<float> gaps = marker_gaps(timing, Timing::kEased);
  const float middle = gaps[10];
  EXPECT_LT(gaps.front(), 0.3f * middle);
  EXPECT_LT(gaps.back(), 0.3f * middle);
  // Cruising: constant speed between the ease-in and ease-out times.
  EXPECT_NEAR(gaps[8], gaps[11], 1e-4f);
}

// The ik demo's arm keeps its bone lengths and every solver but the Jacobian transpose reaches the
// target all round its path (CCD to within 0.5% of the reach: it slows down near the end); the path
// stays within reach.
TEST(DemoIk, SolversFollowTheTargetAllRoundThePath) {
  using anim::ik::Solver;
  const IkArm arm4(4), arm2(2);
  for (int i = 0; i < 24; ++i) {
    const glm::vec3 target = ik_target_path(kIkDuration * static_cast<float>(i) / 24.0f);
    EXPECT_LT(glm::distance(target, kIkRoot), 0.95f * kIkReach);
    for (Solver solver :
         {Solver::Ccd, Solver::Fabrik, Solver::JacobianPseudoInverse, Solver::JacobianDls, Solver::TwoBone}) {
      const IkSolve s = (solver == Solver::TwoBone ? arm2 : arm4).solve(solver, target);
      const float tolerance = solver == Solver::Ccd ? 5e-3f * kIkReach : 1e-3f;
      EXPECT_TRUE(solver == Solver::Ccd || s.result.reached) << anim::ik::solver_name(solver) << " at " << i;
      EXPECT_LT(glm::distance(s.joints.back(), target), tolerance)
          << anim::ik::solver_name(solver) << " at " << i;
      for (size_t j = 0; j + 1 < s.joints.size(); ++j)
        EXPECT_NEAR(glm::distance(s.joints[j], s.joints[j + 1]),
                    kIkReach / static_cast<float>(s.joints.size() - 1), 1e-4f);
    }
  }
}

TEST(DemoIk, TwoBoneIsOneIterationAndTheTransposeTakesTheMost) {
  using anim::ik::Solver;
  const glm::vec3 target = ik_target_path(1.0f);
  const IkArm arm4(4), arm2(2);
  EXPECT_LE(arm2.solve(Solver::TwoBone, target).result.iterations, 1);
  const int transpose = arm4.solve(Solver::JacobianTranspose, target).result.iterations;
  for (Solver solver : {Solver::Ccd, Solver::Fabrik, Solver::JacobianPseudoInverse, Solver::JacobianDls})
    EXPECT_GT(transpose, arm4.solve(solver, target).result.iterations) << anim::ik::solver_name(solver);
}

// The twist demo: twisted half a turn, LBS collapses the joint's ring onto the bone (candy wrapper)
// while DQS keeps its radius; bent, LBS thins the joint and DQS again keeps the radius.
TEST(DemoTwist, LbsCollapsesAndDqsKeepsTheRadius) {
  EXPECT_LT(skin_limb(Skinning::Lbs, 180.0f, 0.0f).joint_ring_radius, 0.02f * kTwistRadius);
  EXPECT_NEAR(skin_limb(Skinning::Dqs, 180.0f, 0.0f).joint_ring_radius, kTwistRadius, 1e-3f);
  EXPECT_LT(skin_limb(Skinning::Lbs, 0.0f, 120.0f).joint_ring_radius, 0.9f * kTwistRadius);
  EXPECT_NEAR(skin_limb(Skinning::Dqs, 0.0f, 120.0f).joint_ring_radius, kTwistRadius, 1e-3f);
  EXPECT_NEAR(skin_limb(Skinning::Lbs, 0.0f, 0.0f).joint_ring_radius, kTwistRadius, 1e-5f);
}

}  // namespace
}  // namespace glskin::demo

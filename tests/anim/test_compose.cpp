// The SIMD paths of the evaluator against their scalar references: compose_trs, affine_mul and the
// four-at-a-time rotation sampling, which must give the same numbers (==, so ±0 compare equal).
#include "anim/compose.hpp"
#include "anim/evaluator.hpp"
#include "anim/sample.hpp"
#include "scene/hierarchy.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

namespace {

using namespace glskin;

struct Lcg {
  uint32_t state = 99u;
  float next(float lo, float hi) {
    state = state * 1664525u + 1013904223u;
    return lo + (hi - lo) * static_cast<float>(state >> 8) / 16777216.0f;
  }
};

scene::Transform random_transform(Lcg& r) {
  scene::Transform t;
  t.translation = {r.next(-5, 5), r.next(-5, 5), r.next(-5, 5)};
  // Deliberately not quite unit: compose_trs must still give a rotation.
  t.rotation = glm::quat(r.next(-1, 1), r.next(-1, 1), r.next(-1, 1), r.next(-1, 1));
  t.scale = {r.next(0.2f, 3), r.next(0.2f, 3), r.next(-2, 3)};
  return t;
}

void expect_equal(const glm::mat4& a, const glm::mat4& b) {
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k < 4; ++k) ASSERT_EQ(a[c][k], b[c][k]) << "column " << c << " row " << k;
}

TEST(Compose, ScalarTrsIsTranslateRotateScale) {
  Lcg r;
  for (int i = 0; i < 200; ++i) {
    const scene::Transform t = random_transform(r);
    const glm::mat4 want = glm::translate(glm::mat4(1.0f), t.translation) *
                           glm::mat4_cast(glm::normalize(t.rotation)) * glm::scale(glm::mat4(1.0f), t.scale);
    const glm::mat4 got = anim::compose_trs_scalar(t);
    for (int c = 0; c < 4; ++c)
      for (int k = 0; k < 4; ++k) EXPECT_NEAR(got[c][k], want[c][k], 2e-5f);
  }
}

TEST(Compose, SimdTrsAndAffineProductEqualTheScalarForms) {
  Lcg r;
  for (int i = 0; i < 1000; ++i) {
    const scene::Transform ta = random_transform(r), tb = random_transform(r);
    const glm::mat4 a = anim::compose_trs(ta), b = anim::compose_trs(tb);
    expect_equal(a, anim::compose_trs_scalar(ta));
    expect_equal(anim::affine_mul(a, b), anim::affine_mul_scalar(a, b));
    glm::mat4 fused;
    anim::world_from_parent(a, tb, fused);
    expect_equal(fused, anim::affine_mul_scalar(anim::compose_trs_scalar(ta), anim::compose_trs_scalar(tb)));
  }
  scene::Transform zero;
  zero.rotation = glm::quat(0, 0, 0, 0);  // s = 0: the scale alone on the diagonal
  expect_equal(anim::compose_trs(zero), anim::compose_trs_scalar(zero));
  EXPECT_EQ(anim::compose_trs(zero)[0][0], 1.0f);
}

// Nine rotation channels (two SIMD blocks and a scalar tail), keys 3..100° apart, some on the other
// hemisphere, and a translation each, against sample() (the scalar slerp, arcs computed on the fly; the
// scalar lerp) at forward, clamped and random times: bit for bit, so the Evaluator is as exact as
// test_sample's RotationInterpolationIsSlerp says.
// `shared`: every channel keyed at the same times, so the rotation sets take their structure-of-arrays
// path (one timeline per set); otherwise each channel's keys are offset and every set gathers its lanes.
void expect_simd_rotations_equal_the_scalar_sampler(bool shared) {
  scene::Asset asset;
  const int joints = 9;
  asset.nodes.resize(joints);
  scene::Animation a;
  Lcg r;
  for (int j = 0; j < joints; ++j) {
    scene::Sampler s;
    s.components = 4;
    glm::quat q(1, 0, 0, 0);
    for (int k = 0; k < 12; ++k) {
      s.times.push_back(0.1f * k + (shared ? 0.0f : 0.01f * j));
      const float step = glm::radians(j % 3 == 0 ? r.next(60, 100) : r.next(3, 20));
      q = glm::normalize(q *
                         glm::angleAxis(step, glm::normalize(glm::vec3(r.next(-1, 1), 1, r.next(-1, 1)))));
      if (k % 4 == 3) q = -q;  // the other hemisphere: the sign fix must agree too
      for (float f : {q.x, q.y, q.z, q.w}) s.values.push_back(f);
    }
    a.samplers.push_back(s);
    a.channels.push_back({2 * j, j, scene::TargetPath::Rotation});
    scene::Sampler t;  // and a translation, for the three-lane lerp
    t.components = 3;
    t.times = s.times;
    for (int k = 0; k < 12 * 3; ++k) t.values.push_back(r.next(-5, 5));
    a.samplers.push_back(t);
    a.channels.push_back({2 * j + 1, j, scene::TargetPath::Translation});
  }
  a.duration = 1.2f;
  asset.animations.push_back(a);
  asset.scenes.push_back({"", {0, 1, 2, 3, 4, 5, 6, 7, 8}});
  ASSERT_EQ(scene::compute_hierarchy(asset), "");
  anim::Evaluator ev(asset);
  std::vector<float> times;
  for (float t = -0.2f; t < 1.5f; t += 0.013f) times.push_back(t);
  for (int i = 0; i < 50; ++i) times.push_back(r.next(-0.1f, 1.3f));
  for (float t : times) {
    ev.sample_local(0, t);
    for (int j = 0; j < joints; ++j) {
      float want[4];
      anim::sample(asset.animations[0].samplers[2 * j], t, true, want);
      const glm::quat& got = ev.pose().local[j].rotation;
      ASSERT_EQ(got.x, want[0]) << "t " << t << " joint " << j;
      ASSERT_EQ(got.y, want[1]);
      ASSERT_EQ(got.z, want[2]);
      ASSERT_EQ(got.w, want[3]);
      float move[3];
      anim::sample(asset.animations[0].samplers[2 * j + 1], t, false, move);
      ASSERT_EQ(ev.pose().local[j].translation, glm::vec3(move[0], move[1], move[2]))
          << "t " << t << " joint " << j;
    }
  }
}

TEST(Compose, SimdRotationsEqualTheScalarSampler) {
  expect_simd_rotations_equal_the_scalar_sampler(false);
}

TEST(Compose, SimdRotationsOnOneTimelineEqualTheScalarSampler) {
  expect_simd_rotations_equal_the_scalar_sampler(true);
}

}  // namespace

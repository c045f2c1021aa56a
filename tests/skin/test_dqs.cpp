// Dual quaternion skinning on the CPU against hand-computed values and against LBS where DQS must
// fall back to it (non-rigid joints).
#include "skin/dqs.hpp"
#include "skin/lbs.hpp"
#include "twist_cylinder.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <vector>

namespace {

using namespace glskin;

constexpr float kEps = 1e-5f;

void expect_vec(const glm::vec3& got, const glm::vec3& want, float eps = kEps) {
  EXPECT_NEAR(got.x, want.x, eps);
  EXPECT_NEAR(got.y, want.y, eps);
  EXPECT_NEAR(got.z, want.z, eps);
}

glm::mat4 rot_z(float degrees) {
  return glm::rotate(glm::mat4(1.0f), glm::radians(degrees), glm::vec3(0, 0, 1));
}

scene::Primitive one_vertex(glm::vec3 p, glm::vec3 n, glm::u16vec4 j, glm::vec4 w) {
  scene::Primitive prim;
  prim.positions = {p};
  prim.normals = {n};
  prim.joints0 = {j};
  prim.weights0 = {w};
  return prim;
}

TEST(Dqs, OneRigidJointIsItsMatrix) {
  const glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3)) * rot_z(90);
  std::vector<glm::vec3> pos, nrm;
  skin::skin_primitive_dqs(one_vertex({1, 0, 0}, {1, 0, 0}, {0, 0, 0, 0}, {1, 0, 0, 0}), {m}, {}, pos, &nrm);
  expect_vec(pos[0], {1, 3, 3});  // Rz90 (1,0,0) = (0,1,0), + (1,2,3)
  expect_vec(nrm[0], {0, 1, 0});
}

// Identity and Rz(90°) at 0.5 each: DLB gives Rz(45°), so (2,0,0) → (√2, √2, 0) — radius kept,
// where LBS gives the chord midpoint (1, 1, 0).
TEST(Dqs, HalfwayBetweenTwoRotationsIsTheHalfRotation) {
  const scene::Primitive prim = one_vertex({2, 0, 0}, {1, 0, 0}, {0, 1, 0, 0}, {0.5f, 0.5f, 0, 0});
  std::vector<glm::vec3> pos, nrm, lbs;
  skin::skin_primitive_dqs(prim, {glm::mat4(1.0f), rot_z(90)}, {}, pos, &nrm);
  const float h = std::sqrt(2.0f);
  expect_vec(pos[0], {h, h, 0});
  expect_vec(nrm[0], {h / 2, h / 2, 0});
  skin::skin_primitive(prim, {glm::mat4(1.0f), rot_z(90)}, {}, lbs, nullptr);
  expect_vec(lbs[0], {1, 1, 0});
}

// Translations blend linearly for equal rotations: T(2,0,0) and T(0,4,0) at 0.25/0.75 → T(0.5, 3, 0).
TEST(Dqs, PureTranslationsBlendLinearly) {
  const glm::mat4 a = glm::translate(glm::mat4(1.0f), glm::vec3(2, 0, 0));
  const glm::mat4 b = glm::translate(glm::mat4(1.0f), glm::vec3(0, 4, 0));
  std::vector<glm::vec3> pos;
  skin::skin_primitive_dqs(one_vertex({0, 0, 1}, {0, 0, 1}, {0, 1, 0, 0}, {0.25f, 0.75f, 0, 0}), {a, b}, {},
                           pos, nullptr);
  expect_vec(pos[0], {0.5f, 3, 1});
}

// Rz(170°) and Rz(190°): their quaternions (w ≥ 0 from the matrices) have a negative dot product.
// With the sign fix the half blend is Rz(180°): (1,0,0) → (-1,0,0); without it the sum's vector parts
// cancel and the result would be the identity, (1,0,0).
TEST(Dqs, AntipodalQuaternionsAreFlippedAgainstTheFirstInfluence) {
  std::vector<glm::vec3> pos;
  skin::skin_primitive_dqs(one_vertex({1, 0, 0}, {1, 0, 0}, {0, 1, 0, 0}, {0.5f, 0.5f, 0, 0}),
                           {rot_z(170), rot_z(190)}, {}, pos, nullptr);
  expect_vec(pos[0], {-1, 0, 0}, 1e-4f);
}

// A zero-weight first influence does not pick the hemisphere: joint 2 (weight 0) is Rz(-90°).
TEST(Dqs, AZeroWeightInfluenceIsIgnored) {
  std::vector<glm::vec3> pos;
  skin::skin_primitive_dqs(one_vertex({1, 0, 0}, {1, 0, 0}, {2, 0, 1, 0}, {0.0f, 0.5f, 0.5f, 0}),
                           {rot_z(170), rot_z(190), rot_z(-90)}, {}, pos, nullptr);
  expect_vec(pos[0], {-1, 0, 0}, 1e-4f);
}

TEST(Dqs, IsRigidRejectsScaleShearAndMirrorBeyondTheTolerance) {
  EXPECT_TRUE(skin::is_rigid(rot_z(33)));
  EXPECT_TRUE(skin::is_rigid(glm::scale(rot_z(33), glm::vec3(1.00005f))));
  EXPECT_FALSE(skin::is_rigid(glm::scale(rot_z(33), glm::vec3(1.001f, 1, 1))));
  EXPECT_FALSE(skin::is_rigid(glm::scale(glm::mat4(1.0f), glm::vec3(-1, 1, 1))));
  glm::mat4 shear(1.0f);
  shear[1][0] = 0.01f;
  EXPECT_FALSE(skin::is_rigid(shear));
}

// A vertex touched by a scaled joint is skinned by LBS exactly; its rigid neighbour by DQS.
TEST(Dqs, VerticesOnScaledJointsFallBackToLinearBlending) {
  scene::Primitive prim = one_vertex({2, 0, 0}, {1, 0, 0}, {0, 2, 0, 0}, {0.5f, 0.5f, 0, 0});
  prim.positions.push_back({2, 0, 0});
  prim.normals.push_back({1, 0, 0});
  prim.joints0.push_back({0, 1, 0, 0});
  prim.weights0.push_back({0.5f, 0.5f, 0, 0});
  const std::vector<glm::mat4> palette = {glm::mat4(1.0f), rot_z(90), glm::scale(rot_z(90), glm::vec3(2.0f))};
  std::vector<glm::vec3> dqs, dqs_n, lbs, lbs_n;
  skin::skin_primitive_dqs(prim, palette, {}, dqs, &dqs_n);
  skin::skin_primitive(prim, palette, {}, lbs, &lbs_n);
  // By hand, LBS of vertex 0: 0.5 (2,0,0) + 0.5 · 2 · Rz90 (2,0,0) = (1, 2, 0).
  expect_vec(dqs[0], {1, 2, 0});
  expect_vec(dqs[0], lbs[0]);
  expect_vec(dqs_n[0], lbs_n[0]);
  const float h = std::sqrt(2.0f);
  expect_vec(dqs[1], {h, h, 0});
}

TEST(Dqs, MorphTargetsComeFirstAndUnskinnedPrimitivesOnlyMorph) {
  scene::Primitive prim = one_vertex({1, 0, 0}, {1, 0, 0}, {0, 0, 0, 0}, {1, 0, 0, 0});
  prim.targets.resize(1);
  prim.targets[0].positions = {{1, 0, 0}};
  std::vector<glm::vec3> pos;
  skin::skin_primitive_dqs(prim, {rot_z(90)}, {0.5f}, pos, nullptr);
  expect_vec(pos[0], {0, 1.5f, 0});
  prim.joints0.clear();
  prim.weights0.clear();
  skin::skin_primitive_dqs(prim, {rot_z(90)}, {0.5f}, pos, nullptr);
  expect_vec(pos[0], {1.5f, 0, 0});
}

// The twist: joint 1 turns 0..180° about the bone axis. DQS keeps every ring's radius within 1%;
// LBS shrinks the middle ring (weights ½, ½) to ½ |1 + e^{iθ}| · r = cos(θ/2) · r, 0 at 180°.
TEST(DqsTwist, DqsKeepsTheCrossSectionWhereLbsCollapses) {
  const scene::Primitive cyl = test::twist_cylinder();
  std::vector<glm::vec3> dqs, lbs, normals;
  for (float degrees : {0.0f, 15.0f, 45.0f, 90.0f, 135.0f, 170.0f, 179.0f, 180.0f}) {
    const std::vector<glm::mat4> palette = test::twist_palette(degrees);
    skin::skin_primitive_dqs(cyl, palette, {}, dqs, &normals);
    skin::skin_primitive(cyl, palette, {}, lbs, nullptr);
    for (int ring = 0; ring < test::kTwistRings; ++ring) {
      EXPECT_NEAR(test::ring_radius(dqs, ring), test::kTwistRadius, 0.01f * test::kTwistRadius)
          << degrees << "° ring " << ring;
      EXPECT_NEAR(test::ring_radius(dqs, ring, true), test::kTwistRadius, 0.01f * test::kTwistRadius);
    }
    const float want_lbs = std::cos(glm::radians(degrees) / 2.0f) * test::kTwistRadius;
    EXPECT_NEAR(test::ring_radius(lbs, test::kTwistRings / 2), want_lbs, 1e-4f) << degrees << "°";
    // DQS turns the middle ring by θ/2: vertex 0 (0, r, 0) → (1, r cos θ/2, r sin θ/2). At exactly
    // 180° the joint's rotation is ±180° (q and its opposite twist are one matrix): either way is right.
    if (degrees == 180.0f) continue;
    const float half = glm::radians(degrees) / 2.0f;
    const size_t mid = static_cast<size_t>(test::kTwistRings / 2 * test::kTwistSegments);
    expect_vec(dqs[mid], {1, test::kTwistRadius * std::cos(half), test::kTwistRadius * std::sin(half)},
               1e-4f);
    expect_vec(normals[mid], {0, std::cos(half), std::sin(half)}, 1e-4f);
  }
  skin::skin_primitive(cyl, test::twist_palette(180.0f), {}, lbs, nullptr);
  const float lbs_mid = test::ring_radius(lbs, test::kTwistRings / 2);
  EXPECT_LT(lbs_mid, 1e-3f);
  std::printf("radius at the middle at 180 degrees: LBS %.6f, DQS %.6f (rest %.3f)\n", lbs_mid,
              test::ring_radius(dqs, test::kTwistRings / 2), test::kTwistRadius);
}

}  // namespace

namespace {

// Many vertices on random rigid joints (some quaternions on the other hemisphere, some vertices with a zero
// first weight, a vertex count that is not a multiple of four) against Kavan's blend computed here in
// double from the joints' own rotations and translations: exercises the four-vertex kernel and its
// per-vertex fallback alike.
TEST(Dqs, ManyVerticesMatchTheDoubleReference) {
  uint32_t state = 12345u;
  const auto next = [&](double lo, double hi) {
    state = state * 1664525u + 1013904223u;
    return lo + (hi - lo) * static_cast<double>(state >> 8) / 16777216.0;
  };
  const int joints = 12;
  std::vector<glm::dquat> rotation(joints);
  std::vector<glm::dvec3> translation(joints);
  std::vector<glm::mat4> palette(joints);
  for (int j = 0; j < joints; ++j) {
    const glm::dvec3 axis = glm::normalize(glm::dvec3(next(-1, 1), next(-1, 1), next(-1, 1)));
    rotation[j] = glm::angleAxis(next(-3.0, 3.0), axis);
    translation[j] = glm::dvec3(next(-2, 2), next(-2, 2), next(-2, 2));
    glm::dmat4 m = glm::mat4_cast(rotation[j]);
    m[3] = glm::dvec4(translation[j], 1.0);
    palette[j] = glm::mat4(m);
  }
  scene::Primitive prim;
  const int count = 1003;
  for (int v = 0; v < count; ++v) {
    prim.positions.emplace_back(next(-1, 1), next(-1, 1), next(-1, 1));
    prim.normals.push_back(glm::normalize(glm::vec3(next(-1, 1), next(-1, 1), next(-1, 1))));
    glm::u16vec4 j;
    glm::vec4 w;
    for (int i = 0; i < 4; ++i) {
      j[i] = static_cast<uint16_t>(next(0, joints - 0.001));
      w[i] = static_cast<float>(next(0.05, 1.0));
    }
    if (v % 7 == 3) w.x = 0.0f;  // the pivot is the second influence
    if (v % 5 == 1) w.w = 0.0f;
    prim.joints0.push_back(j);
    prim.weights0.push_back(w / (w.x + w.y + w.z + w.w));
  }
  std::vector<glm::vec3> pos, nrm;
  skin::skin_primitive_dqs(prim, palette, {}, pos, &nrm);
  ASSERT_EQ(pos.size(), static_cast<size_t>(count));
  for (int v = 0; v < count; ++v) {
    glm::dquat real(0, 0, 0, 0), dual(0, 0, 0, 0), pivot(0, 0, 0, 0);
    bool have_pivot = false;
    for (int i = 0; i < 4; ++i) {
      double w = prim.weights0[v][i];
      if (w == 0.0) continue;
      const int j = prim.joints0[v][i];
      if (!have_pivot) {
        pivot = rotation[j];
        have_pivot = true;
      } else if (glm::dot(rotation[j], pivot) < 0.0) {
        w = -w;
      }
      const glm::dquat d = 0.5 * glm::dquat(0.0, translation[j]) * rotation[j];
      real = real + w * rotation[j];
      dual = dual + w * d;
    }
    const double len = glm::length(real);
    real = real / len;
    dual = dual / len;
    const glm::dvec3 t = 2.0 * glm::dvec3((dual * glm::conjugate(real)).x, (dual * glm::conjugate(real)).y,
                                          (dual * glm::conjugate(real)).z);
    const glm::dvec3 want = real * glm::dvec3(prim.positions[v]) + t;
    const glm::dvec3 want_n = glm::normalize(real * glm::dvec3(prim.normals[v]));
    expect_vec(pos[v], glm::vec3(want), 2e-5f);
    expect_vec(nrm[v], glm::vec3(want_n), 2e-6f);
    if (HasFailure()) {
      ADD_FAILURE() << "vertex " << v;
      return;
    }
  }
}

}  // namespace

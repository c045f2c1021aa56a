// Shared helpers of the IK tests: hand-built chains and an independent forward kinematics (glm's
// translate · mat4_cast · scale, not the library's compose_trs).
#pragma once

#include "anim/ik/ik.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <random>
#include <vector>

namespace ik_test {

using namespace glskin;
using namespace glskin::anim::ik;

struct TestChain {
  Chain chain;
  std::vector<scene::Transform> local;
  glm::mat4 parent{1.0f};
};

// n joints on +Y, each bone `bone` long: the straight (singular) chain.
inline TestChain straight_chain(int n, float bone = 1.0f) {
  TestChain c;
  for (int i = 0; i < n; ++i) {
    c.chain.nodes.push_back(i);
    scene::Transform t;
    if (i > 0) t.translation = glm::vec3(0.0f, bone, 0.0f);
    c.local.push_back(t);
  }
  c.chain.limits.assign(n, JointLimit{});
  return c;
}

inline glm::quat random_rotation(std::mt19937& rng, float max_angle) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  glm::vec3 axis(u(rng), u(rng), u(rng));
  if (glm::length(axis) < 1e-3f) axis = glm::vec3(0, 0, 1);
  const float angle = max_angle * u(rng);
  return glm::angleAxis(angle, glm::normalize(axis));
}

// A chain like a glTF rig: a node 0 that is not part of it (so chain node indices are not 0..n-1),
// arbitrary rest rotations, bone vectors in all directions and lengths, a uniform scale on one joint
// and a rotated, translated, uniformly scaled root parent.
inline TestChain rig_chain(int n, unsigned seed, float joint_scale = 1.25f) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), len(0.4f, 1.2f);
  TestChain c;
  c.local.push_back(scene::Transform{});  // an unrelated node
  for (int i = 0; i < n; ++i) {
    c.chain.nodes.push_back(i + 1);
    scene::Transform t;
    t.rotation = random_rotation(rng, 3.0f);
    if (i > 0) t.translation = glm::normalize(glm::vec3(u(rng), 1.5f, u(rng))) * len(rng);
    if (i == 1) t.scale = glm::vec3(joint_scale);
    c.local.push_back(t);
  }
  c.chain.limits.assign(n, JointLimit{});
  for (int i = 0; i < n; ++i) c.chain.limits[i].reference = c.local[i + 1].rotation;
  c.parent = glm::translate(glm::mat4(1.0f), glm::vec3(0.3f, -0.2f, 1.0f)) *
             glm::mat4_cast(glm::angleAxis(0.7f, glm::normalize(glm::vec3(1, 2, 3)))) *
             glm::scale(glm::mat4(1.0f), glm::vec3(0.8f));
  return c;
}

// Independent forward kinematics: world matrices of the chain joints.
inline std::vector<glm::mat4> fk(const TestChain& c) {
  std::vector<glm::mat4> out;
  glm::mat4 m = c.parent;
  for (int node : c.chain.nodes) {
    const scene::Transform& t = c.local[node];
    m = m * glm::translate(glm::mat4(1.0f), t.translation) * glm::mat4_cast(t.rotation) *
        glm::scale(glm::mat4(1.0f), t.scale);
    out.push_back(m);
  }
  return out;
}

inline std::vector<glm::vec3> positions(const TestChain& c) {
  std::vector<glm::vec3> p;
  for (const glm::mat4& m : fk(c)) p.push_back(glm::vec3(m[3]));
  return p;
}

inline glm::vec3 tip(const TestChain& c) {
  return positions(c).back();
}

inline float chain_length(const TestChain& c) {
  const std::vector<glm::vec3> p = positions(c);
  float l = 0.0f;
  for (size_t i = 1; i < p.size(); ++i) l += glm::length(p[i] - p[i - 1]);
  return l;
}

// A target the chain can reach for sure: the tip of a random pose of the same chain.
inline glm::vec3 reachable_target(TestChain c, unsigned seed, glm::quat* orientation = nullptr) {
  std::mt19937 rng(seed);
  for (int node : c.chain.nodes) c.local[node].rotation = random_rotation(rng, 1.2f) * c.local[node].rotation;
  const glm::mat4 w = fk(c).back();
  if (orientation) {
    *orientation = glm::quat_cast(glm::mat3(glm::normalize(glm::vec3(w[0])), glm::normalize(glm::vec3(w[1])),
                                            glm::normalize(glm::vec3(w[2]))));
  }
  return glm::vec3(w[3]);
}

inline bool all_finite(const TestChain& c) {
  for (const scene::Transform& t : c.local) {
    for (float v : {t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z, t.translation.x, t.scale.x}) {
      if (!std::isfinite(v)) return false;
    }
  }
  for (const glm::vec3& p : positions(c)) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
  }
  return true;
}

inline const Solver kIterative[] = {Solver::Ccd, Solver::Fabrik, Solver::JacobianTranspose,
                                    Solver::JacobianPseudoInverse, Solver::JacobianDls};

// Enough iterations for each method to converge to 1e-5 of the chain length; the transpose method
// converges linearly, slowly on ill-conditioned chains, so it gets 5e-5 (still within the 1e-4 the
// tests demand).
inline Options options_for(Solver s) {
  Options o;
  o.max_iterations = s == Solver::JacobianTranspose ? 5000 : 1000;
  if (s == Solver::JacobianTranspose) {
    o.tolerance = 5e-5f;
    o.stall_iterations = 50;  // its progress is slow but steady: a short stall window would end it early
  }
  return o;
}

}  // namespace ik_test

// A solve with a reused workspace allocates nothing: a counting global operator new proves it.
#include "anim/ik/ik.hpp"

#include <gtest/gtest.h>

#include "../support/count_allocations.hpp"

using glskin_test::g_allocations;

namespace {

using namespace glskin;
using namespace glskin::anim::ik;

TEST(NoAlloc, SolvesAllocateNothingAfterTheFirst) {
  const int n = 8;
  Chain chain;
  std::vector<scene::Transform> local(n);
  for (int i = 0; i < n; ++i) {
    chain.nodes.push_back(i);
    local[i].translation = glm::vec3(0.0f, i > 0 ? 0.5f : 0.0f, 0.0f);
    local[i].rotation = glm::angleAxis(0.2f, glm::normalize(glm::vec3(1.0f, 0.3f * i, 0.5f)));
  }
  chain.limits.assign(n, JointLimit{});
  chain.limits[3] = hinge_limit(local[3].rotation, glm::vec3(1, 0, 0), -1.0f, 1.0f);
  chain.limits[5] = cone_twist_limit(local[5].rotation, glm::vec3(0, 1, 0), 0.8f, -0.5f, 0.5f);
  const std::vector<scene::Transform> start = local;
  Workspace ws;
  Target t{glm::vec3(1.0f, 1.5f, 0.5f), true, glm::angleAxis(0.5f, glm::vec3(0, 0, 1)), true,
           glm::vec3(0, 0, 5)};
  Options o;
  o.weight = 0.7f;
  for (Solver s : {Solver::Ccd, Solver::Fabrik, Solver::JacobianTranspose, Solver::JacobianPseudoInverse,
                   Solver::JacobianDls}) {
    local = start;
    solve_chain(chain, local, glm::mat4(1.0f), t, s, o, ws);  // warm-up: the workspace grows
    local = start;                                            // same size: copy-assignment reuses the storage
    const size_t before = g_allocations;
    const Result r = solve_chain(chain, local, glm::mat4(1.0f), t, s, o, ws);
    EXPECT_EQ(g_allocations.load(), before) << solver_name(s);
    EXPECT_GT(r.iterations, 0);
  }
}

TEST(NoAlloc, TwoBoneAllocatesNothing) {
  Chain chain;
  chain.nodes = {0, 1, 2};
  chain.limits.assign(3, JointLimit{});
  chain.limits[1] = hinge_limit(glm::quat(1, 0, 0, 0), glm::vec3(0, 0, 1), 0.0f, 2.5f);
  std::vector<scene::Transform> local(3);
  local[1].translation = local[2].translation = glm::vec3(0.0f, 1.0f, 0.0f);
  const std::vector<scene::Transform> start = local;
  Workspace ws;
  Target t{glm::vec3(0.5f, 1.0f, 0.3f)};
  t.has_pole = true;
  t.pole = glm::vec3(0.0f, 0.0f, 4.0f);
  solve_chain(chain, local, glm::mat4(1.0f), t, Solver::TwoBone, Options{}, ws);
  local = start;
  const size_t before = g_allocations;
  const Result r = solve_chain(chain, local, glm::mat4(1.0f), t, Solver::TwoBone, Options{}, ws);
  EXPECT_EQ(g_allocations.load(), before);
  EXPECT_TRUE(r.reached);
}

}  // namespace

// Time and iterations per solve for each IK solver on chains of 2, 3, 5 and 20 joints (the two-bone
// solver on its three-joint chain; a 2-joint chain is one bone, which only aims). Every solve starts from the
// same bent rest pose and aims at a reachable target (the tip of another pose of the same chain); the
// workspace is reused, so a solve allocates nothing. Counters: `iterations` per solve, `reached` the fraction
// that reached 1e-5 of the chain length.
#include "anim/ik/ik.hpp"

#include <benchmark/benchmark.h>
#include <glm/gtc/matrix_transform.hpp>

#include <vector>

namespace {

using namespace glskin;
using namespace glskin::anim::ik;

struct Setup {
  Chain chain;
  std::vector<scene::Transform> rest;
  glm::vec3 target{0.0f};
};

// A gently curled chain of `joints` joints, total length 1, and a target from a different curl.
Setup make_setup(int joints) {
  Setup s;
  const float bone = 1.0f / static_cast<float>(joints - 1);
  auto curl = [&](float a, float b) {
    std::vector<scene::Transform> l(joints);
    for (int i = 0; i < joints; ++i) {
      l[i].translation = glm::vec3(0.0f, i > 0 ? bone : 0.0f, 0.0f);
      l[i].rotation =
          glm::angleAxis(a / joints, glm::vec3(0, 0, 1)) * glm::angleAxis(b / joints, glm::vec3(1, 0, 0));
    }
    return l;
  };
  for (int i = 0; i < joints; ++i) s.chain.nodes.push_back(i);
  s.chain.limits.assign(joints, JointLimit{});
  s.rest = curl(0.6f, 0.2f);
  std::vector<glm::mat4> world;
  chain_world(s.chain, curl(-1.8f, 1.0f), glm::mat4(1.0f), world);
  s.target = glm::vec3(world.back()[3]);
  return s;
}

void bench_solver(benchmark::State& state, Solver solver) {
  // Chain sizes in joints: 2 (one bone), 5, 20; the two-bone solver needs exactly 3.
  const int joints = solver == Solver::TwoBone ? 3 : static_cast<int>(state.range(0));
  const Setup s = make_setup(joints);
  std::vector<scene::Transform> local = s.rest;
  Workspace ws;
  Options o;
  o.max_iterations = solver == Solver::JacobianTranspose ? 5000 : 1000;
  long iterations = 0, reached = 0, solves = 0;
  for (auto _ : state) {
    local = s.rest;
    const Result r = solve_chain(s.chain, local, glm::mat4(1.0f), Target{s.target}, solver, o, ws);
    benchmark::DoNotOptimize(local.data());
    iterations += r.iterations;
    reached += r.reached ? 1 : 0;
    ++solves;
  }
  state.counters["iterations"] = static_cast<double>(iterations) / static_cast<double>(solves);
  state.counters["reached"] = static_cast<double>(reached) / static_cast<double>(solves);
}

}  // namespace

static void chain_sizes(benchmark::internal::Benchmark* b) {
  for (int joints : {2, 3, 5, 20}) b->Arg(joints);
  b->Unit(benchmark::kMicrosecond);
}

BENCHMARK_CAPTURE(bench_solver, two_bone, Solver::TwoBone)->Arg(3)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(bench_solver, ccd, Solver::Ccd)->Apply(chain_sizes);
BENCHMARK_CAPTURE(bench_solver, fabrik, Solver::Fabrik)->Apply(chain_sizes);
BENCHMARK_CAPTURE(bench_solver, jacobian_transpose, Solver::JacobianTranspose)->Apply(chain_sizes);
BENCHMARK_CAPTURE(bench_solver, jacobian_pinv, Solver::JacobianPseudoInverse)->Apply(chain_sizes);
BENCHMARK_CAPTURE(bench_solver, jacobian_dls, Solver::JacobianDls)->Apply(chain_sizes);

BENCHMARK_MAIN();

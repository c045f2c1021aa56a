// Google Benchmark: ns per frame of the evaluator phases and of CPU skinning on the generated rig
// (bench/rig.hpp). items_per_second counts joints (or vertices), so 1e9 / it is ns per joint.
#include "anim/evaluator.hpp"
#include "rig.hpp"
#include "skin/dqs.hpp"
#include "skin/lbs.hpp"

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

using namespace glskin;

constexpr int kJoints = 64;
constexpr int kVertices = 2000;

const scene::Asset& rig() {
  static const scene::Asset asset = bench::generated_rig(kJoints, 4.0f, kVertices);
  return asset;
}

template <typename Step>
void run_frames(benchmark::State& state, Step step, int units) {
  anim::Evaluator ev(rig());
  ev.evaluate(0, 0.0f);
  int frame = 0;
  uint32_t lcg = 7u;
  for (auto _ : state) {
    step(ev, frame++, lcg);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * units);
}

float forward(int frame) {
  return std::fmod(static_cast<float>(frame) / 60.0f, 4.0f);
}

void BM_Frame(benchmark::State& s) {
  run_frames(
      s, [](anim::Evaluator& ev, int f, uint32_t&) { ev.evaluate(0, forward(f)); }, kJoints);
}
void BM_Seek(benchmark::State& s) {
  run_frames(
      s,
      [](anim::Evaluator& ev, int, uint32_t& lcg) {
        lcg = lcg * 1664525u + 1013904223u;
        ev.evaluate(0, 4.0f * static_cast<float>(lcg >> 8) / 16777216.0f);
      },
      kJoints);
}
void BM_Sample(benchmark::State& s) {
  run_frames(
      s, [](anim::Evaluator& ev, int f, uint32_t&) { ev.sample_local(0, forward(f)); }, kJoints);
}
void BM_Hierarchy(benchmark::State& s) {
  run_frames(
      s, [](anim::Evaluator& ev, int, uint32_t&) { ev.update_world(); }, kJoints);
}
void BM_Palette(benchmark::State& s) {
  run_frames(
      s, [](anim::Evaluator& ev, int, uint32_t&) { ev.update_palettes(); }, kJoints);
}

template <bool kDqs>
void BM_Skin(benchmark::State& state) {
  anim::Evaluator ev(rig());
  const anim::Pose& pose = ev.evaluate(0, 0.7f);
  const scene::Primitive& prim = rig().meshes[0].primitives[0];
  std::vector<glm::vec3> positions, normals;
  for (auto _ : state) {
    if (kDqs) {
      skin::skin_primitive_dqs(prim, pose.palettes[0], {}, positions, &normals);
    } else {
      skin::skin_primitive(prim, pose.palettes[0], {}, positions, &normals);
    }
    benchmark::DoNotOptimize(positions.data());
  }
  state.SetItemsProcessed(state.iterations() * kVertices);
}

BENCHMARK(BM_Frame);
BENCHMARK(BM_Seek);
BENCHMARK(BM_Sample);
BENCHMARK(BM_Hierarchy);
BENCHMARK(BM_Palette);
BENCHMARK(BM_Skin<false>)->Name("BM_SkinLbs");
BENCHMARK(BM_Skin<true>)->Name("BM_SkinDqs");

}  // namespace

BENCHMARK_MAIN();

// evaluate() allocates nothing after the constructor: a counting global operator new proves it.
#include "anim/evaluator.hpp"
#include "scene/hierarchy.hpp"

#include <gtest/gtest.h>

#include "../support/count_allocations.hpp"

#include <vector>

using glskin_test::g_allocations;

namespace {

using namespace glskin;

scene::Sampler make(std::vector<float> times, std::vector<float> values, int components,
                    scene::Interpolation mode) {
  scene::Sampler s;
  s.times = std::move(times);
  s.values = std::move(values);
  s.components = components;
  s.interpolation = mode;
  return s;
}

// A chain of joints with every channel kind and interpolation mode, a skin and a morphed mesh.
scene::Asset busy_asset() {
  scene::Asset asset;
  asset.nodes.resize(6);
  for (int n = 0; n < 4; ++n) asset.nodes[n].children = {n + 1};
  asset.nodes[5].mesh = 0;
  asset.nodes[5].skin = 0;
  asset.nodes[2].has_matrix = true;
  asset.meshes.resize(1);
  asset.meshes[0].primitives.resize(1);
  asset.meshes[0].primitives[0].targets.resize(3);
  scene::Skin skin;
  skin.joints = {0, 1, 2, 3, 4};
  skin.inverse_bind_matrices.assign(5, glm::mat4(1.0f));
  asset.skins.push_back(skin);
  for (scene::Interpolation mode :
       {scene::Interpolation::Step, scene::Interpolation::Linear, scene::Interpolation::CubicSpline}) {
    const int per_key = mode == scene::Interpolation::CubicSpline ? 3 : 1;
    scene::Animation a;
    const std::vector<float> times = {0, 0.3f, 0.5f, 1.5f, 2};
    std::vector<float> t3, r4, w3;
    for (size_t k = 0; k < times.size() * per_key; ++k) {
      for (float v : {0.1f * k, 1.0f, 2.0f}) t3.push_back(v);
      for (float v : {0.0f, 0.0f, std::sin(0.2f * k), std::cos(0.2f * k)}) r4.push_back(v);
      for (float v : {0.5f, 0.1f * k, 0.0f}) w3.push_back(v);
    }
    a.samplers = {make(times, t3, 3, mode), make(times, r4, 4, mode), make(times, w3, 3, mode)};
    for (int n = 0; n < 5; ++n) {
      a.channels.push_back({0, n, scene::TargetPath::Translation});
      a.channels.push_back({1, n, scene::TargetPath::Rotation});
      a.channels.push_back({0, n, scene::TargetPath::Scale});
    }
    a.channels.push_back({2, 5, scene::TargetPath::Weights});
    a.duration = 2;
    asset.animations.push_back(a);
  }
  EXPECT_EQ(scene::compute_hierarchy(asset), "");
  return asset;
}

TEST(NoAlloc, TheCounterSeesAllocations) {
  const size_t before = g_allocations;
  std::vector<int>* v = new std::vector<int>(10);
  delete v;
  EXPECT_EQ(g_allocations - before, 2u);
}

TEST(NoAlloc, EvaluateAllocatesNothingAfterTheConstructor) {
  const scene::Asset asset = busy_asset();
  anim::Evaluator ev(asset);
  float checksum = 0.0f;
  const std::vector<scene::Transform> other(asset.nodes.size());

  const size_t before = g_allocations;
  for (int animation : {-1, 0, 1, 2, 1, -1, 5}) {
    for (float t = -0.5f; t < 2.5f; t += 0.01f) checksum += ev.evaluate(animation, t).palettes[0][4][3].x;
    for (float t : {1.9f, 0.1f, 1.0f, 0.0f}) checksum += ev.evaluate(animation, t).world[5][3].y;  // seeks
  }
  for (float t : {0.1f, 1.2f, 0.4f}) {
    ev.sample_local(1, t);
    ev.mutable_pose().local[1].translation.x += 1.0f;
    checksum += ev.finish().world[5][3].x;
    checksum += ev.finish_from(other).palettes[0][4][3].y;
  }
  const size_t during = g_allocations - before;

  EXPECT_EQ(during, 0u);
  EXPECT_TRUE(std::isfinite(checksum));
}

}  // namespace

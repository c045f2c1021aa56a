// Blending cost on a generated rig: 64 joints in a branching tree, up to 8 clips that animate every
// joint's translation, rotation and scale (LINEAR, 31 keys). The figure that matters is blend_poses'
// "per_joint_layer" counter: the time of one joint of one layer.
#include "anim/blend/blend.hpp"
#include "anim/blend/blend_evaluator.hpp"
#include "anim/blend/finish_pose.hpp"
#include "anim/blend/local_sampler.hpp"
#include "anim/evaluator.hpp"
#include "scene/hierarchy.hpp"

#include <benchmark/benchmark.h>

#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <vector>

namespace {

using namespace glskin;

constexpr int kJoints = 64;
constexpr int kClips = 8;
constexpr int kKeys = 31;

scene::Asset generated_rig() {
  scene::Asset asset;
  asset.nodes.resize(kJoints);
  for (int n = 1; n < kJoints; ++n) asset.nodes[(n - 1) / 3].children.push_back(n);  // three children each
  for (int n = 0; n < kJoints; ++n) {
    asset.nodes[n].name = "joint" + std::to_string(n);
    asset.nodes[n].rest.translation = {0.0f, 0.2f, 0.05f * (n % 3)};
  }
  scene::Skin skin;
  for (int n = 0; n < kJoints; ++n) skin.joints.push_back(n);
  skin.inverse_bind_matrices.assign(kJoints, glm::mat4(1.0f));
  asset.skins.push_back(skin);
  for (int c = 0; c < kClips; ++c) {
    scene::Animation a;
    a.name = "clip" + std::to_string(c);
    const float duration = 0.8f + 0.1f * c;
    for (int n = 0; n < kJoints; ++n) {
      scene::Sampler t, r, s;
      for (scene::Sampler* x : {&t, &r, &s}) x->interpolation = scene::Interpolation::Linear;
      t.components = s.components = 3;
      r.components = 4;
      for (int k = 0; k < kKeys; ++k) {
        const float u = static_cast<float>(k) / (kKeys - 1);
        const float phase = 6.2831853f * u + 0.1f * n + c;
        for (scene::Sampler* x : {&t, &r, &s}) x->times.push_back(u * duration);
        t.values.insert(t.values.end(), {0.01f * std::sin(phase), 0.2f, 0.02f * std::cos(phase)});
        const glm::quat q =
            glm::angleAxis(0.5f * std::sin(phase), glm::normalize(glm::vec3(1, 0.3f * c, 0.2f)));
        r.values.insert(r.values.end(), {q.x, q.y, q.z, q.w});
        s.values.insert(s.values.end(), {1.0f, 1.0f + 0.05f * std::sin(phase), 1.0f});
      }
      const int base = static_cast<int>(a.samplers.size());
      a.samplers.insert(a.samplers.end(), {t, r, s});
      a.channels.push_back({base, n, scene::TargetPath::Translation});
      a.channels.push_back({base + 1, n, scene::TargetPath::Rotation});
      a.channels.push_back({base + 2, n, scene::TargetPath::Scale});
    }
    a.duration = duration;
    asset.animations.push_back(std::move(a));
  }
  scene::compute_hierarchy(asset);
  return asset;
}

const scene::Asset& rig() {
  static const scene::Asset asset = generated_rig();
  return asset;
}

// blend_poses alone on pre-sampled poses: state.range(0) layers, all weights in play.
void BM_BlendPoses(benchmark::State& state) {
  const int layers = static_cast<int>(state.range(0));
  std::vector<std::vector<scene::Transform>> poses(layers);
  std::vector<anim::BlendLayer> blend(layers);
  for (int i = 0; i < layers; ++i) {
    anim::LocalSampler s(rig(), i);
    s.sample(0.37f, poses[i]);
    blend[i] = {poses[i], 1.0f + i, {}};
  }
  std::vector<scene::Transform> out(kJoints);
  for (auto _ : state) {
    anim::blend_poses(blend, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.counters["per_joint_layer"] =
      benchmark::Counter(static_cast<double>(kJoints) * layers,
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_BlendPoses)->Arg(2)->Arg(4)->Arg(8);

// Sampling one clip into a local pose, forward playback at 60 Hz (cursors hit).
void BM_SampleLocalPose(benchmark::State& state) {
  anim::LocalSampler s(rig(), 0);
  std::vector<scene::Transform> out;
  float t = 0.0f;
  for (auto _ : state) {
    s.sample(t, out);
    t += 1.0f / 60.0f;
    if (t > rig().animations[0].duration) t = 0.0f;
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["per_joint"] = benchmark::Counter(
      kJoints, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SampleLocalPose);

// The Evaluator's sampling half on the same clip, for comparison with LocalSampler.
void BM_EvaluatorSampleLocal(benchmark::State& state) {
  anim::Evaluator ev(rig());
  float t = 0.0f;
  for (auto _ : state) {
    ev.sample_local(0, t);
    t += 1.0f / 60.0f;
    if (t > rig().animations[0].duration) t = 0.0f;
    benchmark::DoNotOptimize(ev.pose().local.data());
  }
  state.counters["per_joint"] = benchmark::Counter(
      kJoints, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_EvaluatorSampleLocal);

void BM_FinishPose(benchmark::State& state) {
  anim::LocalSampler s(rig(), 0);
  std::vector<scene::Transform> local;
  s.sample(0.3f, local);
  anim::Pose pose;
  anim::finish_pose(rig(), local, pose);
  for (auto _ : state) {
    anim::finish_pose(rig(), local, pose);
    benchmark::DoNotOptimize(pose.palettes[0].data());
  }
  state.counters["per_joint"] = benchmark::Counter(
      kJoints, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_FinishPose);

// The Evaluator's own world/palette pass on the same local pose, for comparison with finish_pose.
void BM_EvaluatorFinishFrom(benchmark::State& state) {
  anim::LocalSampler s(rig(), 0);
  std::vector<scene::Transform> local;
  s.sample(0.3f, local);
  anim::Evaluator ev(rig());
  for (auto _ : state) benchmark::DoNotOptimize(ev.finish_from(local).palettes[0].data());
  state.counters["per_joint"] = benchmark::Counter(
      kJoints, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_EvaluatorFinishFrom);

// A whole frame as the CLI runs it: a synced cross-fade with root motion, sampling, blend, world,
// palettes.
void BM_CrossFadeFrame(benchmark::State& state) {
  anim::BlendOptions options;
  options.has_crossfade = true;
  options.crossfade = {0, 1, 0.0f, 1e6f, true};  // always mid-fade
  anim::BlendEvaluator ev;
  if (!ev.init(rig(), options).empty()) state.SkipWithError("init failed");
  float t = 0.0f;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ev.evaluate(t).palettes[0].data());
    t += 1.0f / 60.0f;
    if (t > 100.0f) t = 0.0f;
  }
}
BENCHMARK(BM_CrossFadeFrame);

}  // namespace

BENCHMARK_MAIN();

// A small robot built by hand for the blend tests: hips with two legs, a spine, a shoulder and a hand,
// one skin over all joints, and four clips ("walk", "run", "wave", "turn").
#pragma once

#include "scene/asset.hpp"
#include "scene/hierarchy.hpp"

#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace blend_test {

using namespace glskin;

// Node indices of the robot.
enum : int { kHips, kSpine, kShoulder, kHand, kLegL, kLegR, kBody, kNodeCount };
// Clip indices.
enum : int { kWalk, kRun, kWave, kTurn };

inline constexpr float kWalkDuration = 1.0f, kWalkStride = 1.2f;  // metres per loop along +Z
inline constexpr float kRunDuration = 0.6f, kRunStride = 1.8f;
inline constexpr float kWaveDuration = 2.0f;
inline constexpr float kTurnDuration = 1.0f;
inline constexpr float kHipHeight = 1.0f;

inline float deg(float d) {
  return d * std::numbers::pi_v<float> / 180.0f;
}

inline glm::quat axis_angle(const glm::vec3& axis, float radians) {
  return glm::angleAxis(radians, axis);
}

inline scene::Sampler linear(std::vector<float> times, std::vector<float> values, int components) {
  scene::Sampler s;
  s.times = std::move(times);
  s.values = std::move(values);
  s.components = components;
  s.interpolation = scene::Interpolation::Linear;
  return s;
}

// Rotation keys about `axis` as glTF (x, y, z, w) values.
inline std::vector<float> rotation_keys(const glm::vec3& axis, const std::vector<float>& degrees) {
  std::vector<float> v;
  for (float d : degrees) {
    const glm::quat q = axis_angle(axis, deg(d));
    v.insert(v.end(), {q.x, q.y, q.z, q.w});
  }
  return v;
}

inline void add_channel(scene::Animation& a, scene::Sampler s, int node, scene::TargetPath path) {
  a.samplers.push_back(std::move(s));
  a.channels.push_back({static_cast<int>(a.samplers.size()) - 1, node, path});
}

// A gait: the hips go forward by `stride` over `duration` (bobbing), the legs swing ±swing degrees.
inline scene::Animation gait(const std::string& name, float duration, float stride, float swing) {
  scene::Animation a;
  a.name = name;
  const float d = duration;
  const std::vector<float> times = {0, 0.25f * d, 0.5f * d, 0.75f * d, d};
  std::vector<float> hips;
  for (int k = 0; k < 5; ++k)
    hips.insert(hips.end(), {0.0f, kHipHeight + (k % 2 ? 0.05f : 0.0f), stride * k / 4});
  add_channel(a, linear(times, hips, 3), kHips, scene::TargetPath::Translation);
  add_channel(a, linear(times, rotation_keys({1, 0, 0}, {0, swing, 0, -swing, 0}), 4), kLegL,
              scene::TargetPath::Rotation);
  add_channel(a, linear(times, rotation_keys({1, 0, 0}, {0, -swing, 0, swing, 0}), 4), kLegR,
              scene::TargetPath::Rotation);
  a.start = 0;
  a.duration = d;
  return a;
}

inline scene::Asset robot() {
  scene::Asset asset;
  asset.nodes.resize(kNodeCount);
  const char* names[] = {"hips", "spine", "shoulder", "hand", "leg_l", "leg_r", "body"};
  for (int n = 0; n < kNodeCount; ++n) asset.nodes[n].name = names[n];
  asset.nodes[kHips].children = {kSpine, kLegL, kLegR};
  asset.nodes[kSpine].children = {kShoulder};
  asset.nodes[kShoulder].children = {kHand};
  asset.nodes[kHips].rest.translation = {0, kHipHeight, 0};
  asset.nodes[kSpine].rest.translation = {0, 0.5f, 0};
  asset.nodes[kShoulder].rest.translation = {0.3f, 0.3f, 0};
  asset.nodes[kShoulder].rest.rotation = axis_angle({0, 0, 1}, deg(-80));
  asset.nodes[kHand].rest.translation = {0, 0.5f, 0};
  asset.nodes[kLegL].rest.translation = {0.15f, 0, 0};
  asset.nodes[kLegL].rest.rotation = axis_angle({0, 0, 1}, deg(180));
  asset.nodes[kLegR].rest.translation = {-0.15f, 0, 0};
  asset.nodes[kLegR].rest.rotation = axis_angle({0, 0, 1}, deg(180));
  asset.nodes[kLegR].rest.scale = {1, 1.1f, 1};
  asset.nodes[kBody].mesh = 0;
  asset.nodes[kBody].skin = 0;
  asset.meshes.resize(1);
  asset.meshes[0].primitives.resize(1);
  asset.scenes.push_back({"robot", {kHips, kBody}});

  scene::Animation walk = gait("walk", kWalkDuration, kWalkStride, 30);
  scene::Animation run = gait("run", kRunDuration, kRunStride, 60);
  // Keep the run's spine leaning forward, so walk and run differ on a joint the walk does not drive.
  add_channel(run, linear({0, kRunDuration}, rotation_keys({1, 0, 0}, {15, 15}), 4), kSpine,
              scene::TargetPath::Rotation);

  scene::Animation wave;
  wave.name = "wave";
  add_channel(wave, linear({0, 0.5f, 1.0f, 1.5f, 2.0f}, rotation_keys({0, 0, 1}, {-80, 60, 90, 60, -80}), 4),
              kShoulder, scene::TargetPath::Rotation);
  add_channel(wave, linear({0, 1, 2}, rotation_keys({0, 0, 1}, {0, 40, 0}), 4), kHand,
              scene::TargetPath::Rotation);
  wave.duration = kWaveDuration;

  // A quarter turn while walking a quarter circle of radius 1: heading θ from 0 to 90° about +Y, so
  // forward (+Z) turns towards +X and the hips follow (1 - cos θ, h, sin θ).
  scene::Animation turn;
  turn.name = "turn";
  std::vector<float> times, hips, yaws;
  for (int k = 0; k <= 8; ++k) {
    const float a = deg(90.0f) * k / 8;
    times.push_back(kTurnDuration * k / 8);
    hips.insert(hips.end(), {1.0f - std::cos(a), kHipHeight, std::sin(a)});
    yaws.push_back(90.0f * k / 8);
  }
  add_channel(turn, linear(times, hips, 3), kHips, scene::TargetPath::Translation);
  add_channel(turn, linear(times, rotation_keys({0, 1, 0}, yaws), 4), kHips, scene::TargetPath::Rotation);
  turn.duration = kTurnDuration;

  asset.animations = {walk, run, wave, turn};

  scene::Skin skin;
  skin.joints = {kHips, kSpine, kShoulder, kHand, kLegL, kLegR};
  skin.skeleton = kHips;
  asset.skins.push_back(skin);
  scene::compute_hierarchy(asset);
  // Inverse binds from the rest world matrices.
  std::vector<glm::mat4> world(kNodeCount);
  for (int n : asset.node_order) {
    const int p = asset.nodes[n].parent;
    world[n] = (p >= 0 ? world[p] : glm::mat4(1.0f)) * asset.nodes[n].rest.matrix();
  }
  for (int j : asset.skins[0].joints) asset.skins[0].inverse_bind_matrices.push_back(glm::inverse(world[j]));
  return asset;
}

}  // namespace blend_test

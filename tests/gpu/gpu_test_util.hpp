// Shared helpers for the GPU tests: a real headless context, hand-built assets, sRGB by formula.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "anim/pose.hpp"
#include "context/context.hpp"
#include "gpu/gl_api.hpp"
#include "scene/asset.hpp"
#include "scene/hierarchy.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace glskin::gpu::test {

// A context and a loaded function table, current on this thread for the whole test binary.
struct Gpu {
  std::unique_ptr<context::Context> context;
  GlApi gl;
  std::string error;
};

inline Gpu& gpu(context::Backend backend = context::Backend::Auto) {
  static Gpu instance = [backend] {
    Gpu g;
    g.context = context::create_headless(backend, &g.error);
    if (g.context) {
      g.error = load_gl_api(g.gl, reinterpret_cast<ProcLoader>(g.context->proc_loader()));
    }
    return g;
  }();
  return instance;
}

// The exact sRGB encoding (IEC 61966-2-1) of a linear value, as an 8-bit value (round to nearest).
inline int srgb_byte(float linear) {
  const double c = std::fmin(std::fmax(linear, 0.0), 1.0);
  const double encoded = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
  return static_cast<int>(std::lround(encoded * 255.0));
}

// The exact sRGB decoding of an 8-bit value.
inline float srgb_decode(int byte) {
  const double c = byte / 255.0;
  return static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

struct Rgba {
  int r, g, b, a;
};

inline Rgba pixel(const std::vector<uint8_t>& image, int width, int x, int y) {
  const size_t i = (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * 4;
  return {image[i], image[i + 1], image[i + 2], image[i + 3]};
}

// An axis-aligned quad in the z = 0 plane, [-h, h]^2, facing +Z (counter-clockwise from +Z), with
// texcoords v = 0 at the top (glTF).
inline scene::Primitive quad(float h = 0.5f) {
  scene::Primitive p;
  p.positions = {{-h, -h, 0}, {h, -h, 0}, {h, h, 0}, {-h, h, 0}};
  p.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  p.texcoords0 = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
  p.indices = {0, 1, 2, 0, 2, 3};
  return p;
}

// One node (index 0) holding mesh 0 made of `primitive`, in one scene, with material 0.
inline scene::Asset single_node_asset(const scene::Primitive& primitive, const scene::Material& material) {
  scene::Asset asset;
  scene::Mesh mesh;
  mesh.primitives.push_back(primitive);
  mesh.primitives.back().material = 0;
  asset.meshes.push_back(mesh);
  asset.materials.push_back(material);
  scene::Node node;
  node.mesh = 0;
  asset.nodes.push_back(node);
  asset.scenes.push_back({"scene", {0}});
  EXPECT_EQ(scene::compute_hierarchy(asset), "");
  return asset;
}

inline anim::Pose pose_with_world(const scene::Asset& asset, const glm::mat4& world) {
  anim::Pose pose;
  pose.local.resize(asset.nodes.size());
  pose.world.assign(asset.nodes.size(), world);
  pose.palettes.resize(asset.skins.size());
  return pose;
}

// A tube along +Y from y = 0 to 2 (radius 0.25, 24 sides, 17 rings), skinned to two joints: node 1
// at the origin and its child node 2 at y = 1. Weights blend linearly from joint 0 to joint 1 between
// y = 0.6 and 1.4, and every vertex carries 4 influence slots (the last two with weight 0).
inline scene::Asset two_joint_tube() {
  constexpr int kSides = 24;
  constexpr int kRings = 17;
  scene::Primitive p;
  for (int r = 0; r < kRings; ++r) {
    const float y = 2.0f * static_cast<float>(r) / (kRings - 1);
    const float w1 = std::fmin(std::fmax((y - 0.6f) / 0.8f, 0.0f), 1.0f);
    for (int s = 0; s < kSides; ++s) {
      const float a = 2.0f * 3.14159265f * static_cast<float>(s) / kSides;
      p.positions.emplace_back(0.25f * std::cos(a), y, -0.25f * std::sin(a));
      p.normals.emplace_back(std::cos(a), 0.0f, -std::sin(a));
      p.joints0.emplace_back(0, 1, 0, 0);
      p.weights0.emplace_back(1.0f - w1, w1, 0.0f, 0.0f);
    }
  }
  // Counter-clockwise seen from outside.
  for (int r = 0; r + 1 < kRings; ++r) {
    for (int s = 0; s < kSides; ++s) {
      const uint32_t a = r * kSides + s, b = r * kSides + (s + 1) % kSides;
      const uint32_t c = a + kSides, d = b + kSides;
      p.indices.insert(p.indices.end(), {a, b, d, a, d, c});
    }
  }
  scene::Material material;
  material.base_color_factor = {0.9f, 0.45f, 0.15f, 1.0f};
  scene::Asset asset = single_node_asset(p, material);
  asset.nodes[0].skin = 0;
  scene::Node root, tip;
  root.children = {2};
  tip.rest.translation = {0, 1, 0};
  asset.nodes.push_back(root);
  asset.nodes.push_back(tip);
  asset.scenes[0].roots = {0, 1};
  scene::Skin skin;
  skin.joints = {1, 2};
  skin.inverse_bind_matrices = {glm::mat4(1.0f), glm::translate(glm::mat4(1.0f), glm::vec3(0, -1, 0))};
  asset.skins.push_back(skin);
  EXPECT_EQ(scene::compute_hierarchy(asset), "");
  return asset;
}

// The tube's pose with joint 1 bent by `degrees` about +Z: world and palettes by hand.
inline anim::Pose bent_pose(const scene::Asset& asset, float degrees) {
  anim::Pose pose = pose_with_world(asset, glm::mat4(1.0f));
  pose.world[2] = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0)), glm::radians(degrees),
                              glm::vec3(0, 0, 1));
  pose.palettes[0] = {pose.world[1] * asset.skins[0].inverse_bind_matrices[0],
                      pose.world[2] * asset.skins[0].inverse_bind_matrices[1]};
  return pose;
}

}  // namespace glskin::gpu::test

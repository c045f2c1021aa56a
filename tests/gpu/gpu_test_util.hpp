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

}  // namespace glskin::gpu::test

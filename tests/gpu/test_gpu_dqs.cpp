// skin.vert's dual quaternion path (transform feedback) against the CPU reference skin::skin_primitive_dqs,
// on EGL and on OSMesa in turn: the twisted cylinder, and a primitive mixing rigid and scaled joints
// (the per-vertex LBS fallback).
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <memory>
#include <string>
#include <vector>

#include "../skin/twist_cylinder.hpp"
#include "context/context.hpp"
#include "gpu/skin_capture.hpp"
#include "skin/dqs.hpp"
#include "skin/lbs.hpp"

namespace glskin::gpu {
namespace {

scene::Primitive mixed_primitive() {
  scene::Primitive p;
  for (int v = 0; v < 24; ++v) {
    const float t = static_cast<float>(v);
    p.positions.emplace_back(std::sin(t) * 2.0f, t * 0.25f - 1.0f, std::cos(1.3f * t));
    p.normals.push_back(glm::normalize(glm::vec3(std::cos(t), 0.5f, std::sin(2.0f * t))));
    p.joints0.emplace_back(v % 5, (v + 1) % 5, (v + 3) % 5, (v + 2) % 5);
    glm::vec4 w(1.0f + t, 2.0f + std::fmod(3.0f * t, 5.0f), v % 3 == 0 ? 0.0f : 0.5f, 1.5f);
    p.weights0.push_back(w / (w.x + w.y + w.z + w.w));
  }
  return p;
}

std::vector<glm::mat4> mixed_palette(bool with_scale) {
  const glm::mat4 i(1.0f);
  return {glm::translate(i, glm::vec3(1, 2, 3)), glm::rotate(i, 2.7f, glm::normalize(glm::vec3(1, 1, 0))),
          glm::rotate(glm::translate(i, glm::vec3(-2, 0.5f, 1)), -2.9f, glm::vec3(0, 0, 1)),
          glm::rotate(glm::translate(i, glm::vec3(0, -3, 0)), -2.4f, glm::vec3(0, 1, 0)),
          with_scale ? glm::scale(i, glm::vec3(1.5f, 1, 1)) : glm::rotate(i, 3.1f, glm::vec3(0, 0.6f, 0.8f))};
}

// Runs every comparison with `backend`'s own context; returns "" or the reason there was no context.
void compare_on(context::Backend backend, const char* name) {
  std::string error;
  std::unique_ptr<context::Context> context = context::create_headless(backend, &error);
  ASSERT_NE(context, nullptr) << name << ": " << error;
  GlApi gl;
  ASSERT_EQ(load_gl_api(gl, reinterpret_cast<ProcLoader>(context->proc_loader())), "") << name;

  struct Case {
    scene::Primitive prim;
    std::vector<glm::mat4> palette;
    const char* what;
  };
  std::vector<Case> cases;
  for (float degrees : {0.0f, 60.0f, 120.0f, 180.0f})
    cases.push_back({test::twist_cylinder(), test::twist_palette(degrees), "twist"});
  cases.push_back({mixed_primitive(), mixed_palette(false), "rigid mix"});
  cases.push_back({mixed_primitive(), mixed_palette(true), "scaled mix"});

  for (const Case& c : cases) {
    std::vector<glm::vec3> cpu, cpu_n, gpu, gpu_n;
    skin::skin_primitive_dqs(c.prim, c.palette, {}, cpu, &cpu_n);
    ASSERT_EQ(
        capture_skinned_positions(gl, c.prim, c.palette, gpu, &gpu_n, glm::mat4(1.0f), {}, Skinning::Dqs),
        "");
    ASSERT_EQ(gpu.size(), cpu.size());
    float worst = 0.0f, worst_n = 0.0f;
    for (size_t v = 0; v < cpu.size(); ++v) {
      worst = std::max(worst, glm::length(gpu[v] - cpu[v]));
      // The shader's normals are unnormalized (the fragment shader normalizes): compare directions.
      const float len = glm::length(gpu_n[v]);
      if (len > 0.0f) worst_n = std::max(worst_n, glm::length(gpu_n[v] / len - cpu_n[v]));
    }
    // float32 on both sides, values ~5: a few 1e-6 relative, plus the matrix → quaternion round trip.
    EXPECT_LT(worst, 2e-4f) << name << " " << c.what;
    EXPECT_LT(worst_n, 2e-4f) << name << " " << c.what;
  }
  // LBS through the same capture still collapses the twist's middle at 180°: the switch switches.
  std::vector<glm::vec3> lbs;
  ASSERT_EQ(capture_skinned_positions(gl, test::twist_cylinder(), test::twist_palette(180.0f), lbs), "");
  EXPECT_LT(test::ring_radius(lbs, test::kTwistRings / 2), 1e-3f) << name;
  std::vector<glm::vec3> dqs;
  ASSERT_EQ(capture_skinned_positions(gl, test::twist_cylinder(), test::twist_palette(180.0f), dqs, nullptr,
                                      glm::mat4(1.0f), {}, Skinning::Dqs),
            "");
  EXPECT_NEAR(test::ring_radius(dqs, test::kTwistRings / 2), test::kTwistRadius, 0.01f * test::kTwistRadius);
}

TEST(GpuDqs, MatchesTheCpuReferenceOnEgl) {
  compare_on(context::Backend::Egl, "EGL");
}

TEST(GpuDqs, MatchesTheCpuReferenceOnOsMesa) {
  compare_on(context::Backend::OsMesa, "OSMesa");
}

TEST(GpuDqs, ParseSkinning) {
  Skinning s = Skinning::Lbs;
  EXPECT_TRUE(parse_skinning("dqs", s));
  EXPECT_EQ(s, Skinning::Dqs);
  EXPECT_TRUE(parse_skinning("lbs", s));
  EXPECT_EQ(s, Skinning::Lbs);
  EXPECT_FALSE(parse_skinning("DQS", s));
  EXPECT_FALSE(parse_skinning("", s));
  EXPECT_EQ(s, Skinning::Lbs);
}

}  // namespace
}  // namespace glskin::gpu

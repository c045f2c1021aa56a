// The viewer's logic without a window: orbit camera, playback clock, screenshot names, joint picking
// and the model's derived counts.
#include "viewer/blend_mixer.hpp"
#include "viewer/model_state.hpp"
#include "viewer/orbit_camera.hpp"
#include "viewer/playback.hpp"
#include "viewer/screenshot.hpp"
#include "viewer/skeleton_overlay.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace glskin::viewer {
namespace {

const std::string kTentacle = std::string(GLSKIN_SOURCE_DIR) + "/assets/tentacle.gltf";

TEST(ViewerOrbitCamera, FrameIsExactlyFrameBounds) {
  OrbitCamera c;
  const glm::vec3 lo(-1.0f, 0.0f, -2.0f), hi(3.0f, 5.0f, 1.0f);
  c.frame(lo, hi, 1.5f);
  const gpu::Camera expected = gpu::frame_bounds(lo, hi, 1.5f);
  EXPECT_EQ(c.camera().eye, expected.eye);  // bitwise: the --no-ui picture must equal render's
  EXPECT_EQ(c.camera().target, expected.target);
  EXPECT_EQ(c.camera().z_near, expected.z_near);
  EXPECT_EQ(c.camera().z_far, expected.z_far);
}

TEST(ViewerOrbitCamera, DragInViewPlaneFollowsTheCursorAtTheSameDepth) {
  OrbitCamera c;
  c.frame(glm::vec3(-1.0f), glm::vec3(1.0f), 1.5f);
  c.orbit(0.6f, 0.3f);
  const gpu::Camera& cam = c.camera();
  const glm::mat4 vp = cam.projection(1.5f) * cam.view();
  const glm::vec3 point(0.3f, -0.2f, 0.4f);
  const glm::vec3 normal = glm::normalize(cam.target - cam.eye);
  // The cursor on the point leaves it where it is.
  const glm::vec4 clip = vp * glm::vec4(point, 1.0f);
  const glm::vec3 same = drag_in_view_plane(cam, 1.5f, glm::vec2(clip) / clip.w, point);
  EXPECT_NEAR(glm::length(same - point), 0.0f, 1e-4f);
  // Elsewhere: the result projects to the cursor and stays in the plane facing the camera.
  const glm::vec2 ndc(-0.4f, 0.25f);
  const glm::vec3 moved = drag_in_view_plane(cam, 1.5f, ndc, point);
  const glm::vec4 projected = vp * glm::vec4(moved, 1.0f);
  EXPECT_NEAR(projected.x / projected.w, ndc.x, 1e-4f);
  EXPECT_NEAR(projected.y / projected.w, ndc.y, 1e-4f);
  EXPECT_NEAR(glm::dot(moved - point, normal), 0.0f, 1e-4f);
}

TEST(ViewerOrbitCamera, OrbitKeepsDistanceAndTarget) {
  OrbitCamera c;
  c.frame(glm::vec3(-1.0f), glm::vec3(1.0f), 1.0f);
  const float d = c.distance();
  const glm::vec3 target = c.camera().target;
  c.orbit(0.7f, -0.3f);
  EXPECT_NEAR(c.distance(), d, 1e-4f * d);
  EXPECT_EQ(c.camera().target, target);
  // Pitch is clamped short of the pole, so the up vector never becomes parallel to the view.
  c.orbit(0.0f, 10.0f);
  const glm::vec3 forward = glm::normalize(c.camera().target - c.camera().eye);
  EXPECT_LT(std::fabs(forward.y), 0.9999f);
}

TEST(ViewerOrbitCamera, PanMovesEyeAndTargetTogether) {
  OrbitCamera c;
  c.frame(glm::vec3(-1.0f), glm::vec3(1.0f), 1.0f);
  const glm::vec3 offset = c.camera().eye - c.camera().target;
  const glm::vec3 target = c.camera().target;
  c.pan(0.25f, 0.0f);
  EXPECT_NEAR(glm::length(c.camera().eye - c.camera().target - offset), 0.0f, 1e-5f);
  // A quarter of the view height at the target distance.
  const float view_height = 2.0f * c.distance() * std::tan(0.5f * glm::radians(c.camera().fov_y_degrees));
  EXPECT_NEAR(glm::length(c.camera().target - target), 0.25f * view_height, 1e-4f);
}

TEST(ViewerOrbitCamera, ZoomIsClampedAndClipPlanesStayValid) {
  for (float size : {1e-3f, 1.0f, 1e4f}) {
    OrbitCamera c;
    c.frame(glm::vec3(-size), glm::vec3(size), 1.0f);
    for (int i = 0; i < 200; ++i) c.zoom(0.5f);
    EXPECT_GT(c.distance(), 0.0f);
    EXPECT_GT(c.camera().z_near, 0.0f);
    EXPECT_LT(c.camera().z_near, c.camera().z_far);
    for (int i = 0; i < 400; ++i) c.zoom(2.0f);
    EXPECT_LE(c.distance(), 1e3f * size * std::sqrt(3.0f) * 1.001f);
    // The model (a sphere of radius size·√3 about the origin) stays between near and far.
    EXPECT_LE(c.camera().z_near, c.distance() - size * std::sqrt(3.0f) + 1e-3f * c.distance());
    EXPECT_GE(c.camera().z_far, c.distance() + size * std::sqrt(3.0f) - 1e-3f * c.distance());
  }
}

TEST(ViewerPlayback, LoopsStepsAndStops) {
  scene::Asset asset;
  scene::Animation clip;
  clip.start = 0.0f;
  clip.duration = 2.0f;
  scene::Sampler s;
  s.times = {0.0f, 1.0f, 2.0f};
  clip.samplers = {s, s};
  asset.animations.push_back(clip);
  Playback p;
  p.select(asset, 0);
  EXPECT_EQ(p.key_times().size(), 3u);  // unique over samplers
  p.advance(2.5f);
  EXPECT_NEAR(p.time(), 0.5f, 1e-6f);
  p.step(-30);  // one second back, wrapping
  EXPECT_FALSE(p.playing);
  EXPECT_NEAR(p.time(), 1.5f, 1e-5f);
  p.loop = false;
  p.playing = true;
  p.advance(1.0f);
  EXPECT_FLOAT_EQ(p.time(), 2.0f);
  EXPECT_FALSE(p.playing);
  p.bind_pose = true;
  EXPECT_EQ(p.evaluated_animation(), -1);
  p.select(asset, -1);
  EXPECT_EQ(p.animation(), -1);
  EXPECT_TRUE(p.key_times().empty());
}

TEST(ViewerScreenshot, NextFreePathNeverOverwrites) {
  const auto dir = std::filesystem::temp_directory_path() / "glskin_viewer_names";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string first = next_free_path(dir.string(), "shot");
  EXPECT_EQ(std::filesystem::path(first).filename(), "shot_0001.png");
  std::ofstream(first) << "x";
  EXPECT_EQ(std::filesystem::path(next_free_path(dir.string(), "shot")).filename(), "shot_0002.png");
  std::filesystem::remove_all(dir);
}

TEST(ViewerModel, LoadsTentacleAndPicksItsJoints) {
  Model m;
  ASSERT_EQ(load_model_file(kTentacle, m), "");
  EXPECT_GT(m.vertex_count, 0u);
  EXPECT_GT(m.triangle_count, 0u);
  ASSERT_GT(m.joint_count, 1u);
  // Every joint but the root has a joint parent (the tentacle is one chain).
  int roots = 0;
  for (int p : m.joint_parent) roots += p < 0;
  EXPECT_EQ(roots, 1);

  const anim::Pose& pose = m.evaluator->evaluate(0, 0.5f);
  glm::vec3 lo, hi;
  ASSERT_TRUE(model_bounds(m, 0, lo, hi));
  const gpu::Camera cam = gpu::frame_bounds(lo, hi, 1.0f);
  const glm::mat4 vp = cam.projection(1.0f) * cam.view();
  // Project joint 2 and click right on it: it is the one picked.
  const glm::vec4 clip = vp * glm::vec4(glm::vec3(pose.world[m.joint_nodes[2]][3]), 1.0f);
  const float x = (clip.x / clip.w * 0.5f + 0.5f) * 400.0f, y = (0.5f - clip.y / clip.w * 0.5f) * 400.0f;
  EXPECT_EQ(pick_joint(m, pose, vp, 400, 400, x, y, 14.0f), 2);
  EXPECT_EQ(pick_joint(m, pose, vp, 400, 400, -500.0f, -500.0f, 14.0f), -1);
}

TEST(ViewerModel, BadFileIsAnErrorAndLeavesTheModelAlone) {
  Model m;
  ASSERT_EQ(load_model_file(kTentacle, m), "");
  const size_t vertices = m.vertex_count;
  const std::string error = load_model_file("/nonexistent/nothing.gltf", m);
  EXPECT_NE(error.find("nothing.gltf"), std::string::npos) << error;
  EXPECT_EQ(m.vertex_count, vertices);
  EXPECT_TRUE(m.asset != nullptr);
}

TEST(ViewerBlend, ParsesWeights) {
  std::vector<float> w;
  ASSERT_TRUE(parse_weights("1,0", w));
  EXPECT_EQ(w, (std::vector<float>{1.0f, 0.0f}));
  ASSERT_TRUE(parse_weights("0.25", w));
  EXPECT_EQ(w, (std::vector<float>{0.25f}));
  EXPECT_FALSE(parse_weights("", w));
  EXPECT_FALSE(parse_weights("1,", w));
  EXPECT_FALSE(parse_weights("1,-2", w));
  EXPECT_FALSE(parse_weights("a", w));
}

TEST(ViewerBlend, SingleClip) {
  EXPECT_EQ(single_clip({0.0f, 1.0f}), 1);
  EXPECT_EQ(single_clip({0.5f, 0.5f}), -1);
  EXPECT_EQ(single_clip({0.0f, 0.0f}), -1);
}

TEST(ViewerBlend, OneClipAtFullWeightIsThatClipAndZeroIsRest) {
  Model model;
  ASSERT_EQ(load_model_file(kTentacle, model), "");
  ASSERT_GE(model.asset->animations.size(), 2u);
  BlendMixer mixer;
  mixer.reset(*model.asset);
  anim::Evaluator reference(*model.asset);
  for (float t : {0.0f, 0.7f, 1.9f}) {
    const anim::Pose& expected = reference.evaluate(1, t);
    const anim::Pose& blended = mixer.evaluate({0.0f, 1.0f}, t, *model.evaluator);
    ASSERT_EQ(blended.palettes.size(), expected.palettes.size());
    for (size_t s = 0; s < expected.palettes.size(); ++s)
      EXPECT_EQ(blended.palettes[s], expected.palettes[s]);
  }
  const anim::Pose& rest = reference.evaluate(-1, 0.0f);
  const anim::Pose& zero = mixer.evaluate({0.0f, 0.0f}, 0.7f, *model.evaluator);
  for (size_t s = 0; s < rest.palettes.size(); ++s) EXPECT_EQ(zero.palettes[s], rest.palettes[s]);
}

}  // namespace
}  // namespace glskin::viewer

// The viewer's logic without a window: orbit camera, playback clock, screenshot names, joint picking
// and the model's derived counts; primitive picking, the material text and where the ground goes.
#include "gpu/ground.hpp"
#include "viewer/blend_mixer.hpp"
#include "viewer/material_info.hpp"
#include "viewer/model_state.hpp"
#include "viewer/orbit_camera.hpp"
#include "viewer/playback.hpp"
#include "viewer/primitive_pick.hpp"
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

// Two unit quads facing +Z, one at z = 0 (node 0) and one at z = 1 (node 1) shifted right by 0.5: seen from
// +Z through an orthographic identity view, the nearer (z = 1) wins where they overlap.
scene::Asset two_quads() {
  scene::Asset asset;
  scene::Mesh mesh;
  scene::Primitive p;
  p.positions = {{-0.5f, -0.5f, 0.0f}, {0.5f, -0.5f, 0.0f}, {0.5f, 0.5f, 0.0f}, {-0.5f, 0.5f, 0.0f}};
  p.indices = {0, 1, 2, 0, 2, 3};
  p.material = 0;
  mesh.primitives.push_back(p);
  asset.meshes.push_back(mesh);
  scene::Node a, b;
  a.mesh = b.mesh = 0;
  b.rest.translation = glm::vec3(0.5f, 0.0f, 1.0f);
  asset.nodes = {a, b};
  asset.scenes.push_back(scene::Scene{"", {0, 1}});
  scene::Material m;
  m.name = "red";
  m.base_color_factor = glm::vec4(1.0f, 0.0f, 0.0f, 0.5f);
  m.alpha_mode = scene::AlphaMode::Blend;
  m.unlit = true;
  asset.materials.push_back(m);
  return asset;
}

anim::Pose pose_of(const scene::Asset& asset) {
  anim::Pose pose;
  for (const scene::Node& n : asset.nodes)
    pose.world.push_back(glm::translate(glm::mat4(1.0f), n.rest.translation));
  pose.palettes.resize(0);
  pose.morph_weights.resize(asset.nodes.size());
  return pose;
}

// Looking down -Z at x, y in [-1, 1] (100 x 100 pixels: pixel 50 is x = 0): depth = -z / 10.
const glm::mat4 kView = glm::ortho(-1.0f, 1.0f, -1.0f, 1.0f, -10.0f, 10.0f);

TEST(ViewerPrimitivePick, NearestTriangleUnderTheCursorWins) {
  const scene::Asset asset = two_quads();
  const anim::Pose pose = pose_of(asset);
  // x = -0.3 (pixel 35): only the quad at z = 0 (node 0) covers it.
  PickedPrimitive p =
      pick_primitive(asset, 0, pose, gpu::Skinning::Lbs, kView, 100, 100, 35.0f, 50.0f, nullptr);
  EXPECT_EQ(p.node, 0);
  EXPECT_EQ(p.primitive, 0);
  // x = 0.3 (pixel 65): both; node 1 is nearer the eye (z = 1).
  p = pick_primitive(asset, 0, pose, gpu::Skinning::Lbs, kView, 100, 100, 65.0f, 50.0f, nullptr);
  EXPECT_EQ(p.node, 1);
  EXPECT_NEAR(p.depth, -0.1f, 1e-6f);
  // x = 0.9 (pixel 95): only node 1 (x in [0, 1]); hidden by KHR_node_visibility, nothing.
  p = pick_primitive(asset, 0, pose, gpu::Skinning::Lbs, kView, 100, 100, 95.0f, 50.0f, nullptr);
  EXPECT_EQ(p.node, 1);
  const std::vector<uint8_t> visible = {1, 0};
  p = pick_primitive(asset, 0, pose, gpu::Skinning::Lbs, kView, 100, 100, 95.0f, 50.0f, &visible);
  EXPECT_EQ(p.node, -1);
  // y = 0.7 (pixel row 15): above both quads.
  p = pick_primitive(asset, 0, pose, gpu::Skinning::Lbs, kView, 100, 100, 40.0f, 15.0f, nullptr);
  EXPECT_EQ(p.node, -1);
}

TEST(ViewerMaterialLines, FactorsAlphaModeAndExtensions) {
  scene::Asset asset = two_quads();
  asset.materials[0].base_color.texture = 0;
  asset.materials[0].base_color.texcoord = 1;
  asset.textures.push_back(scene::Texture{});
  asset.textures[0].image = 0;
  asset.images.push_back(scene::Image{"skin.png", 1, 1, {}});
  const std::vector<std::string> lines =
      material_lines(asset, asset.materials, PickedPrimitive{1, 0, 0, 0.0f});
  ASSERT_EQ(lines.size(), 12u);
  EXPECT_EQ(lines[0], "node 1, mesh 0, primitive 0");
  EXPECT_EQ(lines[1], "material 0 'red'");
  EXPECT_EQ(lines[2], "baseColorFactor 1 0 0 0.5");
  EXPECT_EQ(lines[5], "baseColorTexture: texture 0 (image 0 'skin.png'), TEXCOORD_1");
  EXPECT_EQ(lines[6], "metallicRoughnessTexture: none");
  EXPECT_EQ(lines[10], "alphaMode BLEND, single-sided");
  EXPECT_EQ(lines[11], "extensions: KHR_materials_unlit");
  // A primitive without a material: the glTF default material.
  asset.meshes[0].primitives[0].material = -1;
  const std::vector<std::string> none =
      material_lines(asset, asset.materials, PickedPrimitive{0, 0, 0, 0.0f});
  ASSERT_GE(none.size(), 4u);
  EXPECT_EQ(none[1], "material: none (the glTF default material)");
  EXPECT_EQ(none[3], "metallicFactor 1  roughnessFactor 1");
  EXPECT_TRUE(material_lines(asset, asset.materials, PickedPrimitive{}).empty());
}

TEST(ViewerGround, PlacementAndGridStep) {
  // Bounds (-1, -0.2, -1)..(1, 3.8, 1): the plane at the lowest point, radius = half the diagonal.
  const gpu::GroundOptions g =
      gpu::ground_for_bounds(glm::vec3(-1.0f, -0.2f, -1.0f), glm::vec3(1.0f, 3.8f, 1.0f));
  EXPECT_FLOAT_EQ(g.height, -0.2f);
  EXPECT_FLOAT_EQ(g.radius, 0.5f * std::sqrt(4.0f + 16.0f + 4.0f));
  EXPECT_EQ(g.center, glm::vec3(0.0f, 1.8f, 0.0f));
  // The 1-2-5 step at or below radius / 4.
  EXPECT_FLOAT_EQ(gpu::grid_spacing(2.78f), 0.5f);   // 0.695
  EXPECT_FLOAT_EQ(gpu::grid_spacing(1.0f), 0.2f);    // 0.25
  EXPECT_FLOAT_EQ(gpu::grid_spacing(40.0f), 10.0f);  // 10
  EXPECT_FLOAT_EQ(gpu::grid_spacing(0.3f), 0.05f);   // 0.075
  EXPECT_FLOAT_EQ(gpu::ground_extent(1.0f), 4.0f);
}

TEST(ViewerGround, MainLightIsTheBrightestDirectionalOne) {
  const scene::Asset asset = two_quads();
  const anim::Pose pose = pose_of(asset);
  gpu::RenderOptions options;
  options.shading.lights.push_back(gpu::PunctualLight{scene::LightType::Directional, glm::vec3(1.0f), 9.0f,
                                                      glm::vec3(0.0f), glm::vec3(0.0f, -2.0f, 0.0f)});
  options.shading.lights.push_back(gpu::PunctualLight{scene::LightType::Point, glm::vec3(1.0f), 99.0f});
  EXPECT_EQ(gpu::main_light_direction(asset, {0, 1}, pose, options), glm::vec3(0.0f, -1.0f, 0.0f));
  options.shading.lights.clear();  // no light: straight down
  EXPECT_EQ(gpu::main_light_direction(asset, {0, 1}, pose, options), glm::vec3(0.0f, -1.0f, 0.0f));
  options.shading.lights.push_back(gpu::PunctualLight{scene::LightType::Directional, glm::vec3(1.0f), 1.0f,
                                                      glm::vec3(0.0f), glm::vec3(3.0f, 0.0f, -4.0f)});
  const glm::vec3 d = gpu::main_light_direction(asset, {0, 1}, pose, options);
  EXPECT_NEAR(d.x, 0.6f, 1e-6f);
  EXPECT_NEAR(d.z, -0.8f, 1e-6f);
}

}  // namespace
}  // namespace glskin::viewer

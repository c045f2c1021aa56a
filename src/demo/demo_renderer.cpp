#include "demo/demo_renderer.hpp"

#include "anim/pose.hpp"

namespace glskin::demo {

std::string DemoRenderer::render(const DemoScene& scene, int width, int height) {
  const scene::Asset asset = scene.to_asset();
  if (std::string e = renderer_.upload(asset); !e.empty()) return e;
  // Every mesh is built in world space: identity world matrices, no skins, no morph targets.
  anim::Pose pose;
  pose.local.resize(asset.nodes.size());
  pose.world.assign(asset.nodes.size(), glm::mat4(1.0f));
  pose.morph_weights.resize(asset.nodes.size());
  gpu::RenderOptions options = scene.options;
  options.width = width;
  options.height = height;
  if (std::string e = renderer_.draw(asset, 0, pose, scene.camera, options); !e.empty()) return e;
  if (scene.lines().empty()) return "";
  lines_.clear();
  for (const OverlayLine& line : scene.lines()) lines_.add_line(line.a, line.b, line.color);
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  return lines_.draw(scene.camera.projection(aspect) * scene.camera.view(), false);
}

}  // namespace glskin::demo

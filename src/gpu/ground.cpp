#include "gpu/ground.hpp"

#include "gpu/shader.hpp"
#include "gpu/shader_sources.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>

namespace glskin::gpu {

GroundOptions ground_for_bounds(const glm::vec3& lo, const glm::vec3& hi) {
  GroundOptions g;
  const bool valid = lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z && std::isfinite(lo.x + lo.y + lo.z) &&
                     std::isfinite(hi.x + hi.y + hi.z);
  if (!valid) return g;
  g.height = lo.y;
  g.center = 0.5f * (lo + hi);
  g.radius = std::max(0.5f * glm::length(hi - lo), 1e-3f);
  return g;
}

float grid_spacing(float radius) {
  const float target = std::max(radius, 1e-6f) / 4.0f;
  const float decade = std::pow(10.0f, std::floor(std::log10(target)));
  for (float step : {5.0f, 2.0f, 1.0f})
    if (step * decade <= target * 1.0001f) return step * decade;
  return decade;
}

float ground_extent(float radius) {
  const float spacing = grid_spacing(radius);
  return std::ceil(4.0f * radius / spacing) * spacing;
}

glm::vec3 main_light_direction(const scene::Asset& asset, const std::vector<int>& scene_nodes,
                               const anim::Pose& pose, const RenderOptions& options) {
  const ShadingOptions& shading = options.shading;
  glm::vec3 best(0.0f, -1.0f, 0.0f);
  float best_intensity = -1.0f;
  const auto consider = [&](const glm::vec3& direction, float intensity) {
    const float length = glm::length(direction);
    if (intensity > best_intensity && length > 0.0f && std::isfinite(length)) {
      best = direction / length;
      best_intensity = intensity;
    }
  };
  // As Renderer::set_lights: the file's lights along their node's -Z; the default key light steps
  // aside for them, lights the user gave do not.
  const std::vector<scene::Light>& lights =
      options.lights && options.lights->size() == asset.lights.size() ? *options.lights : asset.lights;
  bool file_lights = false;
  if (shading.file_lights)
    for (int n : scene_nodes) {
      if (n < 0 || static_cast<size_t>(n) >= asset.nodes.size()) continue;
      const int l = asset.nodes[static_cast<size_t>(n)].light;
      if (l < 0 || static_cast<size_t>(l) >= lights.size()) continue;
      file_lights = true;
      if (lights[static_cast<size_t>(l)].type != scene::LightType::Directional) continue;
      const glm::mat4 world =
          static_cast<size_t>(n) < pose.world.size() ? pose.world[static_cast<size_t>(n)] : glm::mat4(1.0f);
      consider(-glm::vec3(world[2]), lights[static_cast<size_t>(l)].intensity);
    }
  if (!(file_lights && shading.default_key_light))
    for (const PunctualLight& light : shading.lights)
      if (light.type == scene::LightType::Directional) consider(light.direction, light.intensity);
  return best;
}

Camera shadow_camera(const glm::vec3& light_direction, const GroundOptions& ground, float aspect) {
  const float r = ground.radius;
  const float extent = ground_extent(r);
  Camera c;
  c.orthographic = true;
  c.target = ground.center;
  c.eye = ground.center - light_direction * (4.0f * r);
  // A light along Y looks down: its up is then +Z, never parallel to the view.
  c.up = std::abs(light_direction.y) > 0.99f ? glm::vec3(0.0f, 0.0f, 1.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
  c.half_height = 1.05f * r * std::max(1.0f, aspect > 0.0f ? 1.0f / aspect : 1.0f);
  c.z_near = 0.01f * r;
  // Deep enough for every ground point under the model's shadow (a grazing light reaches far).
  c.z_far = 4.0f * r + 3.0f * extent;
  return c;
}

Ground::Ground(const GlApi& gl) : gl_(gl), shadow_pass_(gl) {}

Ground::~Ground() {
  if (program_ != 0) gl_.DeleteProgram(program_);
  if (quad_ != 0) gl_.DeleteBuffers(1, &quad_);
  if (vao_ != 0) gl_.DeleteVertexArrays(1, &vao_);
}

std::string Ground::build() {
  ProgramSource source;
  source.vertex = shaders::kGroundVert;
  source.fragment = shaders::kGroundFrag;
  if (std::string e = build_program(gl_, source, program_); !e.empty()) return "ground program: " + e;
  const auto at = [&](const char* name) { return gl_.GetUniformLocation(program_, name); };
  loc_.view_projection = at("u_view_projection");
  loc_.center = at("u_center");
  loc_.height = at("u_height");
  loc_.extent = at("u_extent");
  loc_.spacing = at("u_spacing");
  loc_.grid = at("u_grid");
  loc_.shadow = at("u_shadow");
  loc_.light_view_projection = at("u_light_view_projection");
  loc_.shadow_map = at("u_shadow_map");
  loc_.shadow_texel = at("u_shadow_texel");
  loc_.shadow_bias = at("u_shadow_bias");
  const float corners[] = {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};
  gl_.GenVertexArrays(1, &vao_);
  gl_.BindVertexArray(vao_);
  gl_.GenBuffers(1, &quad_);
  gl_.BindBuffer(GL_ARRAY_BUFFER, quad_);
  gl_.BufferData(GL_ARRAY_BUFFER, sizeof corners, corners, GL_STATIC_DRAW);
  gl_.EnableVertexAttribArray(0);
  gl_.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  gl_.BindVertexArray(0);
  gl_.BindBuffer(GL_ARRAY_BUFFER, 0);
  return {};
}

std::string Ground::render_shadow_map(Renderer& renderer, const scene::Asset& asset, int scene,
                                      const anim::Pose& pose, const RenderOptions& options,
                                      const GroundOptions& ground) {
  shadow_valid_ = false;
  if (!ground.shadow) return {};
  // The map is square (ShadowPass::kSize), whatever the image's aspect.
  const Camera light = shadow_camera(
      main_light_direction(asset, renderer.gpu_asset().scene_nodes(scene), pose, options), ground, 1.0f);
  const glm::mat4 light_view_projection = light.projection(1.0f) * light.view();
  if (std::string e = shadow_pass_.draw(renderer, asset, scene, pose, light_view_projection, options);
      !e.empty())
    return e;
  light_view_projection_ = light_view_projection;
  shadow_valid_ = true;
  return {};
}

std::string Ground::draw(const glm::mat4& view_projection, const GroundOptions& ground) {
  if (!ground.grid && !ground.shadow) return {};
  if (program_ == 0)
    if (std::string e = build(); !e.empty()) return e;
  const float extent = ground_extent(ground.radius);
  const bool shadow = ground.shadow && shadow_valid_;
  gl_.UseProgram(program_);
  gl_.UniformMatrix4fv(loc_.view_projection, 1, GL_FALSE, glm::value_ptr(view_projection));
  gl_.Uniform3fv(loc_.center, 1, glm::value_ptr(ground.center));
  gl_.Uniform1f(loc_.height, ground.height);
  gl_.Uniform1f(loc_.extent, extent);
  gl_.Uniform1f(loc_.spacing, grid_spacing(ground.radius));
  gl_.Uniform1i(loc_.grid, ground.grid ? 1 : 0);
  gl_.Uniform1i(loc_.shadow, shadow ? 1 : 0);
  gl_.UniformMatrix4fv(loc_.light_view_projection, 1, GL_FALSE, glm::value_ptr(light_view_projection_));
  gl_.Uniform1i(loc_.shadow_map, 0);
  const glm::vec2 texel(1.0f / ShadowPass::kSize);
  gl_.Uniform2fv(loc_.shadow_texel, 1, glm::value_ptr(texel));
  // 2 % of the model's radius, in the light's depth units (orthographic: linear in distance).
  const float range = 4.0f * ground.radius + 3.0f * extent - 0.01f * ground.radius;
  gl_.Uniform1f(loc_.shadow_bias, 0.02f * ground.radius / range);
  gl_.ActiveTexture(GL_TEXTURE0);
  gl_.BindTexture(GL_TEXTURE_2D, shadow ? shadow_pass_.depth_texture() : 0);
  gl_.Enable(GL_DEPTH_TEST);
  gl_.DepthFunc(GL_LEQUAL);
  gl_.DepthMask(GL_FALSE);
  gl_.Disable(GL_CULL_FACE);  // seen from above or below
  gl_.Enable(GL_BLEND);
  gl_.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  gl_.BindVertexArray(vao_);
  gl_.DrawArrays(GL_TRIANGLES, 0, 6);
  gl_.BindVertexArray(0);
  gl_.Disable(GL_BLEND);
  gl_.DepthMask(GL_TRUE);
  gl_.DepthFunc(GL_LESS);
  gl_.BindTexture(GL_TEXTURE_2D, 0);
  gl_.UseProgram(0);
  const GLenum error = gl_.GetError();
  return error == GL_NO_ERROR ? std::string() : "ground: GL error " + std::to_string(error);
}

std::string Ground::draw_frame(Renderer& renderer, const scene::Asset& asset, int scene,
                               const anim::Pose& pose, const Camera& camera, const RenderOptions& options,
                               const GroundOptions& ground) {
  if (std::string e = render_shadow_map(renderer, asset, scene, pose, options, ground); !e.empty()) return e;
  if (std::string e = renderer.draw(asset, scene, pose, camera, options); !e.empty()) return e;
  const float aspect = static_cast<float>(options.width) / std::max(options.height, 1);
  return draw(camera.projection(aspect) * camera.view(), ground);
}

}  // namespace glskin::gpu

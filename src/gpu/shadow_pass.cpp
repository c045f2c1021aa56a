#include "gpu/shadow_pass.hpp"

#include "gpu/morph_selection.hpp"
#include "gpu/shader.hpp"
#include "gpu/shader_sources.hpp"
#include "gpu/uv_transform.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>

namespace glskin::gpu {
namespace {

// Texture units as Renderer uses them (skin.vert reads the palette and morph deltas there).
constexpr GLint kBaseColorUnit = 0, kPaletteUnit = 1, kMorphUnit = 2;

const scene::Material kDefaultMaterial;

}  // namespace

ShadowPass::~ShadowPass() {
  if (program_) gl_.DeleteProgram(program_);
  if (white_texture_) gl_.DeleteTextures(1, &white_texture_);
  if (fbo_) gl_.DeleteFramebuffers(1, &fbo_);
  if (depth_) gl_.DeleteTextures(1, &depth_);
}

std::string ShadowPass::build() {
  if (program_) return {};
  ProgramSource source;
  source.vertex = shaders::kSkinVert;
  source.fragment = shaders::kShadowFrag;
  if (std::string e = build_program(gl_, source, program_); !e.empty()) return "shadow program: " + e;
  const auto uniform = [&](const char* name) { return gl_.GetUniformLocation(program_, name); };
  loc_.view_projection = uniform("u_view_projection");
  loc_.model = uniform("u_model");
  loc_.normal_matrix = uniform("u_normal_matrix");
  loc_.skinned = uniform("u_skinned");
  loc_.eight_influences = uniform("u_eight_influences");
  loc_.skinning = uniform("u_skinning");
  loc_.palette_base = uniform("u_palette_base");
  loc_.instance_stride = uniform("u_instance_stride");
  loc_.morph_targets = uniform("u_morph_targets");
  loc_.morph_vertex_count = uniform("u_morph_vertex_count");
  loc_.morph_index = uniform("u_morph_index");
  loc_.morph_weights = uniform("u_morph_weights");
  loc_.base_color_factor = uniform("u_base_color_factor");
  loc_.texcoord = uniform("u_base_color_slot.texcoord");
  loc_.transform = uniform("u_base_color_slot.transform");
  loc_.alpha_mask = uniform("u_alpha_mask");
  loc_.alpha_cutoff = uniform("u_alpha_cutoff");
  gl_.UseProgram(program_);
  gl_.Uniform1i(uniform("u_base_color_texture"), kBaseColorUnit);
  gl_.Uniform1i(uniform("u_palette"), kPaletteUnit);
  gl_.Uniform1i(uniform("u_morph"), kMorphUnit);
  gl_.UseProgram(0);
  const uint8_t white[4] = {255, 255, 255, 255};  // a MASK material without a base colour texture
  gl_.GenTextures(1, &white_texture_);
  gl_.BindTexture(GL_TEXTURE_2D, white_texture_);
  gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, white);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);

  gl_.GenTextures(1, &depth_);
  gl_.BindTexture(GL_TEXTURE_2D, depth_);
  gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, kSize, kSize, 0, GL_DEPTH_COMPONENT, GL_FLOAT,
                 nullptr);
  // Sampled as a sampler2DShadow: the comparison per texel, then bilinear weights (hardware PCF).
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl_.BindTexture(GL_TEXTURE_2D, 0);
  gl_.GenFramebuffers(1, &fbo_);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth_, 0);
  gl_.DrawBuffer(GL_NONE);
  gl_.ReadBuffer(GL_NONE);
  const GLenum status = gl_.CheckFramebufferStatus(GL_FRAMEBUFFER);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    return "shadow map framebuffer incomplete (" + std::to_string(status) + ")";
  return {};
}

std::string ShadowPass::draw(Renderer& renderer, const scene::Asset& asset, int scene, const anim::Pose& pose,
                             const glm::mat4& view_projection, const RenderOptions& options) {
  if (std::string e = build(); !e.empty()) return e;
  renderer.ensure_skins(pose);
  const GpuAsset& gpu = renderer.gpu_asset();
  const auto& meshes = gpu.meshes();
  const auto& palettes = gpu.palettes();
  const std::vector<scene::Material>& materials =
      options.materials && options.materials->size() == asset.materials.size() ? *options.materials
                                                                               : asset.materials;

  gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  gl_.Viewport(0, 0, kSize, kSize);
  gl_.Disable(GL_BLEND);
  gl_.Disable(GL_CULL_FACE);  // open and thin meshes cast from either side
  gl_.ClearDepth(1.0);
  gl_.DepthMask(GL_TRUE);
  gl_.Clear(GL_DEPTH_BUFFER_BIT);
  gl_.Enable(GL_DEPTH_TEST);
  gl_.DepthFunc(GL_LESS);
  gl_.UseProgram(program_);
  gl_.UniformMatrix4fv(loc_.view_projection, 1, GL_FALSE, glm::value_ptr(view_projection));
  gl_.Uniform1i(loc_.skinning, options.skinning == Skinning::Dqs ? 1 : 0);
  gl_.Uniform1i(loc_.palette_base, 0);
  gl_.Uniform1i(loc_.instance_stride, 0);

  for (int n : gpu.scene_nodes(scene)) {
    if (n < 0 || static_cast<size_t>(n) >= asset.nodes.size()) continue;
    const scene::Node& node = asset.nodes[static_cast<size_t>(n)];
    if (node.mesh < 0 || static_cast<size_t>(node.mesh) >= meshes.size()) continue;
    if (options.visible && static_cast<size_t>(n) < options.visible->size() && !(*options.visible)[n])
      continue;  // hidden (KHR_node_visibility)
    const auto& primitives = meshes[static_cast<size_t>(node.mesh)];
    const glm::mat4 world = static_cast<size_t>(n) < pose.world.size() ? pose.world[n] : glm::mat4(1.0f);
    const bool skin_ready = node.skin >= 0 && static_cast<size_t>(node.skin) < palettes.size();
    for (const GpuPrimitive& primitive : primitives) {
      if (primitive.count == 0) continue;
      const scene::Material& material =
          primitive.material >= 0 && static_cast<size_t>(primitive.material) < materials.size()
              ? materials[static_cast<size_t>(primitive.material)]
              : kDefaultMaterial;
      if (material.alpha_mode == scene::AlphaMode::Blend) continue;  // no depth writes in the colour pass
      const bool skinned = skin_ready && primitive.has_joints;
      gl_.UniformMatrix4fv(loc_.model, 1, GL_FALSE, glm::value_ptr(world));
      const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(world)));
      gl_.UniformMatrix3fv(loc_.normal_matrix, 1, GL_FALSE, glm::value_ptr(normal_matrix));
      gl_.Uniform1i(loc_.skinned, skinned ? 1 : 0);
      gl_.Uniform1i(loc_.eight_influences, skinned && primitive.has_joints1 ? 1 : 0);
      const bool mask = material.alpha_mode == scene::AlphaMode::Mask;
      gl_.Uniform1i(loc_.alpha_mask, mask ? 1 : 0);
      if (mask) {
        gl_.Uniform4fv(loc_.base_color_factor, 1, glm::value_ptr(material.base_color_factor));
        gl_.Uniform1f(loc_.alpha_cutoff, material.alpha_cutoff);
        const scene::TextureRef& ref = material.base_color;
        gl_.Uniform1i(loc_.texcoord, ref.transform.texcoord >= 0 ? ref.transform.texcoord : ref.texcoord);
        const glm::mat3 transform = uv_transform(ref.transform);
        gl_.UniformMatrix3fv(loc_.transform, 1, GL_FALSE, glm::value_ptr(transform));
        const GLuint texture = gpu.texture(ref.texture, true);
        gl_.ActiveTexture(GL_TEXTURE0 + kBaseColorUnit);
        gl_.BindTexture(GL_TEXTURE_2D, texture != 0 ? texture : white_texture_);
      }
      gl_.ActiveTexture(GL_TEXTURE0 + kPaletteUnit);
      gl_.BindTexture(GL_TEXTURE_BUFFER, skinned ? palettes[static_cast<size_t>(node.skin)].texture : 0);
      const std::vector<float>* weights = static_cast<size_t>(n) < pose.morph_weights.size()
                                              ? &pose.morph_weights[static_cast<size_t>(n)]
                                              : nullptr;
      const int available =
          weights ? std::min(static_cast<int>(weights->size()), primitive.morph_targets) : 0;
      MorphSelection morph;
      select_morph_targets(available > 0 ? weights->data() : nullptr, available, morph);
      gl_.Uniform1i(loc_.morph_targets, morph.count);
      if (morph.count > 0) {
        gl_.Uniform1i(loc_.morph_vertex_count, primitive.morph_vertex_count);
        gl_.Uniform1iv(loc_.morph_index, morph.count, morph.index);
        gl_.Uniform1fv(loc_.morph_weights, morph.count, morph.weight);
      }
      gl_.ActiveTexture(GL_TEXTURE0 + kMorphUnit);
      gl_.BindTexture(GL_TEXTURE_BUFFER, morph.count > 0 ? primitive.morph_texture : 0);
      gl_.ActiveTexture(GL_TEXTURE0);
      gl_.BindVertexArray(primitive.vao);
      if (primitive.indexed)
        gl_.DrawElements(primitive.mode, primitive.count, GL_UNSIGNED_INT, nullptr);
      else
        gl_.DrawArrays(primitive.mode, 0, primitive.count);
    }
  }
  gl_.BindVertexArray(0);
  gl_.UseProgram(0);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  const GLenum error = gl_.GetError();
  return error == GL_NO_ERROR ? std::string() : "shadow pass: GL error " + std::to_string(error);
}

}  // namespace glskin::gpu

#include "gpu/skin_capture.hpp"

#include "gpu/framebuffer.hpp"
#include "gpu/gpu_asset.hpp"
#include "gpu/shader.hpp"
#include "gpu/shader_sources.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>

namespace glskin::gpu {

std::string capture_skinned_positions(const GlApi& gl, const scene::Primitive& primitive,
                                      const std::vector<glm::mat4>& palette, std::vector<glm::vec3>& out,
                                      std::vector<glm::vec3>* normals, const glm::mat4& model,
                                      const std::vector<float>& morph_weights, Skinning method,
                                      std::vector<glm::vec4>* tangents) {
  out.clear();
  if (normals != nullptr) normals->clear();
  if (tangents != nullptr) tangents->clear();
  // Captured per vertex in vertex order: drop the indices and keep the attributes as they are.
  scene::Primitive points = primitive;
  points.mode = scene::PrimitiveMode::Points;
  points.indices.clear();
  const size_t count = points.positions.size();
  if (count == 0) return "";

  ProgramSource source;
  source.vertex = shaders::kSkinVert;
  source.feedback_varyings = {"v_world_position", "v_world_normal", "v_world_tangent"};
  GLuint program = 0;
  if (std::string error = build_program(gl, source, program); !error.empty())
    return "capture program: " + error;

  // Even with rasterization discarded a draw needs a complete framebuffer, and a headless context's
  // default one is not (GL_INVALID_FRAMEBUFFER_OPERATION).
  Framebuffer target(gl);
  if (std::string error = target.resize(1, 1); !error.empty()) {
    gl.DeleteProgram(program);
    return error;
  }
  target.bind();

  GpuPrimitive gpu;
  if (std::string error = upload_primitive(gl, points, "primitive", gpu); !error.empty()) {
    gl.DeleteProgram(program);
    return error;
  }
  GpuPalette gpu_palette;
  if (std::string error = create_palette(gl, static_cast<int>(palette.size()), gpu_palette); !error.empty()) {
    release_primitive(gl, gpu);
    gl.DeleteProgram(program);
    return error;
  }
  write_palette(gl, gpu_palette, palette);

  GLuint feedback = 0;
  // Interleaved per vertex: position xyz, normal xyz, tangent xyzw (10 floats).
  constexpr size_t kFloats = 10;
  const size_t stride = kFloats * sizeof(float);
  gl.GenBuffers(1, &feedback);
  gl.BindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, feedback);
  gl.BufferData(GL_TRANSFORM_FEEDBACK_BUFFER, static_cast<GLsizeiptr>(count * stride), nullptr,
                GL_STATIC_READ);
  gl.BindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, feedback);

  gl.UseProgram(program);
  const glm::mat4 identity(1.0f);
  const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(model)));
  gl.UniformMatrix4fv(gl.GetUniformLocation(program, "u_view_projection"), 1, GL_FALSE,
                      glm::value_ptr(identity));
  gl.UniformMatrix4fv(gl.GetUniformLocation(program, "u_model"), 1, GL_FALSE, glm::value_ptr(model));
  gl.UniformMatrix3fv(gl.GetUniformLocation(program, "u_normal_matrix"), 1, GL_FALSE,
                      glm::value_ptr(normal_matrix));
  gl.Uniform1i(gl.GetUniformLocation(program, "u_skinned"), gpu.has_joints ? 1 : 0);
  gl.Uniform1i(gl.GetUniformLocation(program, "u_eight_influences"), gpu.has_joints1 ? 1 : 0);
  gl.Uniform1i(gl.GetUniformLocation(program, "u_palette"), 0);
  gl.Uniform1i(gl.GetUniformLocation(program, "u_skinning"), method == Skinning::Dqs ? 1 : 0);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_BUFFER, gpu_palette.texture);
  MorphSelection morph;
  select_morph_targets(morph_weights.data(),
                       std::min(static_cast<int>(morph_weights.size()), gpu.morph_targets), morph);
  const int targets = morph.count;
  gl.Uniform1i(gl.GetUniformLocation(program, "u_morph_targets"), targets);
  if (targets > 0) {
    gl.Uniform1i(gl.GetUniformLocation(program, "u_morph_vertex_count"), gpu.morph_vertex_count);
    gl.Uniform1iv(gl.GetUniformLocation(program, "u_morph_index"), targets, morph.index);
    gl.Uniform1fv(gl.GetUniformLocation(program, "u_morph_weights"), targets, morph.weight);
    gl.Uniform1i(gl.GetUniformLocation(program, "u_morph"), 1);
    gl.ActiveTexture(GL_TEXTURE1);
    gl.BindTexture(GL_TEXTURE_BUFFER, gpu.morph_texture);
    gl.ActiveTexture(GL_TEXTURE0);
  }

  gl.Enable(GL_RASTERIZER_DISCARD);
  gl.BindVertexArray(gpu.vao);
  gl.BeginTransformFeedback(GL_POINTS);
  gl.DrawArrays(GL_POINTS, 0, static_cast<GLsizei>(count));
  gl.EndTransformFeedback();
  gl.Disable(GL_RASTERIZER_DISCARD);
  gl.BindVertexArray(0);

  std::vector<float> captured(kFloats * count);
  gl.GetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, static_cast<GLsizeiptr>(count * stride),
                      captured.data());
  const GLenum error = gl.GetError();

  gl.BindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
  gl.BindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, 0);
  gl.DeleteBuffers(1, &feedback);
  gl.BindTexture(GL_TEXTURE_BUFFER, 0);
  gl.ActiveTexture(GL_TEXTURE1);
  gl.BindTexture(GL_TEXTURE_BUFFER, 0);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.UseProgram(0);
  release_palette(gl, gpu_palette);
  release_primitive(gl, gpu);
  gl.DeleteProgram(program);
  if (error != GL_NO_ERROR) return "GL error " + std::to_string(error) + " during transform feedback";

  out.resize(count);
  if (normals != nullptr) normals->resize(count);
  if (tangents != nullptr) tangents->resize(count);
  for (size_t i = 0; i < count; ++i) {
    const float* v = captured.data() + kFloats * i;
    out[i] = glm::vec3(v[0], v[1], v[2]);
    if (normals != nullptr) (*normals)[i] = glm::vec3(v[3], v[4], v[5]);
    if (tangents != nullptr) (*tangents)[i] = glm::vec4(v[6], v[7], v[8], v[9]);
  }
  return "";
}

}  // namespace glskin::gpu

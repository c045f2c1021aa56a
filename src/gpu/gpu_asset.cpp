#include "gpu/gpu_asset.hpp"

#include "gpu/mip_cache.hpp"

#include "scene/hierarchy.hpp"

#include <cstdint>

namespace glskin::gpu {
namespace {

bool is_triangles(scene::PrimitiveMode mode) {
  return mode == scene::PrimitiveMode::Triangles || mode == scene::PrimitiveMode::TriangleStrip ||
         mode == scene::PrimitiveMode::TriangleFan;
}

// Vertex indices of triangle `t` of a list, strip or fan with `count` vertices (OpenGL 4.5, 10.1):
// strips alternate winding so every triangle keeps the first one's orientation.
glm::uvec3 triangle(scene::PrimitiveMode mode, size_t t) {
  const auto i = static_cast<uint32_t>(t);
  switch (mode) {
    case scene::PrimitiveMode::TriangleStrip:
      return (i % 2 == 0) ? glm::uvec3(i, i + 1, i + 2) : glm::uvec3(i + 1, i, i + 2);
    case scene::PrimitiveMode::TriangleFan:
      return glm::uvec3(0, i + 1, i + 2);
    default:
      return glm::uvec3(3 * i, 3 * i + 1, 3 * i + 2);
  }
}

size_t triangle_count(scene::PrimitiveMode mode, size_t count) {
  if (mode == scene::PrimitiveMode::Triangles) return count / 3;
  return count >= 3 ? count - 2 : 0;
}

template <typename T>
void append_if(const std::vector<T>& from, uint32_t index, std::vector<T>& to) {
  if (!from.empty()) to.push_back(from[index]);
}

std::string check_size(size_t size, size_t expected, const char* what, const std::string& where) {
  if (size == 0 || size == expected) return "";
  return where + ": " + what + " has " + std::to_string(size) + " elements, POSITION has " +
         std::to_string(expected);
}

GLint gl_wrap(scene::Wrap wrap) {
  switch (wrap) {
    case scene::Wrap::ClampToEdge:
      return GL_CLAMP_TO_EDGE;
    case scene::Wrap::MirroredRepeat:
      return GL_MIRRORED_REPEAT;
    default:
      return GL_REPEAT;
  }
}

GLuint upload_texture(const GlApi& gl, const scene::Texture& texture, const scene::Asset& asset, bool srgb) {
  if (texture.image < 0 || texture.image >= static_cast<int>(asset.images.size())) return 0;
  const scene::Image& image = asset.images[static_cast<size_t>(texture.image)];
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<size_t>(image.width) * static_cast<size_t>(image.height) * 4) {
    return 0;
  }
  GLuint id = 0;
  gl.GenTextures(1, &id);
  gl.BindTexture(GL_TEXTURE_2D, id);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // glTF's first image row is the top one and maps to texcoord v = 0, which is exactly what GL's
  // first row (t = 0) gives: no flip (glTF 2.0, 3.8.4 "Images").
  const GLenum format = srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8;
  gl.TexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(format), image.width, image.height, 0, GL_RGBA,
                GL_UNSIGNED_BYTE, image.rgba.data());
  // glGenerateMipmap, or the levels it made in an earlier process (mip_cache.hpp: the same bytes).
  if (texture.mipmaps) generate_mipmaps(gl, format, image.width, image.height, image.rgba.data());
  const GLint min_filter = texture.mipmaps
                               ? (texture.min_linear ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST_MIPMAP_NEAREST)
                               : (texture.min_linear ? GL_LINEAR : GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min_filter);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, texture.mag_linear ? GL_LINEAR : GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, gl_wrap(texture.wrap_s));
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, gl_wrap(texture.wrap_t));
  gl.BindTexture(GL_TEXTURE_2D, 0);
  return id;
}

void upload_morph_targets(const GlApi& gl, const scene::Primitive& primitive, GpuPrimitive& out) {
  const size_t count = primitive.positions.size();
  std::vector<glm::vec4> deltas(primitive.targets.size() * count * 3, glm::vec4(0.0f));
  for (size_t t = 0; t < primitive.targets.size(); ++t) {
    const scene::MorphTarget& target = primitive.targets[t];
    for (size_t v = 0; v < count; ++v) {
      const size_t texel = (t * count + v) * 3;
      if (!target.positions.empty()) deltas[texel] = glm::vec4(target.positions[v], 0.0f);
      if (!target.normals.empty()) deltas[texel + 1] = glm::vec4(target.normals[v], 0.0f);
      if (!target.tangents.empty()) deltas[texel + 2] = glm::vec4(target.tangents[v], 0.0f);
    }
  }
  gl.GenBuffers(1, &out.morph_buffer);
  gl.BindBuffer(GL_TEXTURE_BUFFER, out.morph_buffer);
  gl.BufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(deltas.size() * sizeof(glm::vec4)), deltas.data(),
                GL_STATIC_DRAW);
  gl.GenTextures(1, &out.morph_texture);
  gl.BindTexture(GL_TEXTURE_BUFFER, out.morph_texture);
  gl.TexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, out.morph_buffer);
  gl.BindTexture(GL_TEXTURE_BUFFER, 0);
  gl.BindBuffer(GL_TEXTURE_BUFFER, 0);
  out.morph_targets = static_cast<int>(primitive.targets.size());
  out.morph_vertex_count = static_cast<int>(count);
}

}  // namespace

GLenum gl_mode(scene::PrimitiveMode mode) {
  switch (mode) {
    case scene::PrimitiveMode::Points:
      return GL_POINTS;
    case scene::PrimitiveMode::Lines:
      return GL_LINES;
    case scene::PrimitiveMode::LineLoop:
      return GL_LINE_LOOP;
    case scene::PrimitiveMode::LineStrip:
      return GL_LINE_STRIP;
    case scene::PrimitiveMode::TriangleStrip:
      return GL_TRIANGLE_STRIP;
    case scene::PrimitiveMode::TriangleFan:
      return GL_TRIANGLE_FAN;
    default:
      return GL_TRIANGLES;
  }
}

scene::Primitive with_flat_normals(const scene::Primitive& primitive) {
  if (!primitive.normals.empty() || !is_triangles(primitive.mode)) return primitive;
  const size_t count = primitive.indices.empty() ? primitive.positions.size() : primitive.indices.size();
  const size_t triangles = triangle_count(primitive.mode, count);
  scene::Primitive out;
  out.mode = scene::PrimitiveMode::Triangles;
  out.material = primitive.material;
  out.targets.resize(primitive.targets.size());
  for (size_t t = 0; t < triangles; ++t) {
    const glm::uvec3 corner = triangle(primitive.mode, t);
    uint32_t v[3];
    for (int k = 0; k < 3; ++k) {
      v[k] = primitive.indices.empty() ? corner[k] : primitive.indices[corner[k]];
      if (v[k] >= primitive.positions.size()) return primitive;  // upload_primitive reports it
    }
    const glm::vec3 a = primitive.positions[v[0]];
    const glm::vec3 cross = glm::cross(primitive.positions[v[1]] - a, primitive.positions[v[2]] - a);
    const float length = glm::length(cross);
    const glm::vec3 normal = length > 0.0f ? cross / length : glm::vec3(0.0f);
    for (uint32_t index : v) {
      out.positions.push_back(primitive.positions[index]);
      out.normals.push_back(normal);
      append_if(primitive.texcoords0, index, out.texcoords0);
      append_if(primitive.texcoords1, index, out.texcoords1);
      append_if(primitive.colors0, index, out.colors0);
      append_if(primitive.joints0, index, out.joints0);
      append_if(primitive.weights0, index, out.weights0);
      append_if(primitive.joints1, index, out.joints1);
      append_if(primitive.weights1, index, out.weights1);
      for (size_t t = 0; t < primitive.targets.size(); ++t) {
        append_if(primitive.targets[t].positions, index, out.targets[t].positions);
      }
    }
  }
  return out;
}

std::string upload_primitive(const GlApi& gl, const scene::Primitive& source, const std::string& where,
                             GpuPrimitive& out) {
  out = GpuPrimitive{};
  const size_t n = source.positions.size();
  for (const std::string& error : {check_size(source.normals.size(), n, "NORMAL", where),
                                   check_size(source.texcoords0.size(), n, "TEXCOORD_0", where),
                                   check_size(source.texcoords1.size(), n, "TEXCOORD_1", where),
                                   check_size(source.colors0.size(), n, "COLOR_0", where),
                                   check_size(source.tangents.size(), n, "TANGENT", where),
                                   check_size(source.joints0.size(), n, "JOINTS_0", where),
                                   check_size(source.weights0.size(), n, "WEIGHTS_0", where),
                                   check_size(source.joints1.size(), n, "JOINTS_1", where),
                                   check_size(source.weights1.size(), n, "WEIGHTS_1", where)}) {
    if (!error.empty()) return error;
  }
  if (source.joints0.empty() != source.weights0.empty())
    return where + ": JOINTS_0 without WEIGHTS_0 or back";
  for (size_t t = 0; t < source.targets.size(); ++t) {
    const std::string target = where + "/targets/" + std::to_string(t);
    if (std::string e = check_size(source.targets[t].positions.size(), n, "POSITION", target); !e.empty())
      return e;
    if (std::string e = check_size(source.targets[t].normals.size(), n, "NORMAL", target); !e.empty())
      return e;
    if (std::string e = check_size(source.targets[t].tangents.size(), n, "TANGENT", target); !e.empty())
      return e;
  }
  if (source.joints1.empty() != source.weights1.empty() ||
      (!source.joints1.empty() && source.joints0.empty()))
    return where + ": JOINTS_1 and WEIGHTS_1 need each other and JOINTS_0";
  for (size_t i = 0; i < source.indices.size(); ++i) {
    if (source.indices[i] >= n) {
      return where + ": index " + std::to_string(i) + " is " + std::to_string(source.indices[i]) +
             ", there are " + std::to_string(n) + " vertices";
    }
  }
  // Only a triangle primitive without normals is rebuilt; any other is uploaded from `source` as is.
  scene::Primitive flat;
  const bool needs_flat = source.normals.empty() && is_triangles(source.mode);
  if (needs_flat) flat = with_flat_normals(source);
  const scene::Primitive& primitive = needs_flat ? flat : source;
  const size_t count = primitive.positions.size();

  const size_t positions_bytes = count * sizeof(glm::vec3);
  const size_t normals_bytes = primitive.normals.size() * sizeof(glm::vec3);
  const size_t texcoords_bytes = primitive.texcoords0.size() * sizeof(glm::vec2);
  const size_t joints_bytes = primitive.joints0.size() * sizeof(glm::u16vec4);
  const size_t weights_bytes = primitive.weights0.size() * sizeof(glm::vec4);
  const size_t joints1_bytes = primitive.joints1.size() * sizeof(glm::u16vec4);
  const size_t weights1_bytes = primitive.weights1.size() * sizeof(glm::vec4);
  // Flat-shaded triangles got new normals: the file's tangents belong to the old ones, so they go too
  // (the fragment shader then builds its frame from derivatives).
  const size_t tangents_bytes = needs_flat ? 0 : primitive.tangents.size() * sizeof(glm::vec4);
  const size_t texcoords1_bytes = primitive.texcoords1.size() * sizeof(glm::vec2);
  const size_t colors_bytes = primitive.colors0.size() * sizeof(glm::vec4);
  const size_t total = positions_bytes + normals_bytes + texcoords_bytes + joints_bytes + weights_bytes +
                       joints1_bytes + weights1_bytes + tangents_bytes + texcoords1_bytes + colors_bytes;

  gl.GenVertexArrays(1, &out.vao);
  gl.BindVertexArray(out.vao);
  gl.GenBuffers(1, &out.vertex_buffer);
  gl.BindBuffer(GL_ARRAY_BUFFER, out.vertex_buffer);
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(total > 0 ? total : 16), nullptr, GL_STATIC_DRAW);

  size_t offset = 0;
  // One block per attribute; an absent one keeps a constant value (zero normal = unlit,
  // texcoord (0, 0), no skinning).
  auto block = [&](GLuint location, const void* data, size_t bytes, GLint size, GLenum type, bool integer,
                   glm::vec4 constant) {
    if (bytes == 0) {
      gl.DisableVertexAttribArray(location);
      if (!integer) gl.VertexAttrib4f(location, constant.x, constant.y, constant.z, constant.w);
      return;
    }
    gl.BufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes), data);
    const void* pointer = reinterpret_cast<const void*>(static_cast<uintptr_t>(offset));
    if (integer) {
      gl.VertexAttribIPointer(location, size, type, 0, pointer);
    } else {
      gl.VertexAttribPointer(location, size, type, GL_FALSE, 0, pointer);
    }
    gl.EnableVertexAttribArray(location);
    offset += bytes;
  };
  block(kPositionLocation, primitive.positions.data(), positions_bytes, 3, GL_FLOAT, false,
        glm::vec4(0, 0, 0, 1));
  block(kNormalLocation, primitive.normals.data(), normals_bytes, 3, GL_FLOAT, false, glm::vec4(0.0f));
  block(kTexcoord0Location, primitive.texcoords0.data(), texcoords_bytes, 2, GL_FLOAT, false,
        glm::vec4(0.0f));
  block(kJoints0Location, primitive.joints0.data(), joints_bytes, 4, GL_UNSIGNED_SHORT, true,
        glm::vec4(0.0f));
  block(kWeights0Location, primitive.weights0.data(), weights_bytes, 4, GL_FLOAT, false, glm::vec4(0.0f));
  block(kJoints1Location, primitive.joints1.data(), joints1_bytes, 4, GL_UNSIGNED_SHORT, true,
        glm::vec4(0.0f));
  block(kWeights1Location, primitive.weights1.data(), weights1_bytes, 4, GL_FLOAT, false, glm::vec4(0.0f));
  block(kTangentLocation, primitive.tangents.data(), tangents_bytes, 4, GL_FLOAT, false,
        glm::vec4(0, 0, 0, 1));
  block(kTexcoord1Location, primitive.texcoords1.data(), texcoords1_bytes, 2, GL_FLOAT, false,
        glm::vec4(0.0f));
  block(kColor0Location, primitive.colors0.data(), colors_bytes, 4, GL_FLOAT, false, glm::vec4(1.0f));

  if (!primitive.indices.empty()) {
    gl.GenBuffers(1, &out.index_buffer);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, out.index_buffer);  // recorded in the VAO
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                  static_cast<GLsizeiptr>(primitive.indices.size() * sizeof(uint32_t)),
                  primitive.indices.data(), GL_STATIC_DRAW);
    out.indexed = true;
    out.count = static_cast<GLsizei>(primitive.indices.size());
  } else {
    out.count = static_cast<GLsizei>(count);
  }
  gl.BindVertexArray(0);
  gl.BindBuffer(GL_ARRAY_BUFFER, 0);
  if (!primitive.targets.empty() && count > 0) upload_morph_targets(gl, primitive, out);
  out.mode = gl_mode(primitive.mode);
  out.has_joints = !primitive.joints0.empty();
  out.has_joints1 = !primitive.joints1.empty();
  out.material = primitive.material;
  if (!primitive.positions.empty()) {
    glm::vec3 lo = primitive.positions[0], hi = lo;
    for (const glm::vec3& p : primitive.positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    out.center = 0.5f * (lo + hi);
  }
  return "";
}

void release_primitive(const GlApi& gl, GpuPrimitive& primitive) {
  if (primitive.vao != 0) gl.DeleteVertexArrays(1, &primitive.vao);
  if (primitive.vertex_buffer != 0) gl.DeleteBuffers(1, &primitive.vertex_buffer);
  if (primitive.index_buffer != 0) gl.DeleteBuffers(1, &primitive.index_buffer);
  if (primitive.morph_texture != 0) gl.DeleteTextures(1, &primitive.morph_texture);
  if (primitive.morph_buffer != 0) gl.DeleteBuffers(1, &primitive.morph_buffer);
  primitive = GpuPrimitive{};
}

std::string create_palette(const GlApi& gl, int joints, GpuPalette& out) {
  out = GpuPalette{};
  GLint max_texels = 0;
  gl.GetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &max_texels);
  const int capacity = joints > 0 ? joints : 1;
  if (static_cast<int64_t>(capacity) * 4 > max_texels) {
    return std::to_string(joints) + " joints need " + std::to_string(int64_t{capacity} * 4) +
           " buffer texels, the driver allows " + std::to_string(max_texels);
  }
  gl.GenBuffers(1, &out.buffer);
  gl.BindBuffer(GL_TEXTURE_BUFFER, out.buffer);
  // Identity until the first pose arrives, so an unposed skin draws in bind space.
  const std::vector<glm::mat4> identity(static_cast<size_t>(capacity), glm::mat4(1.0f));
  gl.BufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(capacity * sizeof(glm::mat4)), identity.data(),
                GL_STREAM_DRAW);
  gl.GenTextures(1, &out.texture);
  gl.BindTexture(GL_TEXTURE_BUFFER, out.texture);
  gl.TexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, out.buffer);
  gl.BindTexture(GL_TEXTURE_BUFFER, 0);
  gl.BindBuffer(GL_TEXTURE_BUFFER, 0);
  out.capacity = capacity;
  return "";
}

void write_palette(const GlApi& gl, const GpuPalette& gpu, const std::vector<glm::mat4>& palette) {
  const size_t count = palette.size() < static_cast<size_t>(gpu.capacity) ? palette.size() : gpu.capacity;
  if (gpu.buffer == 0 || count == 0) return;
  static_assert(sizeof(glm::mat4) == 64, "mat4 is 16 tightly packed floats, column by column");
  gl.BindBuffer(GL_TEXTURE_BUFFER, gpu.buffer);
  gl.BufferSubData(GL_TEXTURE_BUFFER, 0, static_cast<GLsizeiptr>(count * sizeof(glm::mat4)), palette.data());
  gl.BindBuffer(GL_TEXTURE_BUFFER, 0);
}

void release_palette(const GlApi& gl, GpuPalette& palette) {
  if (palette.texture != 0) gl.DeleteTextures(1, &palette.texture);
  if (palette.buffer != 0) gl.DeleteBuffers(1, &palette.buffer);
  palette = GpuPalette{};
}

std::string GpuAsset::upload(const scene::Asset& asset) {
  release();
  for (size_t m = 0; m < asset.meshes.size(); ++m) {
    meshes_.emplace_back();
    const auto& primitives = asset.meshes[m].primitives;
    for (size_t p = 0; p < primitives.size(); ++p) {
      GpuPrimitive gpu;
      const std::string where = "/meshes/" + std::to_string(m) + "/primitives/" + std::to_string(p);
      if (std::string error = upload_primitive(gl_, primitives[p], where, gpu); !error.empty()) {
        release();
        return error;
      }
      meshes_.back().push_back(gpu);
    }
  }
  // Colour slots read sRGB, data slots linear (glTF 2.0, 3.9.2 / 3.9.3); a texture used both ways
  // gets both.
  std::vector<bool> as_color(asset.textures.size(), false), as_data(asset.textures.size(), false);
  const auto mark = [&](const scene::TextureRef& ref, std::vector<bool>& used) {
    if (ref.texture >= 0 && static_cast<size_t>(ref.texture) < used.size())
      used[static_cast<size_t>(ref.texture)] = true;
  };
  for (const scene::Material& m : asset.materials) {
    mark(m.base_color, as_color);
    mark(m.emissive, as_color);
    mark(m.metallic_roughness, as_data);
    mark(m.normal, as_data);
    mark(m.occlusion, as_data);
  }
  for (size_t t = 0; t < asset.textures.size(); ++t) {
    textures_.push_back(as_color[t] || !as_data[t] ? upload_texture(gl_, asset.textures[t], asset, true) : 0);
    linear_textures_.push_back(as_data[t] ? upload_texture(gl_, asset.textures[t], asset, false) : 0);
  }
  for (size_t s = 0; s < asset.skins.size(); ++s) {
    GpuPalette palette;
    const int joints = static_cast<int>(asset.skins[s].joints.size());
    if (std::string error = create_palette(gl_, joints, palette); !error.empty()) {
      release();
      return "/skins/" + std::to_string(s) + ": " + error;
    }
    palettes_.push_back(palette);
  }
  for (size_t s = 0; s < asset.scenes.size(); ++s) {
    scene_nodes_.push_back(scene::scene_nodes(asset, static_cast<int>(s)));
  }
  return "";
}

void GpuAsset::release() {
  for (auto& mesh : meshes_) {
    for (GpuPrimitive& primitive : mesh) release_primitive(gl_, primitive);
  }
  meshes_.clear();
  for (GLuint texture : textures_) {
    if (texture != 0) gl_.DeleteTextures(1, &texture);
  }
  textures_.clear();
  for (GLuint texture : linear_textures_) {
    if (texture != 0) gl_.DeleteTextures(1, &texture);
  }
  linear_textures_.clear();
  for (GpuPalette& palette : palettes_) release_palette(gl_, palette);
  palettes_.clear();
  scene_nodes_.clear();
}

GLuint GpuAsset::texture(int index, bool srgb) const {
  if (index < 0 || index >= static_cast<int>(textures_.size())) return 0;
  return (srgb ? textures_ : linear_textures_)[static_cast<size_t>(index)];
}

const std::vector<int>& GpuAsset::scene_nodes(int scene) const {
  if (scene < 0 || scene >= static_cast<int>(scene_nodes_.size())) return no_nodes_;
  return scene_nodes_[static_cast<size_t>(scene)];
}

}  // namespace glskin::gpu

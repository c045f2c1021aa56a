#include "viewer/material_info.hpp"

#include <cstdio>

namespace glskin::viewer {
namespace {

std::string format(const char* fmt, auto... values) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, fmt, values...);
  return buffer;
}

const char* alpha_mode_name(scene::AlphaMode mode) {
  switch (mode) {
    case scene::AlphaMode::Mask:
      return "MASK";
    case scene::AlphaMode::Blend:
      return "BLEND";
    default:
      return "OPAQUE";
  }
}

bool has_transform(const scene::TextureRef& ref) {
  const scene::TextureTransform& t = ref.transform;
  return t.offset != glm::vec2(0.0f) || t.rotation != 0.0f || t.scale != glm::vec2(1.0f) || t.texcoord >= 0;
}

// "baseColorTexture: texture 2 (image 1 'skin.png'), TEXCOORD_0" or "baseColorTexture: none".
std::string texture_line(const scene::Asset& asset, const char* slot, const scene::TextureRef& ref,
                         const char* scale_name) {
  if (ref.texture < 0) return format("%s: none", slot);
  std::string image;
  if (static_cast<size_t>(ref.texture) < asset.textures.size()) {
    const int i = asset.textures[static_cast<size_t>(ref.texture)].image;
    if (i >= 0 && static_cast<size_t>(i) < asset.images.size()) {
      const std::string& uri = asset.images[static_cast<size_t>(i)].uri;
      // A data: URI is the image itself, not a name worth a line.
      image = uri.empty() || uri.rfind("data:", 0) == 0 ? format(" (image %d, embedded)", i)
                                                        : format(" (image %d '%s')", i, uri.c_str());
    }
  }
  const int texcoord = ref.transform.texcoord >= 0 ? ref.transform.texcoord : ref.texcoord;
  std::string line = format("%s: texture %d%s, TEXCOORD_%d", slot, ref.texture, image.c_str(), texcoord);
  if (scale_name) line += format(", %s %.3g", scale_name, ref.scale);
  if (has_transform(ref)) {
    const scene::TextureTransform& t = ref.transform;
    line += format(", transform offset (%.3g, %.3g) rotation %.3g scale (%.3g, %.3g)", t.offset.x, t.offset.y,
                   t.rotation, t.scale.x, t.scale.y);
  }
  return line;
}

}  // namespace

std::vector<std::string> material_lines(const scene::Asset& asset,
                                        const std::vector<scene::Material>& materials,
                                        const PickedPrimitive& picked) {
  std::vector<std::string> lines;
  if (picked.node < 0 || picked.mesh < 0 || static_cast<size_t>(picked.mesh) >= asset.meshes.size())
    return lines;
  const auto& primitives = asset.meshes[static_cast<size_t>(picked.mesh)].primitives;
  if (picked.primitive < 0 || static_cast<size_t>(picked.primitive) >= primitives.size()) return lines;
  const int index = primitives[static_cast<size_t>(picked.primitive)].material;
  const scene::Node& node = asset.nodes[static_cast<size_t>(picked.node)];
  lines.push_back(format("node %d%s%s%s, mesh %d, primitive %d", picked.node, node.name.empty() ? "" : " '",
                         node.name.c_str(), node.name.empty() ? "" : "'", picked.mesh, picked.primitive));
  static const scene::Material kDefault;  // glTF 2.0 3.9.6: the default material
  const bool valid = index >= 0 && static_cast<size_t>(index) < materials.size();
  const scene::Material& m = valid ? materials[static_cast<size_t>(index)] : kDefault;
  if (valid)
    lines.push_back(m.name.empty() ? format("material %d", index)
                                   : format("material %d '%s'", index, m.name.c_str()));
  else
    lines.push_back("material: none (the glTF default material)");
  const glm::vec4& c = m.base_color_factor;
  lines.push_back(format("baseColorFactor %.3g %.3g %.3g %.3g", c.r, c.g, c.b, c.a));
  lines.push_back(format("metallicFactor %.3g  roughnessFactor %.3g", m.metallic_factor, m.roughness_factor));
  const glm::vec3& e = m.emissive_factor;
  lines.push_back(format("emissiveFactor %.3g %.3g %.3g", e.r, e.g, e.b));
  lines.push_back(texture_line(asset, "baseColorTexture", m.base_color, nullptr));
  lines.push_back(texture_line(asset, "metallicRoughnessTexture", m.metallic_roughness, nullptr));
  lines.push_back(texture_line(asset, "normalTexture", m.normal, "scale"));
  lines.push_back(texture_line(asset, "occlusionTexture", m.occlusion, "strength"));
  lines.push_back(texture_line(asset, "emissiveTexture", m.emissive, nullptr));
  std::string alpha = format("alphaMode %s", alpha_mode_name(m.alpha_mode));
  if (m.alpha_mode == scene::AlphaMode::Mask) alpha += format(", alphaCutoff %.3g", m.alpha_cutoff);
  alpha += m.double_sided ? ", double-sided" : ", single-sided";
  lines.push_back(alpha);
  std::string extensions;
  const auto add = [&](const std::string& name) { extensions += (extensions.empty() ? "" : ", ") + name; };
  if (m.unlit) add("KHR_materials_unlit");
  if (m.emissive_strength != 1.0f) add(format("KHR_materials_emissive_strength %.3g", m.emissive_strength));
  if (has_transform(m.base_color) || has_transform(m.metallic_roughness) || has_transform(m.normal) ||
      has_transform(m.occlusion) || has_transform(m.emissive))
    add("KHR_texture_transform");
  lines.push_back("extensions: " + (extensions.empty() ? std::string("none") : extensions));
  return lines;
}

}  // namespace glskin::viewer

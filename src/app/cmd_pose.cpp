// glskin pose: the CPU evaluation as JSON (world matrices, skinned positions), so an independent
// implementation can be compared with glskin on the same file and times.
#include "anim/pointer.hpp"
#include "app/cli.hpp"
#include "app/commands.hpp"
#include "app/json_writer.hpp"
#include "app/model_options.hpp"
#include "app/pose_source.hpp"
#include "gpu/skinning.hpp"
#include "image/atomic_file.hpp"
#include "scene/hierarchy.hpp"
#include "skin/dqs.hpp"
#include "skin/lbs.hpp"
#include "skin/morph.hpp"
#include "skin/tangents.hpp"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace glskin::app {
namespace {

CommandSpec make_spec() {
  CommandSpec spec = {
      "pose",
      "MODEL [options]",
      "Evaluates a model's animation on the CPU at the given times and prints JSON:\n"
      "  {\"animation\": {\"index\", \"name\", \"duration\"} | null,\n"
      "   \"frames\": [{\"time\", \"nodes\": [16 numbers, column-major world matrix | null per node],\n"
      "               \"meshes\": [{\"node\", \"mesh\", \"primitive\", \"skin\", \"positions\": [x0, y0, z0, "
      "...]}]}]}\n"
      "`positions` are the world-space positions of each primitive of every mesh node of the scene: morph\n"
      "targets first, then skinning (linear blend unless --skinning dqs) for a node with a skin (\"skin\" "
      "its\n"
      "index), else the node's world matrix (\"skin\": null); nodes outside the scene are null.\n"
      "Per frame also \"pointers\": {JSON pointer: value} for the clip's KHR_animation_pointer channels\n"
      "other than node TRS/weights (a number, an array, or a bool for visibility), and, when the file uses\n"
      "KHR_node_visibility, \"visible\": per node whether it is drawn (it and all its ancestors visible).",
      {
          {"animation", "INDEX|NAME", "animation to evaluate, or 'none' for the rest pose (default 0)"},
          {"times", "T0,T1,...", "times in seconds (default 0); clamped to the clip's keys"},
          {"scene", "N", "scene (default: the file's default scene)"},
          {"normals", "", "also write world-space normals (\"normals\")"},
          {"tangents", "",
           "also write world-space tangents (\"tangents\": x, y, z, w per vertex; [] without TANGENT)"},
          {"output", "FILE", "write the JSON to FILE instead of standard output"},
          {"overwrite", "", "replace FILE when it exists"},
          {"quiet", "", "print nothing on stderr but errors (no load warnings)"},
          {"skinning", "lbs|dqs", "linear blend (default) or dual-quaternion skinning of the positions"},
      },
      1,
      1};
  for (OptionSpec& o : pose_source_options()) spec.options.push_back(o);
  spec.options.push_back(resource_root_option());
  return spec;
}

const CommandSpec kSpec = make_spec();

// Moves positions (and normals, by the inverse-transpose, renormalized) from a node's space to the world.
void to_world(const glm::mat4& world, std::vector<glm::vec3>& positions, std::vector<glm::vec3>* normals) {
  for (glm::vec3& p : positions) p = glm::vec3(world * glm::vec4(p, 1.0f));
  if (normals == nullptr) return;
  const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(world)));
  for (glm::vec3& n : *normals) {
    const glm::vec3 moved = normal_matrix * n;
    const float len = glm::length(moved);
    n = len > 0.0f ? moved / len : moved;
  }
}

// Whether the file hides a node or animates visibility (then `pose` writes "visible").
bool uses_visibility(const scene::Asset& asset) {
  for (const scene::Node& n : asset.nodes)
    if (!n.visible) return true;
  for (const scene::Animation& a : asset.animations)
    for (const scene::PointerChannel& c : a.pointer_channels)
      if (c.target == scene::PointerTarget::NodeVisible) return true;
  return false;
}

// "pointers": {pointer: value} for the animation's pointer channels, as `values` holds them.
void write_pointers(JsonWriter& json, const scene::Asset& asset, int animation,
                    const anim::AnimatedValues& values) {
  json.key("pointers");
  json.begin_object();
  if (animation >= 0)
    for (const scene::PointerChannel& c : asset.animations[animation].pointer_channels) {
      float v[4];
      const int n = anim::read_pointer_value(values, c, v);
      json.key(c.pointer);
      if (c.target == scene::PointerTarget::NodeVisible && n == 1) {
        json.boolean(v[0] != 0.0f);
      } else if (n == 1) {
        json.value(v[0]);
      } else {
        json.begin_array();
        for (int i = 0; i < n; ++i) json.value(v[i]);
        json.end_array();
      }
    }
  json.end_object();
}

void write_vec4s(JsonWriter& json, const std::vector<glm::vec4>& v) {
  json.begin_array();
  for (const glm::vec4& t : v)
    for (int i = 0; i < 4; ++i) json.value(t[i]);
  json.end_array();
}

void write_vec3s(JsonWriter& json, const std::vector<glm::vec3>& v) {
  json.begin_array();
  for (const glm::vec3& p : v) {
    json.value(p.x);
    json.value(p.y);
    json.value(p.z);
  }
  json.end_array();
}

int pose(const Args& args, const scene::Asset* loaded) {
  ParsedArgs opt;
  if (std::string e = parse_args(kSpec, args, opt); !e.empty()) return fail_usage("pose", e);
  if (opt.help_requested()) {
    std::printf("%s", help_text(kSpec).c_str());
    return 0;
  }
  std::vector<float> times = {0.0f};
  if (auto t = opt.value("times"); t && !parse_float_list(*t, times))
    return fail_usage("pose", "--times " + *t + ": expected comma-separated seconds, e.g. 0,0.5,1");
  gpu::Skinning skinning = gpu::Skinning::Lbs;
  if (auto k = opt.value("skinning"); k && !gpu::parse_skinning(*k, skinning))
    return fail_usage("pose", "--skinning " + *k + ": expected lbs or dqs");
  const std::string output = opt.value_or("output", "");
  if (!output.empty() && !opt.has("overwrite") && std::filesystem::exists(output))
    return fail_usage("pose", output + " exists (use --overwrite to replace it)");

  const std::string path = opt.positional()[0];
  scene::Asset own;
  if (!loaded)
    if (std::string e = load_model(path, own, opt.has("quiet"), load_options(opt)); !e.empty())
      return fail_usage("pose", e);
  const scene::Asset& asset = loaded ? *loaded : own;
  int animation = -1, scene = 0;
  if (std::string e = select_animation(asset, opt.value_or("animation", ""), animation); !e.empty())
    return fail_usage("pose", e);
  if (std::string e = select_scene(asset, opt.value_or("scene", ""), scene); !e.empty())
    return fail_usage("pose", path + ": " + e);

  PoseSource poses;
  if (std::string e = poses.init(asset, animation, opt); !e.empty()) return fail_usage("pose", e);

  if (std::string e = check_vertex_budget(asset, scene, times.size(), "time", "to write", "pose"); !e.empty())
    return fail_usage("pose", path + ": " + e);
  const std::vector<int> in_scene = scene::scene_nodes(asset, scene);

  // Whole or absent: the JSON goes to a temporary beside FILE, renamed onto it once complete.
  std::FILE* out = stdout;
  image::AtomicFile file;
  if (!output.empty()) {
    if (std::string e = file.open(output); !e.empty()) return fail_usage("pose", e);
    out = file.get();
  }

  std::vector<char> shown(asset.nodes.size(), 0);
  for (int n : in_scene) shown[n] = 1;

  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec4> tangents;
  const bool with_normals = opt.has("normals");
  const bool with_tangents = opt.has("tangents");
  anim::PointerEvaluator pointers(asset);
  const bool with_visibility = uses_visibility(asset);
  JsonWriter json(out);
  json.begin_object();
  json.key("animation");
  if (animation < 0) {
    json.null();
  } else {
    const scene::Animation& a = asset.animations[animation];
    json.begin_object();
    json.key("index");
    json.value(animation);
    json.key("name");
    json.value(a.name);
    json.key("duration");
    json.value(a.duration);
    json.end_object();
  }
  json.key("frames");
  json.begin_array();
  for (float t : times) {
    const anim::Pose& pose = poses.evaluate(t);
    const anim::AnimatedValues& values = pointers.evaluate(animation, t);
    json.begin_object();
    json.key("time");
    json.value(t);
    write_pointers(json, asset, animation, values);
    if (with_visibility) {
      json.key("visible");
      json.begin_array();
      for (size_t n = 0; n < asset.nodes.size(); ++n) json.boolean(values.visible[n] != 0);
      json.end_array();
    }
    json.key("nodes");
    json.begin_array();
    for (size_t n = 0; n < asset.nodes.size(); ++n) {
      if (!shown[n]) {
        json.null();
        continue;
      }
      json.begin_array();
      const float* m = &pose.world[n][0][0];
      for (int i = 0; i < 16; ++i) json.value(m[i]);
      json.end_array();
    }
    json.end_array();
    json.key("meshes");
    json.begin_array();
    for (int n : in_scene) {
      const scene::Node& node = asset.nodes[n];
      if (node.mesh < 0) continue;
      const bool skinned = node.skin >= 0;
      const auto& primitives = asset.meshes[node.mesh].primitives;
      for (size_t p = 0; p < primitives.size(); ++p) {
        if (!skinned) {
          // Unskinned (a primitive's JOINTS_0 without a node skin is ignored, as in the renderer):
          // morphed in its own space, then moved by the node's world matrix.
          skin::morph_primitive(primitives[p], pose.morph_weights[n], positions,
                                with_normals ? &normals : nullptr);
          to_world(pose.world[n], positions, with_normals ? &normals : nullptr);
          if (with_tangents) {
            skin::morph_tangents(primitives[p], pose.morph_weights[n], tangents);
            skin::transform_tangents(pose.world[n], tangents);
          }
        } else if (skinning == gpu::Skinning::Dqs) {
          skin::skin_primitive_dqs(primitives[p], pose.palettes[node.skin], pose.morph_weights[n], positions,
                                   with_normals ? &normals : nullptr);
          if (with_tangents)
            skin::skin_tangents_dqs(primitives[p], pose.palettes[node.skin], pose.morph_weights[n], tangents);
        } else {
          skin::skin_primitive(primitives[p], pose.palettes[node.skin], pose.morph_weights[n], positions,
                               with_normals ? &normals : nullptr);
          if (with_tangents)
            skin::skin_tangents(primitives[p], pose.palettes[node.skin], pose.morph_weights[n], tangents);
        }
        json.begin_object();
        json.key("node");
        json.value(n);
        json.key("mesh");
        json.value(node.mesh);
        json.key("primitive");
        json.value(static_cast<int>(p));
        json.key("skin");
        if (skinned)
          json.value(node.skin);
        else
          json.null();
        json.key("positions");
        write_vec3s(json, positions);
        if (with_normals) {
          json.key("normals");
          write_vec3s(json, normals);
        }
        if (with_tangents) {
          json.key("tangents");
          write_vec4s(json, tangents);
        }
        json.end_object();
      }
    }
    json.end_array();
    json.end_object();
  }
  json.end_array();
  json.end_object();
  std::fputc('\n', out);
  if (std::ferror(out))
    return fail_usage("pose", "error writing " + (output.empty() ? "standard output" : output));
  if (!output.empty())
    if (std::string e = file.commit(); !e.empty()) return fail_usage("pose", e);
  return 0;
}

}  // namespace

int run_pose(const Args& args) {
  return pose(args, nullptr);
}
int run_pose_loaded(const Args& args, const scene::Asset& asset) {
  return pose(args, &asset);
}
const CommandSpec& pose_command_spec() {
  return kSpec;
}

}  // namespace glskin::app

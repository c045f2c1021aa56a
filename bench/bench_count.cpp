// A fixed number of frames of one phase, for valgrind --tool=callgrind (instructions are exact:
// Ir / (frames × joints)). Collection is switched on only around the measured loop, so run it with
// `valgrind --tool=callgrind --collect-atstart=no`. Outside valgrind it prints ns per frame too.
//
//   bench_count PHASE FRAMES [MODEL [ANIMATION]]
//   PHASE: frame | render | seek | sample | hierarchy | palette | lbs | lbs-grouped | dqs | blend |
//          blend-render | crossfade | crossfade-render
//
// MODEL: a joint count (the generated rig of bench/rig.hpp, default 64), `character` (the generated
// 43-joint, 58-node character of bench/character.hpp, clips 0 dance, 1 run, 2 idle) or a .gltf/.glb file.
// Figures are per skin joint (all skins' joints) and per vertex of the largest skinned primitive.
// frame = sample + hierarchy + palette at 60 Hz forward playback (looping); render = the same with the world
// pass restricted to anim::render_nodes (joints, mesh, camera and light nodes); seek = the frame at
// pseudo-random times; lbs/dqs = CPU skinning of the mesh with normals; lbs-grouped = LBS with the vertices
// grouped by influence count beforehand (skin/lbs_grouped.hpp); blend = a 50/50 blend of ANIMATION and the
// next clip (the same one where there is one clip) by anim::BlendEvaluator, crossfade = a fade from ANIMATION
// to the next clip over the whole run, both at 60 Hz forward; -render = the same with the world pass
// restricted to anim::render_nodes, as `glskin render --blend / --crossfade`.
#include "anim/blend/blend_evaluator.hpp"
#include "anim/evaluator.hpp"
#include "character.hpp"
#include "gltf/load.hpp"
#include "rig.hpp"
#include "skin/dqs.hpp"
#include "skin/lbs.hpp"
#include "skin/lbs_grouped.hpp"

#include <valgrind/callgrind.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace glskin;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr,
                 "usage: bench_count frame|render|sample|hierarchy|palette|seek|lbs|lbs-grouped|dqs FRAMES "
                 "[JOINTS|character|FILE [ANIMATION]]\n");
    return 2;
  }
  const std::string phase = argv[1];
  const int frames = std::atoi(argv[2]);
  const std::string model = argc > 3 ? argv[3] : "64";
  const int animation = argc > 4 ? std::atoi(argv[4]) : 0;
  scene::Asset asset;
  if (model == "character") {
    asset = bench::generated_character();
  } else if (model.find_first_not_of("0123456789") == std::string::npos) {
    asset = bench::generated_rig(std::atoi(model.c_str()), 4.0f, 2000);
  } else if (const std::string error = gltf::load(model, asset); !error.empty()) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 2;
  }
  if (animation < 0 || animation >= static_cast<int>(asset.animations.size())) {
    std::fprintf(stderr, "%s has no animation %d\n", model.c_str(), animation);
    return 2;
  }
  int joints = 0;
  for (const scene::Skin& skin : asset.skins) joints += static_cast<int>(skin.joints.size());
  // The largest skinned primitive, skinned with its node's palette.
  const scene::Primitive* prim = nullptr;
  int prim_skin = 0;
  for (const scene::Node& node : asset.nodes) {
    if (node.mesh < 0 || node.skin < 0) continue;
    for (const scene::Primitive& p : asset.meshes[node.mesh].primitives)
      if (!p.joints0.empty() && (!prim || p.positions.size() > prim->positions.size())) {
        prim = &p;
        prim_skin = node.skin;
      }
  }
  if (joints == 0 || !prim) {
    std::fprintf(stderr, "%s has no skin or no skinned primitive\n", model.c_str());
    return 2;
  }
  const int vertices = static_cast<int>(prim->positions.size());
  anim::Evaluator ev(asset);
  const float duration = asset.animations[animation].duration;

  std::vector<float> times(static_cast<size_t>(frames));
  uint32_t state = 7u;
  for (int f = 0; f < frames; ++f) {
    if (phase == "seek") {
      state = state * 1664525u + 1013904223u;
      times[f] = duration * static_cast<float>(state >> 8) / 16777216.0f;
    } else {
      times[f] = std::fmod(static_cast<float>(f) / 60.0f, duration);
    }
  }
  std::vector<glm::vec3> positions, normals;
  ev.evaluate(animation, 0.5f);
  const std::vector<glm::mat4>& palette = ev.pose().palettes[prim_skin];
  skin::skin_primitive(*prim, palette, {}, positions, &normals);  // warm-up: sizes outputs
  skin::skin_primitive_dqs(*prim, palette, {}, positions, &normals);
  const skin::LbsGroups groups = skin::group_influences(*prim, palette.size());  // prepared once
  skin::skin_primitive_grouped(*prim, groups, palette, {}, positions, &normals);
  const int probe = std::min(5, static_cast<int>(asset.nodes.size()) - 1);

  // The blend phases' evaluator, prepared (and warmed up) before the measured loop.
  const bool blending = phase.rfind("blend", 0) == 0 || phase.rfind("crossfade", 0) == 0;
  anim::BlendEvaluator blender;
  if (blending) {
    const int next = (animation + 1) % static_cast<int>(asset.animations.size());
    anim::BlendOptions options;
    if (phase.rfind("blend", 0) == 0) {
      options.blend = {{animation, 0.5f}, {next, 0.5f}};
    } else {
      options.has_crossfade = true;
      options.crossfade = {animation, next, 0.0f, static_cast<float>(frames) / 60.0f, false};
    }
    if (const std::string e = blender.init(asset, options); !e.empty()) {
      std::fprintf(stderr, "%s\n", e.c_str());
      return 2;
    }
    if (phase.size() > 7 && phase.compare(phase.size() - 7, 7, "-render") == 0)
      blender.restrict_world(anim::render_nodes(asset));
    blender.evaluate(0.5f);
  }

  float checksum = 0.0f;
  const auto start = std::chrono::steady_clock::now();
  CALLGRIND_START_INSTRUMENTATION;
  CALLGRIND_TOGGLE_COLLECT;
  if (phase == "render") {  // the frame as a renderer needs it: world matrices of render_nodes only
    ev.restrict_world(anim::render_nodes(asset));
    for (int f = 0; f < frames; ++f) checksum += ev.evaluate(animation, times[f]).palettes[prim_skin][0][3].x;
  } else if (blending) {
    for (int f = 0; f < frames; ++f)
      checksum += blender.evaluate(static_cast<float>(f) / 60.0f).palettes[prim_skin][0][3].x;
  } else if (phase == "frame" || phase == "seek") {
    for (int f = 0; f < frames; ++f) checksum += ev.evaluate(animation, times[f]).world[probe][3].x;
  } else if (phase == "sample") {
    for (int f = 0; f < frames; ++f) {
      ev.sample_local(animation, times[f]);
      checksum += ev.pose().local[probe].rotation.x;
    }
  } else if (phase == "hierarchy") {
    for (int f = 0; f < frames; ++f) {
      ev.update_world();
      checksum += ev.pose().world[probe][3].x;
    }
  } else if (phase == "palette") {
    for (int f = 0; f < frames; ++f) {
      ev.update_palettes();
      checksum += ev.pose().palettes[prim_skin][0][3].x;
    }
  } else if (phase == "lbs") {
    for (int f = 0; f < frames; ++f) {
      skin::skin_primitive(*prim, palette, {}, positions, &normals);
      checksum += positions[7].x;
    }
  } else if (phase == "lbs-grouped") {
    for (int f = 0; f < frames; ++f) {
      skin::skin_primitive_grouped(*prim, groups, palette, {}, positions, &normals);
      checksum += positions[7].x;
    }
  } else if (phase == "dqs") {
    for (int f = 0; f < frames; ++f) {
      skin::skin_primitive_dqs(*prim, palette, {}, positions, &normals);
      checksum += positions[7].x;
    }
  } else {
    std::fprintf(stderr, "unknown phase %s\n", phase.c_str());
    return 2;
  }
  CALLGRIND_TOGGLE_COLLECT;
  CALLGRIND_STOP_INSTRUMENTATION;
  const double ns =
      std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count();
  const bool per_vertex = phase == "lbs" || phase == "lbs-grouped" || phase == "dqs";
  const double units = static_cast<double>(frames) * (per_vertex ? vertices : joints);
  std::printf("phase %s frames %d %s %d nodes %zu ns_per_unit %.3f checksum %g\n", phase.c_str(), frames,
              per_vertex ? "vertices" : "joints", per_vertex ? vertices : joints, asset.nodes.size(),
              ns / units, checksum);
  return 0;
}

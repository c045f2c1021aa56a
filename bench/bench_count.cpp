// A fixed number of frames of one phase, for valgrind --tool=callgrind (instructions are exact:
// Ir / (frames × joints)). Collection is switched on only around the measured loop, so run it with
// `valgrind --tool=callgrind --collect-atstart=no`. Outside valgrind it prints ns per frame too.
//
//   bench_count PHASE FRAMES [JOINTS]     PHASE: frame | sample | hierarchy | palette | seek | lbs | dqs
//
// frame = sample + hierarchy + palette at 60 Hz forward playback of a 30 Hz-keyed clip (looping);
// seek = the same frame at pseudo-random times; lbs/dqs = CPU skinning of a 4-influence mesh with normals.
#include "anim/evaluator.hpp"
#include "rig.hpp"
#include "skin/dqs.hpp"
#include "skin/lbs.hpp"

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
    std::fprintf(stderr, "usage: bench_count frame|sample|hierarchy|palette|seek|lbs|dqs FRAMES [JOINTS]\n");
    return 2;
  }
  const std::string phase = argv[1];
  const int frames = std::atoi(argv[2]);
  const int joints = argc > 3 ? std::atoi(argv[3]) : 64;
  const int vertices = 2000;
  const float seconds = 4.0f;
  const scene::Asset asset = bench::generated_rig(joints, seconds, vertices);
  anim::Evaluator ev(asset);
  const float duration = asset.animations[0].duration;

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
  const scene::Primitive& prim = asset.meshes[0].primitives[0];
  std::vector<glm::vec3> positions, normals;
  ev.evaluate(0, 0.5f);
  skin::skin_primitive(prim, ev.pose().palettes[0], {}, positions, &normals);  // warm-up: sizes outputs
  skin::skin_primitive_dqs(prim, ev.pose().palettes[0], {}, positions, &normals);

  float checksum = 0.0f;
  const auto start = std::chrono::steady_clock::now();
  CALLGRIND_START_INSTRUMENTATION;
  CALLGRIND_TOGGLE_COLLECT;
  if (phase == "frame" || phase == "seek") {
    for (int f = 0; f < frames; ++f) checksum += ev.evaluate(0, times[f]).palettes[0][5][3].x;
  } else if (phase == "sample") {
    for (int f = 0; f < frames; ++f) {
      ev.sample_local(0, times[f]);
      checksum += ev.pose().local[5].rotation.x;
    }
  } else if (phase == "hierarchy") {
    for (int f = 0; f < frames; ++f) {
      ev.update_world();
      checksum += ev.pose().world[5][3].x;
    }
  } else if (phase == "palette") {
    for (int f = 0; f < frames; ++f) {
      ev.update_palettes();
      checksum += ev.pose().palettes[0][5][3].x;
    }
  } else if (phase == "lbs") {
    for (int f = 0; f < frames; ++f) {
      skin::skin_primitive(prim, ev.pose().palettes[0], {}, positions, &normals);
      checksum += positions[7].x;
    }
  } else if (phase == "dqs") {
    for (int f = 0; f < frames; ++f) {
      skin::skin_primitive_dqs(prim, ev.pose().palettes[0], {}, positions, &normals);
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
  const bool per_vertex = phase == "lbs" || phase == "dqs";
  const double units = static_cast<double>(frames) * (per_vertex ? vertices : joints);
  std::printf("phase %s frames %d %s %d ns_per_unit %.3f checksum %g\n", phase.c_str(), frames,
              per_vertex ? "vertices" : "joints", per_vertex ? vertices : joints, ns / units, checksum);
  return 0;
}

// The lecture's demo pictures: a registry of named demos, each a function that fills a DemoScene
// for a moment of its animation (still demos ignore the time).
#pragma once

#include "demo/demo_scene.hpp"

#include <string_view>
#include <vector>

namespace glskin::demo {

struct Demo {
  const char* name;     // "curves"
  const char* summary;  // one line for `glskin demo --list`
  float duration;       // seconds of animation; 0 = a still picture (no --time / --frames)
  bool loops;           // the animation's end is its start (frames are spread over [0, duration))
  float default_time;   // the moment a single picture shows
  // Fills `scene` for `time` (in [0, duration]) and an image of aspect width / height.
  void (*build)(float time, float aspect, DemoScene& scene);
};

const std::vector<Demo>& all_demos();
// nullptr when there is no demo of that name.
const Demo* find_demo(std::string_view name);

// The times of `frames` frames: loops: i · duration / frames; else spread over [0, duration] both ends
// included (a single frame is the default time).
std::vector<float> demo_frame_times(const Demo& demo, int frames);

// One function per demo (demo_<name>.cpp).
void build_curves(float time, float aspect, DemoScene& scene);
void build_speed(float time, float aspect, DemoScene& scene);
void build_path_frames(float time, float aspect, DemoScene& scene);
void build_rotation(float time, float aspect, DemoScene& scene);
void build_ik(float time, float aspect, DemoScene& scene);
void build_twist(float time, float aspect, DemoScene& scene);

}  // namespace glskin::demo

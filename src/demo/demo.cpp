#include "demo/demo.hpp"

namespace glskin::demo {

const std::vector<Demo>& all_demos() {
  static const std::vector<Demo> kDemos = {
      {"curves", "Bezier, B-spline, Hermite and Catmull-Rom on the same control points, polygons drawn", 0.0f,
       false, 0.0f, build_curves},
      {"speed", "equal time steps along one spline: raw parameter, arc length, ease-in/ease-out", 0.0f, false,
       0.0f, build_speed},
      {"path-frames", "a plane on a torus knot with T/N/B frames: Frenet (twists) vs rotation-minimizing",
       12.0f, true, 1.5f, build_path_frames},
      {"rotation", "orientation trails between keys: Euler angles, slerp, squad; gimbal lock vs slerp", 4.0f,
       false, 1.3f, build_rotation},
      {"ik",
       "an arm reaching a target on a figure-eight: CCD, FABRIK, Jacobian transpose / pinv / DLS, two-bone",
       4.0f, true, 1.0f, build_ik},
      {"twist", "a limb twisted and bent: linear blend skinning (candy wrapper) vs dual-quaternion skinning",
       4.0f, false, 3.6f, build_twist},
  };
  return kDemos;
}

const Demo* find_demo(std::string_view name) {
  for (const Demo& demo : all_demos())
    if (name == demo.name) return &demo;
  return nullptr;
}

std::vector<float> demo_frame_times(const Demo& demo, int frames) {
  std::vector<float> times;
  if (frames <= 1) {
    times.push_back(demo.default_time);
    return times;
  }
  for (int i = 0; i < frames; ++i) {
    const float f = static_cast<float>(i);
    times.push_back(demo.loops ? demo.duration * f / static_cast<float>(frames)
                               : demo.duration * f / static_cast<float>(frames - 1));
  }
  return times;
}

}  // namespace glskin::demo

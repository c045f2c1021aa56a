// What the panel shows and changes, in one place: display toggles, the picked joint, the stats of the
// last frame and the messages. The app loop owns it; the panel and the key bindings edit it.
#pragma once

#include "gpu/shading_options.hpp"
#include "gpu/skinning.hpp"
#include "viewer/material_info.hpp"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace glskin::viewer {

struct Stats {
  double evaluate_us = 0.0;   // CPU animation evaluation of the last frame
  double frame_ms = 0.0;      // wall time between the last two frames
  double fps = 0.0;           // frames over the last half second
  int width = 0, height = 0;  // default framebuffer
  std::string backend, gl_renderer, gl_version;
};

struct ViewState {
  bool show_panel = true;
  bool show_help = false;
  bool show_skeleton = true;
  bool show_axes = false;
  bool show_joint_names = false;  // J: each joint's name beside it (with the skeleton)
  bool wireframe = false;
  bool show_normals = false;
  float normal_length = 0.05f;                  // fraction of the model's bounding radius
  gpu::Skinning skinning = gpu::Skinning::Lbs;  // D or the panel switches LBS / DQS
  int file_camera = -1;     // the model's glTF camera the view looks through (C, the panel), -1 = orbit
  int selected_joint = -1;  // index into Model::joint_nodes
  bool vsync = true;
  // The ground under the model (G) and the main directional light's shadow on it (S).
  bool show_ground = true;
  bool show_shadow = true;
  // Lights, exposure, tone mapping and the debug view (M cycles it; the panel edits all of it).
  gpu::ShadingOptions shading;
  // The primitive a left click hit (CPU ray test on the skinned mesh) and its material, as the panel
  // shows it (refreshed every frame: animated materials change).
  PickedPrimitive picked;
  std::vector<std::string> material_lines;
  // Blend mode: every clip at once, weighted (viewer::BlendMixer); one weight per clip of the file.
  bool blend = false;
  std::vector<float> blend_weights;
  // Inverse kinematics on top of the animation (or blend): the chain follows a target the user drags
  // (ctrl + left drag in the view).
  struct Ik {
    bool enabled = false;
    int root = -1, tip = -1;  // node indices (the panel offers the joints)
    int solver = -1;          // an anim::ik::Solver, -1 = the CLI's default (two-bone for 3 joints, else DLS)
    float weight = 1.0f;
    glm::vec3 target{0.0f};
    bool has_target = false;  // false: the target starts at the tip joint when the chain is made
    std::string error;        // the chain's problem (the tip does not descend from the root, ...)
    int iterations = 0;       // of the last solve
    float distance = 0.0f;    // tip → target after the last solve, world units
    bool reached = false;
  } ik;

  Stats stats;
  std::string path_field;  // the panel's file path text
  std::string error;       // the last load error, shown until the next successful load
  std::string message;     // the last screenshot path and the like
};

// A lecture demo on show instead of a model (the panel's view of viewer::DemoView).
struct DemoInfo {
  const char* name;
  const char* summary;
  const std::vector<std::string>* legend;
  float duration;  // 0 = a still picture
};

// Requests from the panel or the keys that the app loop carries out (they need the GL context, the
// window or a load).
struct Actions {
  bool open_path = false;  // load ViewState::path_field
  bool frame_all = false;
  bool screenshot = false;
  bool set_vsync = false;     // apply ViewState::vsync
  int select_animation = -2;  // -2 = no change, -1 = none, else an index
  bool ik_chain = false;      // rebuild the IK chain from ViewState::ik root and tip
};

}  // namespace glskin::viewer

// `glskin view`: the interactive window. cmd_view.cpp parses the command line into ViewerOptions.
#pragma once

#include "gpu/shading_options.hpp"
#include "gpu/skinning.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace glskin::viewer {

struct ViewerOptions {
  std::string model;      // "" = start empty (drop a file or type a path)
  std::string animation;  // "" = the first one, "none", an index or a name
  std::string demo;       // a lecture demo to show instead of a model (`glskin demo --list`)
  std::string joint;      // a joint to pick at the start: its node name or node index
  int width = 1280, height = 800;
  uint32_t background = 0x30343c;
  gpu::Skinning skinning = gpu::Skinning::Lbs;  // at the start (D and the panel switch it)
  gpu::ShadingOptions
      shading;  // lights, exposure, tone mapping, debug view at the start (as render's options)
  int ground = -1,
      shadow = -1;  // the ground grid and its shadow at the start: 1 on, 0 off, -1 on unless --no-ui
  int camera = -1;  // >= 0: start looking through the file's camera N (C and the panel switch it)
  // Scripting, for tests and batch pictures:
  std::optional<float> time;  // paused at this time (seconds), as `glskin render --time`
  int exit_after_frames = 0;  // > 0: render this many frames, then exit 0
  std::string screenshot;     // write the last frame's back buffer here (before the swap)
  std::string then_open;      // after the first frame, open this file as if it had been dropped
  std::string keys;           // after the first frame, press these keys (see App::press_scripted_keys)
  std::vector<float>
      pick;  // X,Y: after the first frame, click there (view pixels) and print the picked material
  int then_width = 0, then_height = 0;  // > 0: after the first frame, resize the window to this
  bool no_ui = false;                   // no panel, no help: the picture `render` makes
  bool quiet = false;
  std::string resource_root;  // gltf::LoadOptions::resource_root for every file opened
  // Blend and IK at the start, as `glskin render --blend` and `--ik-chain/--ik-target`:
  std::vector<float> blend_weights;  // non-empty: start in blend mode with these clip weights
  std::string ik_chain;              // "ROOT,TIP" joint names: start with IK on (as render --ik-chain)
  std::vector<float> ik_target;      // X,Y,Z (as render --ik-target)
};

// Runs the viewer until the window closes (or the scripted frames are done). Returns the exit code:
// 0, or 2 after a one-line message on stderr (no display, no GL 3.3, a bad initial --animation, a
// screenshot that cannot be written). A model that fails to load is not an exit: the error is shown
// in the window (and on stderr) and the viewer goes on.
int run_viewer(const ViewerOptions& options);

}  // namespace glskin::viewer

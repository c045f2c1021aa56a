// One render as a plain value: what `glskin render` parses from its flags and `glskin batch` from a
// jobs line, parsed once and checked before any model is loaded. Resolving it against a model
// (animation, times, camera) is render_plan.hpp; drawing the frames and handing them to the outputs is
// render_frames.hpp.
#pragma once

#include "app/cli.hpp"
#include "app/crowd.hpp"
#include "app/orbit.hpp"
#include "app/output_pattern.hpp"
#include "app/shard.hpp"
#include "context/context.hpp"
#include "gltf/load.hpp"
#include "gpu/renderer.hpp"

#include <string>

namespace glskin::app {

struct RenderJob {
  std::string model;
  gltf::LoadOptions load;  // --resource-root

  // What to play, resolved against the model by make_render_plan: the option texts as given.
  std::string animation, scene, time, frames, fps;
  std::string camera = "auto";
  Orbit orbit;              // --orbit: the camera turns about its target over the frames
  bool size_given = false;  // without --size a file camera's aspect ratio sets the width

  context::Backend backend = context::Backend::Auto;
  // Size, background and skinning; further shading options (lights, debug views) belong in here too,
  // or beside it as their own struct, so batch lines get them by parsing the same flags.
  gpu::RenderOptions render;
  bool crowd_mode = false;
  CrowdOptions crowd;

  // Outputs.
  std::string pattern_text;  // as given or defaulted, for messages
  OutputPattern pattern;
  bool contact_sheet = true;  // when more than one frame is rendered and the run is not sharded
  bool png_frames = true;     // false with --video and no --output/--output-dir: the video alone
  bool all_clips = false;     // --clips all: every animation in turn, a sheet each and an overview
  std::string annotations;    // --annotations FILE.json ("" for none)
  bool depth = false;         // --depth: 16-bit depth PNGs beside the frames
  std::string id_mask_text;   // --id-mask PATTERN ("" for none): 16-bit primitive-id PNGs
  OutputPattern id_mask;
  std::string video;        // --video FILE ("" for none): the format from the extension
  int crf = -1;             // --crf (-1: the format's default)
  double video_fps = 30.0;  // --fps as a number: the video's frame rate
  bool overwrite = false;
  Shard shard;  // which frames this run renders (their numbers stay those of the whole run)

  bool quiet = false;
  bool timings = false;  // print the per-stage cost of a frame
  // Read back through a ring of pixel buffers and write PNGs on a worker thread (render_frames.hpp); false
  // (--no-pipeline): each frame drawn, read and written in turn on one thread. The same files either way.
  bool pipeline = true;
  bool ground = false;  // --ground on: grid and shadow under the model (gpu::Ground)

  // Every option as given: PoseSource reads the blend and IK ones from it.
  ParsedArgs options;
};

// The options `glskin render` (and a render line of a batch) accepts.
const CommandSpec& render_command_spec();

// Fills `job` from parsed options (checked against render_command_spec()). `read_environment`: take
// the shard from GLSKIN_SHARD/GLSKIN_SHARDS when --shard is absent (the command line; a batch shards
// its jobs, not their frames). Returns "" or the one-line reason, e.g. "--size 12:34: expected WxH ...".
std::string parse_render_job(const ParsedArgs& options, bool read_environment, RenderJob& job);

}  // namespace glskin::app

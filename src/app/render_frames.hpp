// The frame loop of a render job: per frame of the plan, evaluate the pose, draw, read back, and hand the
// image to every sink. Pipelined (plan.pipelined, the default), frame n is read back through a ring of
// pixel buffers while frame n + 1 is drawn (gpu/readback_ring.hpp), so the sinks get each frame one
// iteration late, in the same order and with the same pixels; PNG frames are then encoded and written on
// a worker thread (encode_worker.hpp). Shared by `glskin render` and `glskin batch`; stops after the current
// frame when SIGINT/SIGTERM arrive (interrupt.hpp).
#pragma once

#include "app/frame_sink.hpp"
#include "app/headless.hpp"
#include "app/render_job.hpp"
#include "app/render_plan.hpp"
#include "scene/asset.hpp"

#include <memory>
#include <string>
#include <vector>

namespace glskin::app {

using FrameSinks = std::vector<std::unique_ptr<FrameSink>>;

// The job's outputs: PNG frames, and the contact sheet when more than one frame is rendered, the job
// wants one and the run is not sharded (a sheet needs every frame).
FrameSinks make_frame_sinks(const RenderJob& job, const RenderPlan& plan, const scene::Asset& asset);

// Every file the sinks will write.
std::vector<std::string> sink_outputs(const FrameSinks& sinks);

// "" when none of `paths` exists (or `overwrite`), else "<path> exists (use --overwrite to replace it)".
std::string refuse_existing(const std::vector<std::string>& paths, bool overwrite);

// Creates the folders the outputs go to. Returns "" or the reason.
std::string make_output_folders(const std::vector<std::string>& paths);

struct RenderStats {
  int frames_written = 0;    // frames every sink took
  bool interrupted = false;  // stopped early by a signal (interrupt_signal())
  bool pipelined = false;    // read back through the ring (plan.pipelined and no sink wants depth)
  // Seconds on the frame loop's thread per stage, summed over every frame but the first: evaluate (poses,
  // crowd), skin upload (palettes), draw and MSAA resolve (submitting them; on the synchronous loop with
  // plan.stage_timings also waiting for them), read back (waiting for the pixels and copying them, with
  // unpremultiply), write (handing the frame to the sinks: the PNG encode and file write themselves unless
  // a background writer does them, and the sinks' finish()).
  double evaluate_s = 0, upload_s = 0, draw_s = 0, resolve_s = 0, read_s = 0, write_s = 0;
  double first_frame_s = 0;  // the first frame's stages together (llvmpipe compiles shaders on its draw)
  double loop_s = 0;         // the whole loop, wall clock, from the first evaluate to the sinks finished
  SinkTimings sinks;         // the PNG encode and file write, wherever they ran
};

// Draws plan.frames with `session` (which must hold `asset`'s upload) and hands each to the sinks, then
// finishes them (unless interrupted). `progress` draws a bar on stderr. Returns "" or the reason.
std::string render_frames(HeadlessSession& session, const scene::Asset& asset, RenderPlan& plan,
                          FrameSinks& sinks, bool progress, RenderStats& stats);

}  // namespace glskin::app

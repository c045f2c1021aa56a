// A RenderJob resolved against its loaded model: the clip, the scene, the time of every frame, which of
// them this run draws (its shard), the pose source and the camera. Made once per job; the frame loop
// (render_frames.hpp) only reads it, except for the pose source and crowd it steps.
#pragma once

#include "anim/pointer.hpp"
#include "app/camera_option.hpp"
#include "app/crowd.hpp"
#include "app/pose_source.hpp"
#include "app/render_job.hpp"
#include "gpu/camera.hpp"
#include "gpu/renderer.hpp"
#include "scene/asset.hpp"

#include <memory>
#include <string>
#include <vector>

namespace glskin::app {

struct RenderPlan {
  int animation = -1;
  int scene = 0;
  std::vector<float> times;   // the time of every frame of the whole (unsharded) run
  std::vector<int> frames;    // the frame numbers this run draws, ascending (all of them unless sharded)
  gpu::RenderOptions render;  // the job's, with the width a file camera's aspect ratio may have set
  PoseSource poses;
  std::unique_ptr<Crowd> crowd;
  gpu::Camera camera;      // fixed, unless file_camera follows a node
  FileCamera file_camera;  // camera < 0: not a file camera
  Orbit orbit;             // turns `camera` per frame
  // KHR_animation_pointer values (file cameras here; materials and lights for the renderer) and node
  // visibility, sampled per frame.
  std::unique_ptr<anim::PointerEvaluator> pointer_values;
  bool pipelined = true;  // job.pipeline: the frame loop reads frames back one frame late (PBO ring)
  // job.timings: the synchronous loop (not pipelined) waits for the draw and for the resolve, so each
  // stage's cost lands in its own figure instead of in the read back.
  bool stage_timings = false;
};

// Resolves `job` against `asset` (loaded from job.model). Prints a warning about a file camera's aspect
// ratio unless job.quiet. Returns "" or the one-line reason.
std::string make_render_plan(const RenderJob& job, const scene::Asset& asset, RenderPlan& plan);

}  // namespace glskin::app

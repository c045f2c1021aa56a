#include "app/render_plan.hpp"

#include "app/model_options.hpp"
#include "video/video_format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace glskin::app {

std::string make_render_plan(const RenderJob& job, const scene::Asset& asset, RenderPlan& plan) {
  if (std::string e = select_animation(asset, job.animation, plan.animation); !e.empty()) return e;
  if (std::string e = select_scene(asset, job.scene, plan.scene); !e.empty()) return job.model + ": " + e;
  if (std::string e = frame_times(asset, plan.animation, job.time, job.frames, job.fps,
                                  !blend_requested(job.options), plan.times);
      !e.empty())
    return e;
  // Per frame: a frame is drawn and written before the next, so only one frame's work must be bounded.
  if (std::string e =
          check_vertex_budget(asset, plan.scene, job.crowd_mode ? static_cast<uint64_t>(job.crowd.count) : 1,
                              job.crowd_mode ? "crowd instance" : "frame", "to draw per frame", "render");
      !e.empty())
    return job.model + ": " + e;
  const int count = static_cast<int>(plan.times.size());
  if (count > 1 && !job.id_mask_text.empty() && !job.id_mask.has_number())
    return "--id-mask " + job.id_mask_text + ": rendering " + std::to_string(count) +
           " frames needs a frame number in the pattern, e.g. %04d";
  if (count > 1 && job.png_frames && !job.pattern.has_number())
    return "--output " + job.pattern_text + ": rendering " + std::to_string(count) +
           " frames needs a frame number in the pattern, e.g. %04d";
  plan.frames.clear();
  for (int i = 0; i < count; ++i)
    if (job.shard.selects(i)) plan.frames.push_back(i);

  if (std::string e = plan.poses.init(asset, plan.animation, job.options); !e.empty()) return e;
  // The renderer, the annotations and file cameras read joints, mesh, camera and light nodes only.
  plan.poses.restrict_world(anim::render_nodes(asset));
  plan.pointer_values = std::make_unique<anim::PointerEvaluator>(asset);
  plan.render = job.render;
  plan.orbit = job.orbit;
  plan.pipelined = job.pipeline;
  plan.stage_timings = job.timings;
  if (job.crowd_mode) plan.crowd = std::make_unique<Crowd>(asset, plan.scene, job.crowd);

  const int height = plan.render.height;
  if (is_file_camera(job.camera)) {
    if (std::string e = find_file_camera(job.camera, asset, plan.scene, plan.file_camera); !e.empty())
      return job.model + ": " + e;
    const float aspect = plan.file_camera.aspect;
    if (aspect > 0.0f && !job.size_given) {
      plan.render.width = std::clamp(static_cast<int>(std::lround(height * aspect)), 1, 16384);
    } else if (aspect > 0.0f && !job.quiet &&
               std::fabs(aspect - static_cast<float>(plan.render.width) / height) > 1e-3f * aspect) {
      std::fprintf(
          stderr,
          "warning: camera %d is made for aspect ratio %g, the image's is %g: its vertical view is kept\n",
          plan.file_camera.camera, aspect, static_cast<double>(plan.render.width) / height);
    }
  } else if (plan.crowd && job.camera == "auto") {
    glm::vec3 lo, hi;
    plan.crowd->bounds(lo, hi);
    plan.camera = gpu::frame_bounds(lo, hi, static_cast<float>(plan.render.width) / height);
  } else if (std::string e =
                 camera_from_option(job.camera, asset, plan.scene, plan.animation, plan.poses, plan.times,
                                    static_cast<float>(plan.render.width) / height, plan.camera);
             !e.empty()) {
    return e;
  }
  if (!job.video.empty()) {
    video::Format format;
    video::format_from_path(job.video, format);
    const bool yuv = format == video::Format::Mp4 || format == video::Format::Webm;
    if (yuv && (plan.render.width % 2 || plan.render.height % 2))
      return "--video " + job.video + ": " + video::format_name(format) +
             " (yuv420p) needs an even width and height, not " + std::to_string(plan.render.width) + "x" +
             std::to_string(plan.render.height);
  }
  return {};
}

}  // namespace glskin::app

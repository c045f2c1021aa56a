#include "app/render_frames.hpp"

#include "app/interrupt.hpp"
#include "gpu/depth_readback.hpp"
#include "gpu/ground.hpp"
#include "gpu/id_pass.hpp"
#include "image/premultiplied.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <set>

namespace glskin::app {
namespace {

void print_progress(int done, int total) {
  constexpr int kWidth = 30;
  const int filled = done * kWidth / total;
  std::fprintf(stderr, "\rrendering [%s%s] %d/%d", std::string(filled, '#').c_str(),
               std::string(kWidth - filled, '.').c_str(), done, total);
  if (done == total) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point& start) {
  const Clock::time_point now = Clock::now();
  const double s = std::chrono::duration<double>(now - start).count();
  start = now;
  return s;
}

}  // namespace

FrameSinks make_frame_sinks(const RenderJob& job, const RenderPlan& plan, const scene::Asset& asset) {
  FrameSinks sinks;
  const int count = static_cast<int>(plan.times.size());
  if (job.png_frames) {
    sinks.push_back(make_png_frames_sink(job.pattern, plan.frames));
    if (count > 1 && job.contact_sheet && !job.shard.active())
      sinks.push_back(make_contact_sheet_sink(job.pattern.sheet(), count));
  }
  if (job.depth) sinks.push_back(make_depth_sink(job.pattern.with_infix("depth_"), plan.frames));
  if (!job.id_mask_text.empty())  // the id table once, by the first shard
    sinks.push_back(make_mask_sink(job.id_mask, plan.frames,
                                   job.shard.index == 0 ? mask_table_path(job.id_mask) : "", asset,
                                   plan.scene));
  if (!job.annotations.empty())
    sinks.push_back(make_annotations_sink(job.annotations, asset, plan.scene,
                                          job.png_frames ? &job.pattern : nullptr, plan.render.width,
                                          plan.render.height));
  if (!job.video.empty()) sinks.push_back(make_video_sink(job.video, job.video_fps, job.crf, count));
  return sinks;
}

std::vector<std::string> sink_outputs(const FrameSinks& sinks) {
  std::vector<std::string> paths;
  for (const auto& sink : sinks) sink->outputs(paths);
  return paths;
}

std::string refuse_existing(const std::vector<std::string>& paths, bool overwrite) {
  if (overwrite) return {};
  for (const std::string& path : paths)
    if (std::filesystem::exists(path)) return path + " exists (use --overwrite to replace it)";
  return {};
}

std::string make_output_folders(const std::vector<std::string>& paths) {
  std::set<std::filesystem::path> folders;
  for (const std::string& path : paths) folders.insert(std::filesystem::path(path).parent_path());
  for (const std::filesystem::path& folder : folders) {
    if (folder.empty()) continue;
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    if (ec) return folder.string() + ": cannot create the folder: " + ec.message();
  }
  return {};
}

std::string render_frames(HeadlessSession& session, const scene::Asset& asset, RenderPlan& plan,
                          FrameSinks& sinks, bool progress, RenderStats& stats) {
  stats = RenderStats{};
  image::Image frame;
  bool want_depth = false;
  for (const auto& sink : sinks) want_depth = want_depth || sink->wants_depth();
  std::unique_ptr<gpu::DepthReadback> depth_reader;
  if (want_depth) depth_reader = std::make_unique<gpu::DepthReadback>(session.gl());
  std::vector<float> depth;
  std::unique_ptr<gpu::Ground> ground;
  if (plan.ground) ground = std::make_unique<gpu::Ground>(session.gl());
  bool want_ids = false;  // --id-mask
  for (const auto& sink : sinks) want_ids = want_ids || sink->wants_ids();
  std::unique_ptr<gpu::IdPass> id_pass;
  if (want_ids) id_pass = std::make_unique<gpu::IdPass>(session.gl());
  std::vector<uint32_t> ids;
  const int total = static_cast<int>(plan.frames.size());
  for (int n = 0; n < total; ++n) {
    const int index = plan.frames[static_cast<size_t>(n)];
    const float time = plan.times[static_cast<size_t>(index)];
    Clock::time_point t = Clock::now();
    // A crowd evaluates its own instances; the pose is still needed when the file's camera moves.
    const anim::Pose* pose = plan.crowd && plan.file_camera.camera < 0 ? nullptr : &plan.poses.evaluate(time);
    const anim::AnimatedValues& animated = plan.pointer_values->evaluate(plan.animation, time);
    plan.render.visible = &animated.visible;
    plan.render.materials = &animated.materials;  // KHR_animation_pointer material and light values
    plan.render.lights = &animated.lights;
    if (plan.file_camera.camera >= 0)
      plan.camera = file_camera_view(asset, plan.file_camera, *pose, &animated);
    // The turn depends on the frame's number in the whole run, so shards turn alike.
    const gpu::Camera camera =
        orbit_camera(plan.camera, plan.orbit, index, static_cast<int>(plan.times.size()));
    if (plan.crowd) plan.crowd->evaluate(time);
    stats.evaluate_s += seconds_since(t);
    if (plan.crowd) {
      if (std::string e = plan.crowd->draw(session.renderer(), camera, plan.render); !e.empty()) return e;
    } else if (ground) {  // --ground on: the shadow pass, the model, the ground
      if (std::string e = ground->draw_frame(session.renderer(), asset, plan.scene, *pose, camera,
                                             plan.render, *plan.ground);
          !e.empty())
        return e;
    } else if (std::string e = session.renderer().draw(asset, plan.scene, *pose, camera, plan.render);
               !e.empty()) {
      return e;
    }
    stats.draw_s += seconds_since(t);
    session.read_frame(frame);
    // Transparent: the framebuffer holds premultiplied colour; PNG wants straight alpha.
    if (plan.render.transparent_background) image::unpremultiply(frame);
    stats.read_s += seconds_since(t);
    if (depth_reader)
      if (std::string e = depth_reader->read(session.renderer().framebuffer(), camera, depth); !e.empty())
        return e;
    if (id_pass && pose)
      if (std::string e =
              id_pass->draw(session.renderer(), asset, plan.scene, *pose, camera, plan.render, ids);
          !e.empty())
        return e;
    const FrameInfo info{
        index, time, pose, &camera, depth_reader ? &depth : nullptr, id_pass ? &ids : nullptr};
    for (auto& sink : sinks)
      if (std::string e = sink->frame(info, frame); !e.empty()) return e;
    stats.write_s += seconds_since(t);
    ++stats.frames_written;
    if (progress) print_progress(n + 1, total);
    // Checked between frames: the frame just written is whole, the next is not begun.
    if (interrupted()) {
      if (progress) std::fprintf(stderr, "\n");
      stats.interrupted = true;
      return {};
    }
  }
  // Finishing (a sheet, a video's flush, GIF's palette and encoding) counts as writing.
  Clock::time_point t = Clock::now();
  for (auto& sink : sinks)
    if (std::string e = sink->finish(); !e.empty()) return e;
  stats.write_s += seconds_since(t);
  return {};
}

}  // namespace glskin::app

#include "app/render_frames.hpp"

#include "app/interrupt.hpp"
#include "app/stopwatch.hpp"
#include "gpu/depth_readback.hpp"
#include "gpu/ground.hpp"
#include "gpu/id_pass.hpp"
#include "gpu/readback_ring.hpp"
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

}  // namespace

FrameSinks make_frame_sinks(const RenderJob& job, const RenderPlan& plan, const scene::Asset& asset) {
  FrameSinks sinks;
  const int count = static_cast<int>(plan.times.size());
  if (job.png_frames) {
    sinks.push_back(make_png_frames_sink(job.pattern, plan.frames, job.pipeline));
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

namespace {

// A drawn frame on its way to the sinks. While its pixels wait in the read-back ring the pose source and
// the camera move on, so what FrameInfo points at is kept here by value (copied into reused storage).
struct InFlight {
  int index = 0;
  float time = 0.0f;
  gpu::Camera camera;
  bool has_pose = false;
  anim::Pose pose;
};

// Two buffers: frame n's is mapped once frame n + 1's read is queued behind it.
constexpr int kReadbackSlots = 2;

// One iteration's seconds per stage (the first iteration's go to first_frame_s).
struct StageTimes {
  double evaluate = 0, upload = 0, draw = 0, resolve = 0, read = 0, write = 0;
};

}  // namespace

std::string render_frames(HeadlessSession& session, const scene::Asset& asset, RenderPlan& plan,
                          FrameSinks& sinks, bool progress, RenderStats& stats) {
  stats = RenderStats{};
  Clock::time_point loop_start = Clock::now();
  image::Image frame;
  bool want_depth = false;
  bool want_ids = false;  // --id-mask
  for (const auto& sink : sinks) {
    want_depth = want_depth || sink->wants_depth();
    want_ids = want_ids || sink->wants_ids();
  }
  // The depth buffer and the id pass are read with their frame, at once: a run that wants either takes
  // the synchronous loop.
  const bool pipelined = plan.pipelined && !want_depth && !want_ids;
  stats.pipelined = pipelined;
  const gpu::GlApi& gl = session.gl();
  gpu::Renderer& renderer = session.renderer();
  std::unique_ptr<gpu::DepthReadback> depth_reader;
  if (want_depth) depth_reader = std::make_unique<gpu::DepthReadback>(gl);
  std::unique_ptr<gpu::ReadbackRing> ring;
  if (pipelined) ring = std::make_unique<gpu::ReadbackRing>(gl, kReadbackSlots);
  InFlight in_flight[kReadbackSlots];
  int oldest = 0;  // the iteration whose frame the ring returns next
  // Waits only where each stage's cost should be its own (--timings on the synchronous loop).
  const bool wait_stages = plan.stage_timings && !pipelined;
  std::vector<float> depth;
  std::unique_ptr<gpu::IdPass> id_pass;
  if (want_ids) id_pass = std::make_unique<gpu::IdPass>(gl);
  std::vector<uint32_t> ids;
  std::unique_ptr<gpu::Ground> ground;
  if (plan.ground) ground = std::make_unique<gpu::Ground>(gl);
  StageTimes times;
  Clock::time_point t = Clock::now();

  // Hands a read-back frame to every sink; the write time is the frame loop's share (a background
  // writer's encoding is its own, SinkTimings).
  const auto deliver = [&](int index, float time, const anim::Pose* pose,
                           const gpu::Camera& camera) -> std::string {
    // Transparent: the framebuffer holds premultiplied colour; PNG wants straight alpha.
    if (plan.render.transparent_background) image::unpremultiply(frame);
    times.read += seconds_since(t);
    const FrameInfo info{
        index, time, pose, &camera, depth_reader ? &depth : nullptr, id_pass ? &ids : nullptr};
    for (auto& sink : sinks)
      if (std::string e = sink->frame(info, frame); !e.empty()) return e;
    times.write += seconds_since(t);
    ++stats.frames_written;
    if (progress) print_progress(stats.frames_written, static_cast<int>(plan.frames.size()));
    return {};
  };
  const auto take_oldest = [&]() -> std::string {
    if (std::string e = ring->take(frame.rgba, frame.width, frame.height); !e.empty()) return e;
    const InFlight& f = in_flight[oldest % kReadbackSlots];
    ++oldest;
    return deliver(f.index, f.time, f.has_pose ? &f.pose : nullptr, f.camera);
  };
  const auto end_iteration = [&](bool first) {
    if (first) {
      stats.first_frame_s +=
          times.evaluate + times.upload + times.draw + times.resolve + times.read + times.write;
    } else {
      stats.evaluate_s += times.evaluate;
      stats.upload_s += times.upload;
      stats.draw_s += times.draw;
      stats.resolve_s += times.resolve;
      stats.read_s += times.read;
      stats.write_s += times.write;
    }
    times = StageTimes{};
  };

  const int total = static_cast<int>(plan.frames.size());
  for (int n = 0; n < total; ++n) {
    const int index = plan.frames[static_cast<size_t>(n)];
    const float time = plan.times[static_cast<size_t>(index)];
    t = Clock::now();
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
    times.evaluate += seconds_since(t);
    if (plan.crowd) {
      if (std::string e = plan.crowd->upload(renderer); !e.empty()) return e;
    } else {
      renderer.upload_skins(*pose);
    }
    times.upload += seconds_since(t);
    if (plan.crowd) {
      if (std::string e = plan.crowd->draw(renderer, camera, plan.render); !e.empty()) return e;
    } else if (ground) {  // --ground on: the shadow pass, the model, the ground
      if (std::string e =
              ground->draw_frame(renderer, asset, plan.scene, *pose, camera, plan.render, *plan.ground);
          !e.empty())
        return e;
    } else if (std::string e = renderer.draw(asset, plan.scene, *pose, camera, plan.render); !e.empty()) {
      return e;
    }
    if (wait_stages) gl.Finish();
    times.draw += seconds_since(t);
    renderer.framebuffer().resolve();
    if (wait_stages) gl.Finish();
    times.resolve += seconds_since(t);

    if (pipelined) {
      InFlight& f = in_flight[n % kReadbackSlots];
      f.index = index;
      f.time = time;
      f.camera = camera;
      f.has_pose = pose != nullptr;
      if (pose) f.pose = *pose;
      if (std::string e = ring->start(renderer.framebuffer()); !e.empty()) return e;
      times.read += seconds_since(t);
      // The ring full: the oldest frame (drawn an iteration ago, so most likely finished) to the sinks.
      if (ring->full())
        if (std::string e = take_oldest(); !e.empty()) return e;
    } else {
      renderer.framebuffer().read_resolved_rgba(frame.rgba);
      frame.width = renderer.framebuffer().width();
      frame.height = renderer.framebuffer().height();
      if (depth_reader)
        if (std::string e = depth_reader->read(renderer.framebuffer(), camera, depth); !e.empty()) return e;
      if (id_pass && pose)
        if (std::string e = id_pass->draw(renderer, asset, plan.scene, *pose, camera, plan.render, ids);
            !e.empty())
          return e;
      // The pose is the pose source's own, still current: handed over without a copy.
      if (std::string e = deliver(index, time, pose, camera); !e.empty()) return e;
    }
    end_iteration(n == 0);
    // Checked between frames: the frames drawn are whole (those still in the ring are read and handed
    // over), the next is not begun.
    if (interrupted()) {
      t = Clock::now();
      while (ring && ring->in_flight() > 0)
        if (std::string e = take_oldest(); !e.empty()) return e;
      if (progress) std::fprintf(stderr, "\n");
      stats.interrupted = true;
      stats.loop_s = seconds_since(loop_start);
      return {};
    }
  }
  t = Clock::now();
  while (ring && ring->in_flight() > 0)
    if (std::string e = take_oldest(); !e.empty()) return e;
  end_iteration(total == 1);
  // Finishing (a sheet, a video's flush, GIF's palette and encoding, the PNG writer's queue) counts as
  // writing.
  t = Clock::now();
  for (auto& sink : sinks)
    if (std::string e = sink->finish(); !e.empty()) return e;
  stats.write_s += seconds_since(t);
  for (const auto& sink : sinks) sink->add_timings(stats.sinks);
  stats.loop_s = seconds_since(loop_start);
  return {};
}

}  // namespace glskin::app

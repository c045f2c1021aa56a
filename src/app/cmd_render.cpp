// glskin render: animation frames headless to PNG, plus a contact sheet of them. The flags become a
// RenderJob (render_job.hpp), the job a plan against the loaded model (render_plan.hpp), and the frame
// loop hands each frame to the job's sinks (render_frames.hpp); `glskin batch` runs the same pieces.
#include "app/clip_overview.hpp"
#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "app/model_options.hpp"
#include "app/render_frames.hpp"
#include "app/stopwatch.hpp"
#include "gpu/environment.hpp"
#include "gpu/mip_cache.hpp"
#include "gpu/program_cache.hpp"
#include "image/png_io.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace glskin::app {
namespace {

// Start-up, for --timings: the model's load (on its own thread) beside the context and GL table, then the
// plans (the wait for the load, plans and sinks), the asset's upload (the shader programs' build is
// gpu::program_cache_stats().build_s, not in it), and all of it together up to the frame loop.
struct StartupTimes {
  double load_s = 0, context_s = 0, plan_s = 0, upload_s = 0, until_loop_s = 0;
};

void print_summary(const RenderJob& job, const RenderPlan& plan, const FrameSinks& sinks,
                   const HeadlessSession& session, const RenderStats& stats) {
  const int frames = stats.frames_written;
  if (frames > 0 && !job.png_frames) {
    std::printf("rendered %d frame%s\n", frames, frames == 1 ? "" : "s");
  } else if (frames > 0) {
    const std::string first = job.pattern.frame(plan.frames.front());
    const std::string last = job.pattern.frame(plan.frames[static_cast<size_t>(frames - 1)]);
    std::printf("wrote %d frame%s: %s%s%s%s\n", frames, frames == 1 ? "" : "s", first.c_str(),
                frames > 1 ? " .. " : "", frames > 1 ? last.c_str() : "",
                job.shard.active() ? (" (shard " + job.shard.text() + ")").c_str() : "");
  } else {
    std::printf("wrote no frames%s\n",
                job.shard.active() ? (" (shard " + job.shard.text() + ")").c_str() : "");
  }
  for (const auto& sink : sinks)
    if (std::string s = sink->summary(); !s.empty()) std::printf("%s\n", s.c_str());
  // The frame loop's wall clock: every stage, the writing and the first frame's shader compile included.
  std::printf("%dx%d on %s: %.1f frames/s (frame loop, first frame to last file written%s)\n",
              plan.render.width, plan.render.height, session.backend_name().c_str(),
              frames / std::max(stats.loop_s, 1e-9), stats.pipelined ? ", pipelined" : "");
}

// Where the time of a run goes. Per-frame figures are means over the frames after the first, on the
// frame loop's thread; the PNG writer's on its own line (off the critical path when it has a thread).
void print_timings(const RenderStats& stats, const StartupTimes& startup,
                   const gpu::ShadingOptions& shading) {
  if (shading.environment)
    std::printf("environment %s: load %.1f ms, prefilter %.1f ms (once per process)\n",
                shading.environment->name.c_str(), 1000.0 * shading.environment->load_seconds,
                1000.0 * shading.environment->prefilter_seconds);
  const gpu::ProgramCacheStats& cache = gpu::program_cache_stats();
  const std::string dir = gpu::program_cache_dir();
  std::string cache_note;
  if (dir.empty())
    cache_note = "program cache off";
  else if (cache.binary_formats == 0)
    cache_note = "no program cache: the driver offers no binary format";
  else
    cache_note = std::to_string(cache.loaded) + " from the program cache, " + std::to_string(cache.compiled) +
                 " compiled" +
                 (cache.rejected > 0 ? ", " + std::to_string(cache.rejected) + " invalid ignored" : "") +
                 "; " + dir;
  const gpu::MipCacheStats& mips = gpu::mip_cache_stats();
  std::printf(
      "start-up (ms): load %.1f beside context %.1f, then plan %.1f, shader programs %.1f (%d built: %s), "
      "upload %.1f (mipmaps %.1f: %d from the cache, %d generated%s), first frame %.1f (llvmpipe compiles "
      "the code of its draw, resolve and read back on their first use); %.1f from the command's start to "
      "the first frame drawn\n",
      1e3 * startup.load_s, 1e3 * startup.context_s, 1e3 * startup.plan_s, 1e3 * cache.build_s,
      cache.loaded + cache.compiled, cache_note.c_str(), 1e3 * startup.upload_s, 1e3 * mips.seconds,
      mips.loaded, mips.generated,
      mips.rejected > 0 ? (", " + std::to_string(mips.rejected) + " invalid ignored").c_str() : "",
      1e3 * stats.first_frame_s, 1e3 * (startup.until_loop_s + stats.first_frame_s));
  const double n = std::max(stats.frames_written - 1, 1);
  std::printf(
      "per frame (ms): evaluate %.3f, skin upload %.3f, draw %.3f, resolve %.3f, read back %.3f, write "
      "%.3f\n",
      1e3 * stats.evaluate_s / n, 1e3 * stats.upload_s / n, 1e3 * stats.draw_s / n, 1e3 * stats.resolve_s / n,
      1e3 * stats.read_s / n, 1e3 * stats.write_s / n);
  if (stats.sinks.encode_s > 0 || stats.sinks.write_s > 0) {
    const double all = std::max(stats.frames_written, 1);
    std::printf(
        "PNG frames (ms per frame, %s): encode %.3f, file write %.3f\n",
        stats.sinks.background ? "on the writer thread, beside the frame loop" : "inside the loop's write",
        1e3 * stats.sinks.encode_s / all, 1e3 * stats.sinks.write_s / all);
  }
  std::printf("frame loop: %d frames in %.3f s = %.1f frames/s (%s)\n", stats.frames_written, stats.loop_s,
              stats.frames_written / std::max(stats.loop_s, 1e-9),
              stats.pipelined ? "pipelined: pixel buffer ring, PNG writer thread"
                              : "synchronous, each stage waited for");
}

}  // namespace

// One clip's render within a run: the job (for --clips all, one per animation), its plan and its sinks.
struct Pass {
  RenderJob job;
  RenderPlan plan;
  FrameSinks sinks;
};

int run_render(const Args& args) {
  ParsedArgs opt;
  if (std::string e = parse_args(render_command_spec(), args, opt); !e.empty())
    return fail_usage("render", e);
  if (opt.help_requested()) {
    std::printf("%s", help_text(render_command_spec()).c_str());
    return 0;
  }
  RenderJob job;
  if (std::string e = parse_render_job(opt, true, job); !e.empty()) return fail_usage("render", e);

  StartupTimes startup;
  const Clock::time_point command_start = Clock::now();
  Clock::time_point t = command_start;
  // The model loads on a thread of its own while this one makes the GL context: both take tens of
  // milliseconds and neither needs the other (a refused run has then made a context for nothing).
  scene::Asset asset;
  std::string load_error;
  std::thread loader([&] {
    Clock::time_point load_start = Clock::now();
    load_error = load_model(job.model, asset, job.quiet, job.load);
    startup.load_s = seconds_since(load_start);
  });
  HeadlessSession session;
  const std::string open_error = session.open(job.backend);
  startup.context_s = seconds_since(t);
  loader.join();
  if (!load_error.empty()) return fail_usage("render", load_error);
  std::vector<std::unique_ptr<Pass>> passes;
  std::vector<ClipRow> rows;
  const int clips = job.all_clips ? static_cast<int>(asset.animations.size()) : 1;
  if (job.all_clips && clips == 0)
    return fail_usage("render", job.model + ": --clips all: the file has no animations");
  rows.resize(job.all_clips ? static_cast<size_t>(clips) : 0);
  std::vector<std::string> outputs;
  for (int c = 0; c < clips; ++c) {
    auto pass = std::make_unique<Pass>();
    pass->job = job;
    if (job.all_clips) {
      const scene::Animation& clip = asset.animations[static_cast<size_t>(c)];
      pass->job.animation = std::to_string(c);
      pass->job.pattern = job.pattern.with_infix(clip_file_name(clip.name, c) + "_");
      rows[static_cast<size_t>(c)].name = clip.name.empty() ? "animation " + std::to_string(c) : clip.name;
      rows[static_cast<size_t>(c)].duration = clip.duration - clip.start;
    }
    if (std::string e = make_render_plan(pass->job, asset, pass->plan); !e.empty())
      return fail_usage("render", e);
    pass->sinks = make_frame_sinks(pass->job, pass->plan, asset);
    if (job.all_clips) {
      rows[static_cast<size_t>(c)].frames = static_cast<int>(pass->plan.times.size());
      pass->sinks.push_back(
          make_clip_row_sink(rows[static_cast<size_t>(c)], rows[static_cast<size_t>(c)].frames));
    }
    for (const std::string& path : sink_outputs(pass->sinks)) outputs.push_back(path);
    passes.push_back(std::move(pass));
  }
  const std::string overview = job.pattern.named("clips");
  if (job.all_clips) outputs.push_back(overview);
  // Refuse before rendering anything, so a run never leaves half the frames replaced.
  if (std::string e = refuse_existing(outputs, job.overwrite); !e.empty()) return fail_usage("render", e);

  if (!open_error.empty()) return fail_usage("render", open_error);
  startup.plan_s = seconds_since(t);
  const double built_before = gpu::program_cache_stats().build_s;
  if (!job.quiet)
    std::fprintf(stderr, "backend: %s (%s)\n", session.backend_name().c_str(), session.gl_renderer().c_str());
  if (std::string e = session.renderer().upload(asset); !e.empty())
    return fail_usage("render", job.model + ": " + e);
  startup.upload_s = seconds_since(t) - (gpu::program_cache_stats().build_s - built_before);
  if (std::string e = make_output_folders(outputs); !e.empty()) return fail_usage("render", e);
  Clock::time_point loop_start = command_start;
  startup.until_loop_s = seconds_since(loop_start);

  install_interrupt_handlers();
  int written = 0, planned = 0;
  for (const auto& pass : passes) planned += static_cast<int>(pass->plan.frames.size());
  for (size_t c = 0; c < passes.size(); ++c) {
    Pass& pass = *passes[c];
    if (job.all_clips && !job.quiet)
      std::printf("clip %zu '%s': %.3f s, %zu frames\n", c, rows[c].name.c_str(), rows[c].duration,
                  pass.plan.times.size());
    const bool progress = !job.quiet && pass.plan.frames.size() > 1 && isatty(fileno(stderr));
    RenderStats stats;
    if (std::string e = render_frames(session, asset, pass.plan, pass.sinks, progress, stats); !e.empty())
      return fail_usage("render", e);
    written += stats.frames_written;
    if (stats.interrupted) {
      // Always said, even with --quiet: the run did not do what it was asked.
      std::fprintf(stderr, "glskin render: interrupted: wrote %d of %d frames\n", written, planned);
      return interrupt_exit_code();
    }
    if (!job.quiet) print_summary(pass.job, pass.plan, pass.sinks, session, stats);
    if (job.timings) print_timings(stats, startup, job.render.shading);
  }
  if (job.all_clips) {
    if (std::string e = image::write_png(overview, clip_overview(rows)); !e.empty())
      return fail_usage("render", e);
    if (!job.quiet)
      std::printf("clips overview: %s (%d rows; labels need the text renderer)\n", overview.c_str(), clips);
  }
  return 0;
}

}  // namespace glskin::app

// glskin render: animation frames headless to PNG, plus a contact sheet of them. The flags become a
// RenderJob (render_job.hpp), the job a plan against the loaded model (render_plan.hpp), and the frame
// loop hands each frame to the job's sinks (render_frames.hpp); `glskin batch` runs the same pieces.
#include "app/clip_overview.hpp"
#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "app/model_options.hpp"
#include "app/render_frames.hpp"
#include "gpu/environment.hpp"
#include "image/png_io.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace glskin::app {
namespace {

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
  const double n = std::max(frames, 1);
  std::printf(
      "%dx%d on %s: %.1f frames/s rendering (evaluate, draw, read back), %.1f ms/frame writing (PNG, sheet, "
      "video)\n",
      plan.render.width, plan.render.height, session.backend_name().c_str(),
      frames / std::max(stats.evaluate_s + stats.draw_s + stats.read_s, 1e-9), 1000.0 * stats.write_s / n);
}

void print_timings(const RenderStats& stats, const gpu::ShadingOptions& shading) {
  if (shading.environment)
    std::printf("environment %s: load %.1f ms, prefilter %.1f ms (once per process)\n",
                shading.environment->name.c_str(), 1000.0 * shading.environment->load_seconds,
                1000.0 * shading.environment->prefilter_seconds);
  const double n = std::max(stats.frames_written, 1);
  // GL queues the draw: part of its cost lands in the read back, which waits for it.
  std::printf("per frame (ms): evaluate %.3f, draw %.3f, read back %.3f, write %.3f\n",
              1000.0 * stats.evaluate_s / n, 1000.0 * stats.draw_s / n, 1000.0 * stats.read_s / n,
              1000.0 * stats.write_s / n);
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

  scene::Asset asset;
  if (std::string e = load_model(job.model, asset, job.quiet, job.load); !e.empty())
    return fail_usage("render", e);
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

  HeadlessSession session;
  if (std::string e = session.open(job.backend); !e.empty()) return fail_usage("render", e);
  if (!job.quiet)
    std::fprintf(stderr, "backend: %s (%s)\n", session.backend_name().c_str(), session.gl_renderer().c_str());
  if (std::string e = session.renderer().upload(asset); !e.empty())
    return fail_usage("render", job.model + ": " + e);
  if (std::string e = make_output_folders(outputs); !e.empty()) return fail_usage("render", e);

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
    if (job.timings) print_timings(stats, job.render.shading);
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

#include "app/batch_runner.hpp"

#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "app/model_options.hpp"
#include "app/render_frames.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <unordered_map>

namespace glskin::app {

const char* job_status_name(JobStatus status) {
  switch (status) {
    case JobStatus::Ok:
      return "ok";
    case JobStatus::Failed:
      return "failed";
    case JobStatus::Skipped:
      return "skipped";
    case JobStatus::Interrupted:
      return "interrupted";
    case JobStatus::NotRun:
      return "not run";
  }
  return "?";
}

namespace {

// What stays loaded between the jobs of one process.
struct Loaded {
  std::string model;  // path of `asset`, "" when none
  std::unique_ptr<scene::Asset> asset;
  std::unique_ptr<HeadlessSession> session;
  context::Backend backend = context::Backend::Auto;
  std::string uploaded;  // the model the session's renderer holds
};

// With --skip-existing: the sinks remade for what is missing: per-frame outputs (PNG frames, depth) for
// their missing frames only, whole-run outputs (sheet, annotations, video: each made of every frame) when
// absent, and every frame drawn again only when one of those must be made. Returns false when nothing is
// missing. Mirrors make_frame_sinks.
bool keep_missing(const RenderJob& job, const scene::Asset& asset, RenderPlan& plan, FrameSinks& sinks) {
  const auto missing_of = [&](const OutputPattern& pattern) {
    std::vector<int> missing;
    for (int i : plan.frames)
      if (!std::filesystem::exists(pattern.frame(i))) missing.push_back(i);
    return missing;
  };
  const auto absent = [](const std::string& path) { return !std::filesystem::exists(path); };
  const int count = static_cast<int>(plan.times.size());
  FrameSinks kept;
  std::vector<int> drawn;  // frames some per-frame output still needs
  bool whole_run = false;
  if (job.png_frames) {
    const std::vector<int> missing = missing_of(job.pattern);
    drawn.insert(drawn.end(), missing.begin(), missing.end());
    kept.push_back(make_png_frames_sink(job.pattern, missing, job.pipeline));
    if (count > 1 && job.contact_sheet && !job.shard.active() && absent(job.pattern.sheet())) {
      kept.push_back(make_contact_sheet_sink(job.pattern.sheet(), count));
      whole_run = true;
    }
  }
  if (job.depth) {
    const OutputPattern depth = job.pattern.with_infix("depth_");
    const std::vector<int> missing = missing_of(depth);
    drawn.insert(drawn.end(), missing.begin(), missing.end());
    kept.push_back(make_depth_sink(depth, missing));
  }
  if (!job.id_mask_text.empty()) {
    const std::vector<int> missing = missing_of(job.id_mask);
    drawn.insert(drawn.end(), missing.begin(), missing.end());
    const std::string table = job.shard.index == 0 ? mask_table_path(job.id_mask) : "";
    // The table is written after the last frame drawn: remade (from the frames drawn) when absent.
    const bool table_missing = !table.empty() && absent(table);
    if (!missing.empty() || table_missing)
      kept.push_back(make_mask_sink(job.id_mask, missing, table_missing ? table : "", asset, plan.scene));
    if (table_missing && drawn.empty()) drawn.push_back(plan.frames.front());
  }
  if (!job.annotations.empty() && absent(job.annotations)) {
    kept.push_back(make_annotations_sink(job.annotations, asset, plan.scene,
                                         job.png_frames ? &job.pattern : nullptr, plan.render.width,
                                         plan.render.height));
    whole_run = true;
  }
  if (!job.video.empty() && absent(job.video)) {
    kept.push_back(make_video_sink(job.video, job.video_fps, job.crf, count));
    whole_run = true;
  }
  if (drawn.empty() && !whole_run) return false;
  sinks = std::move(kept);
  if (!whole_run) {
    std::sort(drawn.begin(), drawn.end());
    drawn.erase(std::unique(drawn.begin(), drawn.end()), drawn.end());
    plan.frames = drawn;
  }
  return true;
}

// Makes `loaded` hold `path` (loading it unless it already does: jobs come model by model).
std::string load_once(Loaded& loaded, const std::string& path, bool quiet, const gltf::LoadOptions& load,
                      JobResult& result) {
  if (loaded.model == path) return {};
  loaded.asset.reset();  // one model at a time
  loaded.model.clear();
  auto asset = std::make_unique<scene::Asset>();
  result.loaded_model = true;
  if (std::string e = load_model(path, *asset, quiet, load); !e.empty()) return e;
  loaded.asset = std::move(asset);
  loaded.model = path;
  return {};
}

void run_render_job(const BatchJob& line, const BatchRunOptions& options, Loaded& loaded, JobResult& result) {
  ParsedArgs parsed;
  RenderJob job;
  // Checked when the file was read; parsed again here from the same words.
  if (std::string e = parse_args(render_command_spec(), line.args, parsed); !e.empty()) {
    result.error = e;
    return;
  }
  if (std::string e = parse_render_job(parsed, false, job); !e.empty()) {
    result.error = e;
    return;
  }
  job.overwrite = job.overwrite || options.overwrite;
  job.quiet = job.quiet || options.quiet;
  if (std::string e = load_once(loaded, job.model, job.quiet, job.load, result); !e.empty()) {
    result.error = e;
    return;
  }
  const scene::Asset& asset = *loaded.asset;
  RenderPlan plan;
  if (std::string e = make_render_plan(job, asset, plan); !e.empty()) {
    result.error = e;
    return;
  }
  FrameSinks sinks = make_frame_sinks(job, plan, asset);
  if (options.skip_existing && !keep_missing(job, asset, plan, sinks)) {
    result.status = JobStatus::Skipped;
    return;
  }
  const std::vector<std::string> outputs = sink_outputs(sinks);
  if (std::string e = refuse_existing(outputs, job.overwrite); !e.empty()) {
    result.error = e;
    return;
  }
  if (!loaded.session || (job.backend != context::Backend::Auto && job.backend != loaded.backend)) {
    loaded.session.reset();
    loaded.uploaded.clear();
    auto session = std::make_unique<HeadlessSession>();
    if (std::string e = session->open(job.backend); !e.empty()) {
      result.error = e;
      return;
    }
    loaded.session = std::move(session);
    loaded.backend = job.backend;
  }
  if (loaded.uploaded != job.model) {
    loaded.uploaded.clear();
    if (std::string e = loaded.session->renderer().upload(asset); !e.empty()) {
      result.error = job.model + ": " + e;
      return;
    }
    loaded.uploaded = job.model;
  }
  if (std::string e = make_output_folders(outputs); !e.empty()) {
    result.error = e;
    return;
  }
  RenderStats stats;
  const std::string e = render_frames(*loaded.session, asset, plan, sinks, false, stats);
  result.frames = stats.frames_written;
  if (!e.empty())
    result.error = e;
  else
    result.status = stats.interrupted ? JobStatus::Interrupted : JobStatus::Ok;
}

void run_pose_job(const BatchJob& line, const BatchRunOptions& options, Loaded& loaded, JobResult& result) {
  Args args = line.args;
  std::string output;
  for (size_t i = 0; i + 1 < args.size(); ++i)
    if (args[i] == "--output") output = args[i + 1];
  if (options.skip_existing && std::filesystem::exists(output)) {
    result.status = JobStatus::Skipped;
    return;
  }
  if (options.overwrite) args.push_back("--overwrite");
  if (options.quiet) args.push_back("--quiet");
  if (std::string e = make_output_folders({output}); !e.empty()) {
    result.error = e;
    return;
  }
  // The model as `pose` would load it (the same words, checked when the file was read).
  ParsedArgs parsed;
  if (std::string e = parse_args(pose_command_spec(), args, parsed); !e.empty()) {
    result.error = e;
    return;
  }
  if (std::string e =
          load_once(loaded, parsed.positional()[0], parsed.has("quiet"), load_options(parsed), result);
      !e.empty()) {
    result.error = e;
    return;
  }
  CapturedFailure failure;
  const int code = run_pose_loaded(args, *loaded.asset);
  if (code == 0) {
    result.status = JobStatus::Ok;
  } else {
    result.error = failure.message().empty() ? "pose exited " + std::to_string(code) : failure.message();
  }
}

}  // namespace

void run_batch_jobs(const std::vector<BatchJob>& jobs, const std::vector<int>& mine,
                    const BatchRunOptions& options, const std::function<void(const JobResult&)>& done) {
  // Model by model (in the order each first appears), each model's jobs in file order.
  std::vector<int> order = mine;
  std::unordered_map<std::string, size_t> rank;
  for (int i : order) rank.emplace(jobs[i].model, rank.size());
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return rank[jobs[a].model] < rank[jobs[b].model]; });

  Loaded loaded;
  using Clock = std::chrono::steady_clock;
  for (int i : order) {
    JobResult result;
    result.job = i;
    if (interrupted()) {
      done(result);  // NotRun
      continue;
    }
    result.status = JobStatus::Failed;
    const Clock::time_point start = Clock::now();
    if (jobs[i].command == "pose")
      run_pose_job(jobs[i], options, loaded, result);
    else
      run_render_job(jobs[i], options, loaded, result);
    result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    if (result.status == JobStatus::Failed && result.error.empty()) result.error = "failed";
    done(result);
  }
}

}  // namespace glskin::app

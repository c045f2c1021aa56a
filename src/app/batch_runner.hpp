// Runs batch jobs in this process: each model is loaded once for all its jobs here (the jobs are taken
// model by model), one headless GL context serves them all, and only one model's data, one job's plan
// and one frame are held at a time, so memory does not grow with the number of jobs.
#pragma once

#include "app/batch_jobs.hpp"

#include <functional>
#include <string>
#include <vector>

namespace glskin::app {

enum class JobStatus { Ok, Failed, Skipped, Interrupted, NotRun };
const char* job_status_name(JobStatus status);  // "ok", "failed", "skipped", "interrupted", "not run"

struct JobResult {
  int job = 0;  // index into the jobs
  JobStatus status = JobStatus::NotRun;
  int frames = 0;  // frames drawn
  double seconds = 0.0;
  bool loaded_model = false;  // this job read its model from the file (the others of it reuse it)
  std::string error;          // one line, for Failed
};

struct BatchRunOptions {
  bool skip_existing = false;  // skip what is already written (frame by frame for renders)
  bool overwrite = false;      // every job may replace its outputs
  bool quiet = false;
};

// Runs jobs[i] for every i of `mine` and calls `done` once per job, in the order they finish. After
// SIGINT/SIGTERM the job in progress stops after its current frame (Interrupted) and the rest are NotRun.
void run_batch_jobs(const std::vector<BatchJob>& jobs, const std::vector<int>& mine,
                    const BatchRunOptions& options, const std::function<void(const JobResult&)>& done);

}  // namespace glskin::app

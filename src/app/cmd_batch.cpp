// glskin batch: render and pose jobs from a JSON-lines file (batch_jobs.hpp), each model loaded once for
// its jobs, on N local worker processes, resumable (--skip-existing), shardable over machines (--shard),
// with a summary line and a JSON report of what ran, failed and was skipped.
#include "app/batch_jobs.hpp"
#include "app/batch_runner.hpp"
#include "app/cli.hpp"
#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "app/json_writer.hpp"
#include "app/shard.hpp"
#include "image/atomic_file.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

namespace glskin::app {
namespace {

const CommandSpec kSpec = {
    "batch",
    "JOBS.jsonl [options]",
    "Runs one render or pose job per line of JOBS.jsonl: a JSON object whose keys are the command's\n"
    "options without dashes, plus \"model\" and \"command\" (\"render\", the default, or \"pose\"), e.g.\n"
    "  {\"model\": \"assets/tentacle.gltf\", \"animation\": \"wave\", \"frames\": 4, \"size\": \"64x64\",\n"
    "   \"output\": \"out/wave_%04d.png\"}\n"
    "Paths are relative to the current folder. Exit 0 when every job ran or was skipped, 1 when any\n"
    "failed, 2 for a bad jobs file (nothing runs), 130/143 when interrupted.",
    {
        {"jobs", "N", "local worker processes (default 1); jobs are dealt round-robin"},
        {"skip-existing", "", "skip outputs already written (resume an interrupted batch)"},
        {"overwrite", "", "let every job replace its outputs"},
        {"report", "FILE",
         "write a JSON report of every job (status, frames, seconds, whether it loaded its model, error)"},
        {"shard", "K/N",
         "run only jobs j (counted from 0 in file order) with j mod N = K (default "
         "GLSKIN_SHARD/GLSKIN_SHARDS)"},
        {"quiet", "", "print nothing but errors and the summary line"},
    },
    1,
    1};

std::string one_line(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\t' || c == '\r') c = ' ';
  return text;
}

// A worker's results travel to the parent as lines "job TAB status TAB frames TAB seconds TAB loaded TAB
// error".
std::string encode(const JobResult& r) {
  std::ostringstream s;
  s << r.job << '\t' << static_cast<int>(r.status) << '\t' << r.frames << '\t' << r.seconds << '\t'
    << (r.loaded_model ? 1 : 0) << '\t' << one_line(r.error) << '\n';
  return s.str();
}

bool decode(const std::string& line, JobResult& r) {
  std::istringstream s(line);
  std::string job, status, frames, seconds, loaded;
  if (!std::getline(s, job, '\t') || !std::getline(s, status, '\t') || !std::getline(s, frames, '\t') ||
      !std::getline(s, seconds, '\t') || !std::getline(s, loaded, '\t'))
    return false;
  r.loaded_model = loaded == "1";
  std::getline(s, r.error);
  int st = 0;
  if (!parse_int(job, r.job) || !parse_int(status, st) || !parse_int(frames, r.frames) || st < 0 || st > 4)
    return false;
  r.status = static_cast<JobStatus>(st);
  r.seconds = std::strtod(seconds.c_str(), nullptr);
  return true;
}

void write_all(int fd, const std::string& text) {
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += static_cast<size_t>(n);
  }
}

struct Worker {
  pid_t pid = -1;
  int fd = -1;
  std::string pending;  // a partial line read so far
  std::vector<int> jobs;
};

void print_progress(int done, int total) {
  constexpr int kWidth = 30;
  const int filled = total > 0 ? done * kWidth / total : kWidth;
  std::fprintf(stderr, "\rbatch [%s%s] %d/%d jobs", std::string(filled, '#').c_str(),
               std::string(kWidth - filled, '.').c_str(), done, total);
  if (done == total) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

// Runs `mine` on `count` forked workers, calling `done` in the parent as results arrive. Forwards a
// SIGINT/SIGTERM to the workers, which stop after their current frame. A worker that dies leaves its
// unreported jobs Failed with the reason.
void run_on_workers(const std::vector<BatchJob>& jobs, const std::vector<int>& mine, int count,
                    const BatchRunOptions& options, const std::function<void(const JobResult&)>& done) {
  std::vector<Worker> workers(static_cast<size_t>(count));
  for (size_t p = 0; p < mine.size(); ++p) workers[p % workers.size()].jobs.push_back(mine[p]);
  std::fflush(stdout);
  std::fflush(stderr);
  for (Worker& w : workers) {
    if (w.jobs.empty()) continue;
    int fds[2];
    if (::pipe(fds) != 0) {
      for (int j : w.jobs)
        done(JobResult{j, JobStatus::Failed, 0, 0.0, false, "cannot start a worker: pipe failed"});
      w.jobs.clear();
      continue;
    }
    const pid_t pid = ::fork();
    if (pid == 0) {
      // The worker: no GL context exists before the fork; it makes its own. Its own process group:
      // signals reach it only through the parent (interrupt.hpp).
      ::setpgid(0, 0);
      forget_workers();
      ::close(fds[0]);
      for (const Worker& other : workers)
        if (other.fd >= 0) ::close(other.fd);
      run_batch_jobs(jobs, w.jobs, options, [&](const JobResult& r) { write_all(fds[1], encode(r)); });
      ::close(fds[1]);
      std::fflush(stdout);
      std::fflush(stderr);
      ::_exit(0);
    }
    ::close(fds[1]);
    if (pid < 0) {
      ::close(fds[0]);
      for (int j : w.jobs)
        done(JobResult{j, JobStatus::Failed, 0, 0.0, false, "cannot start a worker: fork failed"});
      w.jobs.clear();
      continue;
    }
    ::setpgid(pid, pid);  // as the child does: whichever runs first
    register_worker(pid);
    w.pid = pid;
    w.fd = fds[0];
  }

  std::vector<std::vector<char>> reported(workers.size());
  bool forwarded = false;
  while (true) {
    std::vector<pollfd> fds;
    std::vector<size_t> which;
    for (size_t i = 0; i < workers.size(); ++i)
      if (workers[i].fd >= 0) {
        fds.push_back({workers[i].fd, POLLIN, 0});
        which.push_back(i);
      }
    if (fds.empty()) break;
    if (interrupted() && !forwarded) {
      for (const Worker& w : workers)
        if (w.pid > 0) ::kill(w.pid, interrupt_signal());
      forwarded = true;
    }
    // A timeout, so a signal that lands between the check above and poll() is seen within 100 ms.
    if (::poll(fds.data(), fds.size(), 100) <= 0) continue;
    for (size_t k = 0; k < fds.size(); ++k) {
      if (!(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      Worker& w = workers[which[k]];
      char buffer[4096];
      const ssize_t n = ::read(w.fd, buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        ::close(w.fd);
        w.fd = -1;
        continue;
      }
      w.pending.append(buffer, static_cast<size_t>(n));
      size_t end;
      while ((end = w.pending.find('\n')) != std::string::npos) {
        JobResult r;
        if (decode(w.pending.substr(0, end), r)) {
          done(r);
          for (size_t j = 0; j < w.jobs.size(); ++j)
            if (w.jobs[j] == r.job) w.jobs[j] = -1;  // reported
        }
        w.pending.erase(0, end + 1);
      }
    }
  }
  for (Worker& w : workers) {
    if (w.pid <= 0) continue;
    int status = 0;
    while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
    }
    std::string why = "its worker process ended before reporting it";
    if (WIFSIGNALED(status))
      why = "its worker process was killed by signal " + std::to_string(WTERMSIG(status));
    for (int j : w.jobs)
      if (j >= 0)
        done(JobResult{j, interrupted() ? JobStatus::NotRun : JobStatus::Failed, 0, 0.0, false, why});
  }
}

std::string write_report(const std::string& path, const std::string& jobs_file, const Shard& shard,
                         int workers, const std::vector<BatchJob>& jobs,
                         const std::vector<JobResult>& results, const std::vector<char>& selected,
                         int counts[5], long frames, double seconds, bool was_interrupted) {
  image::AtomicFile file;
  if (std::string e = file.open(path); !e.empty()) return e;
  JsonWriter json(file.get());
  json.begin_object();
  json.key("jobs_file");
  json.value(jobs_file);
  json.key("shard");
  json.value(shard.text());
  json.key("workers");
  json.value(workers);
  json.key("status");
  json.value(std::string(was_interrupted ? "interrupted" : "complete"));
  json.key("summary");
  json.begin_object();
  const char* names[5] = {"ok", "failed", "skipped", "interrupted", "not_run"};
  for (int s = 0; s < 5; ++s) {
    json.key(names[s]);
    json.value(counts[s]);
  }
  json.key("frames");
  json.value(static_cast<double>(frames));
  json.key("seconds");
  json.value(seconds);
  // Model files read, over all workers: a model's jobs share one load per worker that runs any of them.
  int loads = 0;
  for (size_t i = 0; i < jobs.size(); ++i) loads += selected[i] && results[i].loaded_model ? 1 : 0;
  json.key("model_loads");
  json.value(loads);
  json.end_object();
  json.key("jobs");
  json.begin_array();
  for (size_t i = 0; i < jobs.size(); ++i) {
    if (!selected[i]) continue;  // another shard's
    const JobResult& r = results[i];
    json.begin_object();
    json.key("line");
    json.value(jobs[i].line);
    json.key("command");
    json.value(jobs[i].command);
    json.key("model");
    json.value(jobs[i].model);
    json.key("status");
    json.value(std::string(job_status_name(r.status)));
    json.key("frames");
    json.value(r.frames);
    json.key("seconds");
    json.value(r.seconds);
    json.key("loaded_model");
    json.boolean(r.loaded_model);
    if (!r.error.empty()) {
      json.key("error");
      json.value(r.error);
    }
    json.end_object();
  }
  json.end_array();
  json.end_object();
  std::fputc('\n', file.get());
  return file.commit();
}

}  // namespace

int run_batch(const Args& args) {
  ParsedArgs opt;
  if (std::string e = parse_args(kSpec, args, opt); !e.empty()) return fail_usage("batch", e);
  if (opt.help_requested()) {
    std::printf("%s", help_text(kSpec).c_str());
    return 0;
  }
  BatchRunOptions options;
  options.skip_existing = opt.has("skip-existing");
  options.overwrite = opt.has("overwrite");
  options.quiet = opt.has("quiet");
  if (options.skip_existing && options.overwrite)
    return fail_usage("batch", "give either --skip-existing or --overwrite, not both");
  int workers = 1;
  if (auto j = opt.value("jobs"); j && (!parse_int(*j, workers) || workers < 1 || workers > 256))
    return fail_usage("batch", "--jobs " + *j + ": expected a number of processes from 1 to 256");
  Shard shard;
  if (std::string e = shard_from_flag_or_environment(opt.value("shard"), shard); !e.empty())
    return fail_usage("batch", e);
  const std::string jobs_file = opt.positional()[0];
  std::vector<BatchJob> jobs;
  if (std::string e = read_batch_jobs(jobs_file, jobs); !e.empty()) return fail_usage("batch", e);

  std::vector<int> mine;
  std::vector<char> selected(jobs.size(), 0);
  for (size_t i = 0; i < jobs.size(); ++i)
    if (shard.selects(static_cast<long>(i))) {
      mine.push_back(static_cast<int>(i));
      selected[i] = 1;
    }
  workers = std::min<int>(workers, std::max<int>(1, static_cast<int>(mine.size())));

  install_interrupt_handlers();
  std::vector<JobResult> results(jobs.size());
  int counts[5] = {0, 0, 0, 0, 0};
  long frames = 0;
  int finished = 0;
  const bool progress = !options.quiet && isatty(fileno(stderr));
  auto done = [&](const JobResult& r) {
    if (r.job < 0 || static_cast<size_t>(r.job) >= jobs.size()) return;
    results[static_cast<size_t>(r.job)] = r;
    ++counts[static_cast<int>(r.status)];
    frames += r.frames;
    ++finished;
    if (r.status == JobStatus::Failed)
      std::fprintf(stderr, "%s%s:%d: %s\n", progress ? "\r" : "", jobs_file.c_str(), jobs[r.job].line,
                   r.error.c_str());
    if (progress) print_progress(finished, static_cast<int>(mine.size()));
  };
  const auto start = std::chrono::steady_clock::now();
  if (workers == 1)
    run_batch_jobs(jobs, mine, options, done);
  else
    run_on_workers(jobs, mine, workers, options, done);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::printf("batch: %zu job%s%s: %d ran, %d skipped, %d failed%s%s; %ld frames in %.2f s (%.1f frames/s)\n",
              mine.size(), mine.size() == 1 ? "" : "s",
              shard.active() ? (" (shard " + shard.text() + ")").c_str() : "", counts[0], counts[2],
              counts[1], counts[3] ? (", " + std::to_string(counts[3]) + " interrupted").c_str() : "",
              counts[4] ? (", " + std::to_string(counts[4]) + " not run").c_str() : "", frames, seconds,
              frames / std::max(seconds, 1e-9));
  std::fflush(stdout);
  if (auto report = opt.value("report"))
    if (std::string e = write_report(*report, jobs_file, shard, workers, jobs, results, selected, counts,
                                     frames, seconds, interrupted());
        !e.empty())
      return fail_usage("batch", e);
  if (interrupted()) return interrupt_exit_code();
  return counts[1] > 0 ? 1 : 0;
}

}  // namespace glskin::app

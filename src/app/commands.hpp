// The glskin subcommands. Each takes its arguments (after the subcommand name) and returns the exit
// code: 0 success, 1 a comparison failed, 2 bad usage or bad input (after a one-line message).
#pragma once

#include <string>
#include <vector>

namespace glskin::scene {
struct Asset;
}

namespace glskin::app {
struct CommandSpec;

using Args = std::vector<std::string>;

int run_info(const Args& args);
int run_render(const Args& args);
int run_pose(const Args& args);
// `pose` on a model already loaded (a batch loads each model once for all its jobs): `asset` is MODEL of
// `args` as load_model reads it with the args' load options.
int run_pose_loaded(const Args& args, const scene::Asset& asset);
const CommandSpec& pose_command_spec();
int run_compare(const Args& args);
int run_demo(const Args& args);
int run_view(const Args& args);
int run_batch(const Args& args);
int run_report(const Args& args);

// Prints "glskin <command>: <message>" on stderr and returns 2.
int fail_usage(const std::string& command, const std::string& message);

// While one is alive on this thread, fail_usage keeps its message here instead of printing it: a batch
// runs a subcommand as a job and puts its one-line error in the report.
class CapturedFailure {
 public:
  CapturedFailure();
  ~CapturedFailure();
  CapturedFailure(const CapturedFailure&) = delete;
  CapturedFailure& operator=(const CapturedFailure&) = delete;
  const std::string& message() const { return message_; }

 private:
  friend int fail_usage(const std::string&, const std::string&);
  CapturedFailure* previous_;
  std::string message_;
};

}  // namespace glskin::app

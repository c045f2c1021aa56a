// Runs a command and checks how it ended: its exit status, that stderr contains a text, and that its
// peak resident memory (getrusage of the child, ru_maxrss) stayed under a limit. A crash (signal)
// always fails. Usage: run_bounded MAX_MB EXIT_CODE STDERR_TEXT COMMAND [ARGS...]
// ("" as STDERR_TEXT = anything); a non-zero EXIT_CODE also requires exactly one line on stderr. Prints the
// measured figures, so a failure shows by how much.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: run_bounded MAX_MB EXIT_CODE STDERR_TEXT COMMAND [ARGS...]\n");
    return 2;
  }
  const long max_kb = std::atol(argv[1]) * 1024;
  const int want_exit = std::atoi(argv[2]);
  const std::string want_text = argv[3];

  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) return 2;
  const pid_t pid = fork();
  if (pid < 0) return 2;
  if (pid == 0) {
    dup2(pipe_fds[1], STDERR_FILENO);
    close(pipe_fds[0]);
    close(pipe_fds[1]);
    execv(argv[4], argv + 4);
    std::perror("execv");
    _exit(127);
  }
  close(pipe_fds[1]);
  std::string err;
  char chunk[4096];
  for (ssize_t n; (n = read(pipe_fds[0], chunk, sizeof chunk)) > 0;) err.append(chunk, size_t(n));
  close(pipe_fds[0]);

  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid) return 2;
  const long peak_kb = usage.ru_maxrss;  // kilobytes on Linux
  std::printf("peak RSS %ld MB (limit %ld MB); stderr: %s", peak_kb / 1024, max_kb / 1024,
              err.empty() ? "(empty)\n" : err.c_str());

  bool ok = true;
  if (!WIFEXITED(status)) {
    std::printf("FAIL: killed by signal %d\n", WTERMSIG(status));
    ok = false;
  } else if (WEXITSTATUS(status) != want_exit) {
    std::printf("FAIL: exit %d, expected %d\n", WEXITSTATUS(status), want_exit);
    ok = false;
  }
  // Bad input is one line on stderr (DESIGN.md), so a failing run must not print more.
  if (want_exit != 0 && std::count(err.begin(), err.end(), '\n') != 1) {
    std::printf("FAIL: expected one line on stderr\n");
    ok = false;
  }
  if (!want_text.empty() && err.find(want_text) == std::string::npos) {
    std::printf("FAIL: stderr does not contain \"%s\"\n", want_text.c_str());
    ok = false;
  }
  if (peak_kb > max_kb) {
    std::printf("FAIL: peak RSS over the limit\n");
    ok = false;
  }
  return ok ? 0 : 1;
}

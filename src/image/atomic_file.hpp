// Outputs are whole or absent: every file glskin writes goes to a temporary name in the same folder and
// is renamed onto its real name only when complete (rename(2) within one file system is atomic), so a
// killed or interrupted run never leaves a truncated PNG, sheet or JSON under a name a later step trusts.
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>

namespace glskin::image {

// The temporary beside `path`: "<dir>/.<name>.glskin-tmp-<pid>" (hidden, and never matching an output
// pattern's name, so --skip-existing cannot mistake it for a finished output).
std::string temporary_name(const std::string& path);

// A file being written under its temporary name. commit() renames it onto `path`; destroying it
// uncommitted (an error, an early return) removes the temporary. While open, its temporary is listed
// for remove_temporaries_now(), which a signal handler may call.
class AtomicFile {
 public:
  AtomicFile() = default;
  ~AtomicFile() { discard(); }
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // Creates the temporary for writing ("wb"). Returns "" or a one-line reason naming `path`.
  std::string open(const std::string& path);
  std::FILE* get() const { return file_; }
  // Flushes, closes and renames onto the real name. Returns "" or the reason (the temporary is removed).
  std::string commit();
  // Closes and removes the temporary (nothing happens to `path`).
  void discard();

 private:
  std::string path_, temporary_;
  std::FILE* file_ = nullptr;
  int slot_ = -1;
};

// Writes `size` bytes as the whole file `path` through an AtomicFile. Returns "" or the reason.
std::string write_file_atomic(const std::string& path, const void* data, size_t size);

// Unlinks every temporary an AtomicFile of this process holds open, after waiting (up to 0.2 s) for opens
// under way on other threads; no AtomicFile opens after it. Async-signal-safe (lock-free atomics,
// nanosleep, unlink(2) on fixed buffers): for the handler of a second Ctrl-C, which exits at once.
void remove_temporaries_now();

}  // namespace glskin::image

#include "image/atomic_file.hpp"

#include <time.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>

namespace glskin::image {
namespace {

// The temporaries open right now, in fixed buffers a signal handler can read without allocating. A
// process writes one file at a time per thread; 32 slots leave room for threads of a future caller.
constexpr int kSlots = 32;
constexpr size_t kPathMax = 4096;
struct Slot {
  std::atomic<int> state{0};  // 0 free, 1 being filled, 2 holds a temporary to remove
  char path[kPathMax];
};
Slot g_slots[kSlots];
// Files being opened right now, and whether remove_temporaries_now() has begun: with a writer thread the
// second Ctrl-C can land while another thread is inside fopen, so the handler waits for those opens and
// no new one starts (seq_cst on both sides: either the opener sees `g_removing` and gives up, or the
// remover sees the opener and waits until its slot lists the new file).
std::atomic<int> g_opening{0};
std::atomic<bool> g_removing{false};

int claim_slot(const std::string& temporary) {
  if (temporary.size() >= kPathMax) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (g_slots[i].state.compare_exchange_strong(expected, 1)) {
      std::memcpy(g_slots[i].path, temporary.c_str(), temporary.size() + 1);
      g_slots[i].state.store(2);
      return i;
    }
  }
  return -1;  // all busy: the file is still written atomically, only a second Ctrl-C would not clean it
}

void release_slot(int slot) {
  if (slot >= 0) g_slots[slot].state.store(0);
}

std::string reason(const char* fallback) {
  return errno != 0 ? std::strerror(errno) : fallback;
}

}  // namespace

std::string temporary_name(const std::string& path) {
  const std::filesystem::path p(path);
  const std::string name = "." + p.filename().string() + ".glskin-tmp-" + std::to_string(::getpid());
  return (p.parent_path() / name).string();
}

std::string AtomicFile::open(const std::string& path) {
  discard();
  path_ = path;
  temporary_ = temporary_name(path);
  g_opening.fetch_add(1);
  if (g_removing.load()) {
    g_opening.fetch_sub(1);
    return path + ": cannot write: the process is exiting";
  }
  // Listed before it exists, so a handler that runs after the fopen finds it.
  slot_ = claim_slot(temporary_);
  errno = 0;
  file_ = std::fopen(temporary_.c_str(), "wb");
  const std::string why = file_ ? "" : reason("fopen failed");
  g_opening.fetch_sub(1);
  if (!file_) {
    release_slot(slot_);
    slot_ = -1;
    return path + ": cannot write: " + why;
  }
  return {};
}

std::string AtomicFile::commit() {
  if (!file_) return path_ + ": cannot write: the file is not open";
  errno = 0;
  const bool flushed = std::fflush(file_) == 0 && !std::ferror(file_);
  const std::string write_error = flushed ? "" : reason("write failed");
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!flushed || !closed) {
    const std::string why = flushed ? reason("close failed") : write_error;
    std::remove(temporary_.c_str());
    release_slot(slot_);
    slot_ = -1;
    return path_ + ": cannot write: " + why;
  }
  errno = 0;
  const int renamed = std::rename(temporary_.c_str(), path_.c_str());
  const std::string rename_error = renamed == 0 ? "" : reason("rename failed");
  if (renamed != 0) std::remove(temporary_.c_str());
  release_slot(slot_);
  slot_ = -1;
  return renamed == 0 ? "" : path_ + ": cannot write: " + rename_error;
}

void AtomicFile::discard() {
  if (file_) {
    std::fclose(file_);
    file_ = nullptr;
    std::remove(temporary_.c_str());
  }
  release_slot(slot_);
  slot_ = -1;
}

std::string write_file_atomic(const std::string& path, const void* data, size_t size) {
  AtomicFile file;
  if (std::string e = file.open(path); !e.empty()) return e;
  errno = 0;
  if (size > 0 && std::fwrite(data, 1, size, file.get()) != size)
    return path + ": cannot write: " + reason("write failed");  // the destructor removes the temporary
  return file.commit();
}

void remove_temporaries_now() {
  g_removing.store(true);
  // Bounded: if the handler interrupted an open on its own thread, that open never finishes (and, with the
  // process exiting right after, never creates its file).
  for (int i = 0; i < 2000 && g_opening.load() != 0; ++i) {
    const timespec pause{0, 100000};  // 0.1 ms; nanosleep is async-signal-safe
    ::nanosleep(&pause, nullptr);
  }
  for (Slot& slot : g_slots)
    if (slot.state.load() == 2) ::unlink(slot.path);
}

}  // namespace glskin::image

#include "app/encode_worker.hpp"

#include "image/png_io.hpp"

#include <pthread.h>
#include <signal.h>

#include <algorithm>
#include <chrono>

namespace glskin::app {
namespace {

using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

}  // namespace

EncodeWorker::EncodeWorker(int depth) {
  if (depth <= 0) return;
  jobs_.resize(static_cast<size_t>(std::min(depth, 8)));
  // The thread starts with SIGINT and SIGTERM blocked (it inherits this thread's mask), so the handler
  // runs on the frame loop's thread, whose blocking calls it must interrupt.
  sigset_t block, previous;
  sigemptyset(&block);
  sigaddset(&block, SIGINT);
  sigaddset(&block, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &block, &previous);
  thread_ = std::thread(&EncodeWorker::run, this);
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
}

EncodeWorker::~EncodeWorker() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  work_.notify_one();
  thread_.join();
}

std::string EncodeWorker::write(const std::string& path, const image::Image& image,
                                std::vector<uint8_t>& file) {
  const Clock::time_point start = Clock::now();
  std::string error = image::encode_png(image, file);
  const Clock::time_point encoded = Clock::now();
  if (!error.empty()) return path + ": cannot write PNG: " + error;  // as image::write_png says it
  error = image::write_encoded_png(path, file);
  encode_s_ += seconds(start, encoded);
  write_s_ += seconds(encoded, Clock::now());
  if (error.empty()) ++written_;
  return error;
}

std::string EncodeWorker::submit(const std::string& path, const image::Image& image) {
  if (!thread_.joinable()) {
    if (!error_.empty()) return error_;
    error_ = write(path, image, file_);
    return error_;
  }
  std::unique_lock<std::mutex> lock(mutex_);
  space_.wait(lock, [&] { return queued_ < jobs_.size() || !error_.empty(); });
  if (!error_.empty()) return error_;
  Job& job = jobs_[(head_ + queued_) % jobs_.size()];
  lock.unlock();
  // The slot is the caller's alone until queued_ counts it: copied outside the lock, into reused storage.
  job.path = path;
  job.image.width = image.width;
  job.image.height = image.height;
  job.image.rgba.assign(image.rgba.begin(), image.rgba.end());
  lock.lock();
  ++queued_;
  lock.unlock();
  work_.notify_one();
  return {};
}

std::string EncodeWorker::drain() {
  if (!thread_.joinable()) return error_;
  std::unique_lock<std::mutex> lock(mutex_);
  space_.wait(lock, [&] { return queued_ == 0; });
  return error_;
}

void EncodeWorker::run() {
  std::vector<uint8_t> file;  // encoded bytes, reused frame to frame
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    work_.wait(lock, [&] { return queued_ > 0 || stop_; });
    if (queued_ == 0) return;  // stopping, and everything queued is written
    const Job& job = jobs_[head_];
    const bool failed = !error_.empty();
    lock.unlock();
    // After an error the rest is dropped: the synchronous loop would have stopped before drawing it.
    std::string error = failed ? std::string() : write(job.path, job.image, file);
    lock.lock();
    if (!error.empty()) error_ = error;
    head_ = (head_ + 1) % jobs_.size();
    --queued_;
    space_.notify_all();
  }
}

}  // namespace glskin::app

// PNG frames encoded and written on a worker thread, off the frame loop's critical path.
//
// The frame loop hands a frame over (one copy of its pixels into a buffer of a fixed pool) and goes on
// drawing; the worker encodes and writes the frames one at a time in the order they came, with the same
// encoder and the same whole-or-absent writes (image::write_encoded_png) as the synchronous path, so the
// files and their order are the same. The queue is bounded: a hand-over waits while `depth` frames are
// queued, so memory stays at `depth` frames whatever the speed of the disk. The first error stops the
// writing (later queued frames are dropped, as the synchronous loop would never have drawn them) and is
// returned by the next submit() or drain(). SIGINT and SIGTERM are blocked on the worker, so they reach
// the frame loop's thread as before (interrupt.hpp).
#pragma once

#include "image/image.hpp"

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace glskin::app {

class EncodeWorker {
 public:
  // depth 0: no thread, submit() encodes and writes at once (the synchronous path). Else 1..8 queued.
  explicit EncodeWorker(int depth);
  // Writes what is still queued (a run stopped by a signal keeps every frame it drew), then joins.
  ~EncodeWorker();
  EncodeWorker(const EncodeWorker&) = delete;
  EncodeWorker& operator=(const EncodeWorker&) = delete;

  // Queues `image` (copied) to be written as the PNG `path`. Returns "" or the first error so far.
  std::string submit(const std::string& path, const image::Image& image);
  // Waits until every queued frame is written. Returns "" or the first error.
  std::string drain();

  // Seconds spent encoding and writing files, summed over the frames (on the worker, when there is
  // one); complete after drain().
  double encode_s() const { return encode_s_; }
  double write_s() const { return write_s_; }
  int written() const { return written_; }

 private:
  struct Job {
    std::string path;
    image::Image image;
  };
  // Encodes and writes one frame with `file` as scratch; returns "" or the reason.
  std::string write(const std::string& path, const image::Image& image, std::vector<uint8_t>& file);
  void run();

  std::vector<Job> jobs_;      // the pool: a ring of `depth` jobs
  size_t head_ = 0;            // the oldest queued job
  size_t queued_ = 0;          // jobs queued or being written
  std::vector<uint8_t> file_;  // the synchronous path's encoded bytes, reused
  std::string error_;
  double encode_s_ = 0.0, write_s_ = 0.0;
  int written_ = 0;
  bool stop_ = false;
  std::mutex mutex_;
  std::condition_variable work_, space_;
  std::thread thread_;
};

}  // namespace glskin::app

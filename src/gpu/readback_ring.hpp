// Asynchronous read back of rendered frames through a ring of pixel buffer objects.
//
// glReadPixels into client memory makes the CPU wait for the frame to be drawn and then copies it; into a
// pixel buffer object it only queues the copy, with a fence after it. The frame loop starts the read of
// frame n, draws frame n + 1, and only then maps frame n's buffer, so on a GPU the transfer overlaps the
// next frame. On llvmpipe (Mesa 22.3) the MSAA resolve before the read already waits for every queued draw
// (measured here: a resolve of framebuffer A issued after draws into A and then B returns only when both
// are rasterized), so there the ring saves little beyond the wait inside glReadPixels and the separate row
// flip; what overlaps the rasterization on llvmpipe is work on other threads (the PNG writer).
#pragma once

#include "gpu/framebuffer.hpp"
#include "gpu/gl_api.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace glskin::gpu {

class ReadbackRing {
 public:
  static constexpr int kMaxSlots = 3;

  // `slots` (clamped to 1..kMaxSlots) reads in flight at most. Buffers are made on the first start().
  ReadbackRing(const GlApi& gl, int slots);
  ~ReadbackRing();
  ReadbackRing(const ReadbackRing&) = delete;
  ReadbackRing& operator=(const ReadbackRing&) = delete;

  int slots() const { return slots_; }
  int in_flight() const { return count_; }
  bool full() const { return count_ == slots_; }

  // Queues the read of fb's resolved colour (call Framebuffer::resolve() first) into the next free slot.
  // Returns "" or the reason (the ring is full: take() first; the framebuffer is invalid).
  std::string start(const Framebuffer& fb);

  // Waits for the oldest read in flight and copies it into `rgba` with rows top to bottom (GL's are
  // bottom-up), resized to width * height * 4 (allocating only when it grows); frees its slot.
  // Returns "" or the reason (nothing in flight, the buffer could not be mapped).
  std::string take(std::vector<uint8_t>& rgba, int& width, int& height);

 private:
  struct Slot {
    GLuint buffer = 0;
    GLsizeiptr capacity = 0;
    GLsync fence = nullptr;
    int width = 0, height = 0;
  };
  const GlApi& gl_;
  int slots_;
  Slot ring_[kMaxSlots];
  int first_ = 0;  // the oldest read in flight
  int count_ = 0;
};

}  // namespace glskin::gpu

#include "gpu/readback_ring.hpp"

#include <algorithm>
#include <cstring>

namespace glskin::gpu {

ReadbackRing::ReadbackRing(const GlApi& gl, int slots) : gl_(gl), slots_(std::clamp(slots, 1, kMaxSlots)) {}

ReadbackRing::~ReadbackRing() {
  for (Slot& slot : ring_) {
    if (slot.fence != nullptr) gl_.DeleteSync(slot.fence);
    if (slot.buffer != 0) gl_.DeleteBuffers(1, &slot.buffer);
  }
}

std::string ReadbackRing::start(const Framebuffer& fb) {
  if (full()) return "read back: every buffer of the ring is in flight";
  if (!fb.valid()) return "read back: the framebuffer is not allocated";
  Slot& slot = ring_[(first_ + count_) % slots_];
  const GLsizeiptr size = static_cast<GLsizeiptr>(fb.width()) * fb.height() * 4;
  if (slot.buffer == 0) gl_.GenBuffers(1, &slot.buffer);
  gl_.BindBuffer(GL_PIXEL_PACK_BUFFER, slot.buffer);
  if (slot.capacity < size) {
    // GL_STREAM_READ: written by GL once, read by the CPU once.
    gl_.BufferData(GL_PIXEL_PACK_BUFFER, size, nullptr, GL_STREAM_READ);
    slot.capacity = size;
  }
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, fb.resolved_fbo());
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_.ReadPixels(0, 0, fb.width(), fb.height(), GL_RGBA, GL_UNSIGNED_BYTE, nullptr);  // into the buffer
  // Unbound at once: any other glReadPixels (depth, screenshots) must write client memory again.
  gl_.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  slot.fence = gl_.FenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, fb.msaa_fbo());
  slot.width = fb.width();
  slot.height = fb.height();
  ++count_;
  return "";
}

std::string ReadbackRing::take(std::vector<uint8_t>& rgba, int& width, int& height) {
  if (count_ == 0) return "read back: no read in flight";
  Slot& slot = ring_[first_];
  first_ = (first_ + 1) % slots_;
  --count_;
  if (slot.fence != nullptr) {
    // The first wait flushes the queued commands (else a fence nobody flushed may never signal).
    GLbitfield flags = GL_SYNC_FLUSH_COMMANDS_BIT;
    while (gl_.ClientWaitSync(slot.fence, flags, 1000000000ull) == GL_TIMEOUT_EXPIRED) flags = 0;
    gl_.DeleteSync(slot.fence);
    slot.fence = nullptr;
  }
  width = slot.width;
  height = slot.height;
  const size_t row = static_cast<size_t>(width) * 4;
  const size_t size = row * static_cast<size_t>(height);
  rgba.resize(size);
  gl_.BindBuffer(GL_PIXEL_PACK_BUFFER, slot.buffer);
  const auto* pixels = static_cast<const uint8_t*>(
      gl_.MapBufferRange(GL_PIXEL_PACK_BUFFER, 0, static_cast<GLsizeiptr>(size), GL_MAP_READ_BIT));
  if (pixels == nullptr) {
    gl_.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    return "read back: cannot map the pixel buffer";
  }
  // GL's row 0 is the bottom one: copied in reverse row order, so row 0 is the top (one pass, no swap).
  for (int y = 0; y < height; ++y)
    std::memcpy(rgba.data() + static_cast<size_t>(y) * row,
                pixels + static_cast<size_t>(height - 1 - y) * row, row);
  gl_.UnmapBuffer(GL_PIXEL_PACK_BUFFER);
  gl_.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  return "";
}

}  // namespace glskin::gpu

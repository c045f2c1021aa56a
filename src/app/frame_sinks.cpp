#include "app/frame_selection.hpp"
#include "app/frame_sink.hpp"

#include "app/encode_worker.hpp"

#include "image/layout.hpp"
#include "image/png_io.hpp"
#include "video/video_writer.hpp"

#include <cstdio>

#include <algorithm>
#include <cmath>

namespace glskin::app {
namespace {

// Frames a background writer may hold queued: with the frame in the loop and the ones in the read-back
// ring, at most this many + 3 frames of pixels are alive at once.
constexpr int kQueuedPngFrames = 3;

class PngFramesSink final : public FrameSink {
 public:
  PngFramesSink(const OutputPattern& pattern, const std::vector<int>& frames, bool background)
      : selection_(pattern, frames), background_(background), writer_(background ? kQueuedPngFrames : 0) {}
  void outputs(std::vector<std::string>& paths) const override { selection_.outputs(paths); }
  std::string frame(const FrameInfo& info, const image::Image& rgba) override {
    if (!selection_.wants(info.index)) return {};
    return writer_.submit(selection_.path(info.index), rgba);
  }
  std::string finish() override { return writer_.drain(); }
  void add_timings(SinkTimings& t) const override {
    t.encode_s += writer_.encode_s();
    t.write_s += writer_.write_s();
    t.background = t.background || background_;
  }

 private:
  FrameSelection selection_;
  bool background_;
  EncodeWorker writer_;  // last: destroyed (queued frames written, thread joined) first
};

// At most this many frames go on the contact sheet, evenly spread over the rendered ones.
constexpr int kMaxSheetFrames = 48;
constexpr int kSheetCell = 256;

class ContactSheetSink final : public FrameSink {
 public:
  ContactSheetSink(const std::string& path, int frame_count)
      : path_(path), step_(std::max(1, (frame_count + kMaxSheetFrames - 1) / kMaxSheetFrames)) {}
  void outputs(std::vector<std::string>& paths) const override { paths.push_back(path_); }
  std::string frame(const FrameInfo& info, const image::Image& rgba) override {
    const int index = info.index;
    if (index % step_ != 0) return {};
    const float scale =
        std::min(1.0f, std::min(float(kSheetCell) / rgba.width, float(kSheetCell) / rgba.height));
    cells_.push_back(
        image::resize_box(rgba, std::max(1, int(rgba.width * scale)), std::max(1, int(rgba.height * scale))));
    captions_.push_back(image::time_caption(info.time));  // each cell's time, printed under it
    return {};
  }
  std::string finish() override {
    const image::Image sheet = image::contact_sheet(cells_, captions_, kSheetCell, kSheetCell, 0, 0x202226ff);
    return image::write_png(path_, sheet);
  }
  std::string summary() const override { return "contact sheet: " + path_; }

 private:
  std::string path_;
  int step_;
  std::vector<image::Image> cells_;
  std::vector<std::string> captions_;
};

class VideoSink final : public FrameSink {
 public:
  VideoSink(const std::string& path, double fps, int crf, int frame_count)
      : path_(path), frame_count_(frame_count) {
    settings_.fps = fps;
    settings_.crf = crf;
  }
  void outputs(std::vector<std::string>& paths) const override { paths.push_back(path_); }
  std::string frame(const FrameInfo&, const image::Image& rgba) override {
    // Opened on the first frame, when the size is known; the temporary lives until finish().
    if (!open_)
      if (std::string e = writer_.open(path_, rgba.width, rgba.height, settings_); !e.empty()) return e;
    open_ = true;
    ++frames_;
    return writer_.add_frame(rgba);
  }
  std::string finish() override { return open_ ? writer_.finish() : std::string(); }
  std::string summary() const override {
    char fps[32];
    std::snprintf(fps, sizeof fps, "%g", settings_.fps);
    return "video: " + path_ + " (" + video::format_name(writer_.format()) + ", " + std::to_string(frames_) +
           " frames at " + fps + " fps)";
  }

 private:
  std::string path_;
  int frame_count_;
  video::VideoSettings settings_;
  video::VideoWriter writer_;
  bool open_ = false;
  int frames_ = 0;
};

class DepthSink final : public FrameSink {
 public:
  DepthSink(const OutputPattern& pattern, const std::vector<int>& frames) : selection_(pattern, frames) {}
  void outputs(std::vector<std::string>& paths) const override { selection_.outputs(paths); }
  bool wants_depth() const override { return true; }
  std::string frame(const FrameInfo& info, const image::Image& rgba) override {
    if (!selection_.wants(info.index)) return {};  // as the PNG frames
    millimetres_.resize(info.depth->size());
    for (size_t i = 0; i < millimetres_.size(); ++i)
      millimetres_[i] = static_cast<uint16_t>(std::min(65535.0, std::round(1000.0 * (*info.depth)[i])));
    return image::write_png_gray16(selection_.path(info.index), rgba.width, rgba.height, millimetres_);
  }

 private:
  FrameSelection selection_;
  std::vector<uint16_t> millimetres_;  // reused frame to frame
};

}  // namespace

std::unique_ptr<FrameSink> make_depth_sink(const OutputPattern& pattern, const std::vector<int>& frames) {
  return std::make_unique<DepthSink>(pattern, frames);
}

std::unique_ptr<FrameSink> make_video_sink(const std::string& path, double fps, int crf, int frame_count) {
  return std::make_unique<VideoSink>(path, fps, crf, frame_count);
}

std::unique_ptr<FrameSink> make_png_frames_sink(const OutputPattern& pattern, const std::vector<int>& frames,
                                                bool background) {
  return std::make_unique<PngFramesSink>(pattern, frames, background);
}

std::unique_ptr<FrameSink> make_contact_sheet_sink(const std::string& path, int frame_count) {
  return std::make_unique<ContactSheetSink>(path, frame_count);
}

}  // namespace glskin::app

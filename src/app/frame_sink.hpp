// Where rendered frames go. The frame loop (render_frames.hpp) draws each frame once and hands it to
// every sink of the job; a new kind of output (video, annotations, depth) is a new sink, not another
// branch in the loop. Each sink names its files up front, so a run can refuse to replace them (or, in a
// batch, skip a job whose outputs all exist) before drawing anything.
#pragma once

#include "app/output_pattern.hpp"
#include "app/render_plan.hpp"
#include "image/image.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace glskin::app {

// What a sink may need of a frame besides its pixels.
struct FrameInfo {
  int index = 0;                        // the frame's number in the whole run
  float time = 0.0f;                    // plan.times[index]
  const anim::Pose* pose = nullptr;     // null for a crowd (its instances have their own)
  const gpu::Camera* camera = nullptr;  // the camera it was drawn with
  // Metres along the view axis per pixel (rows top to bottom, 0: nothing drawn); only for sinks that
  // want_depth(), else null.
  const std::vector<float>* depth = nullptr;
  // Primitive ids per pixel (gpu/id_pass.hpp; same layout), only for sinks that wants_ids(), else null.
  const std::vector<uint32_t>* ids = nullptr;
};

// Seconds a sink spent encoding images and writing files, summed over the run (for --timings).
struct SinkTimings {
  double encode_s = 0.0, write_s = 0.0;
  bool background = false;  // spent on a worker thread of its own, off the frame loop's critical path
};

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // Appends the files this sink will write for the plan's frames.
  virtual void outputs(std::vector<std::string>& paths) const = 0;
  // Frame number info.index of the whole run (at plan.times[index]); rows top to bottom, RGBA8. Frames
  // come in ascending order. Returns "" or the one-line reason, which stops the run.
  virtual std::string frame(const FrameInfo& info, const image::Image& rgba) = 0;
  // After the last frame (not when the run was interrupted or failed). Returns "" or the reason.
  virtual std::string finish() { return {}; }
  // What the summary line calls the outputs, e.g. "contact sheet: out/x_sheet.png"; "" for nothing.
  virtual std::string summary() const { return {}; }
  // Whether frame() needs info.depth (a read back of the depth buffer per frame).
  virtual bool wants_depth() const { return false; }
  // Whether frame() needs info.ids (the id pass, drawn per frame).
  virtual bool wants_ids() const { return false; }
  // Adds what it spent encoding and writing (after finish()); sinks that do not say add nothing.
  virtual void add_timings(SinkTimings&) const {}
};

// One PNG per frame of `frames`, named by the pattern with the frame's number (other frames handed to it
// are not written). `background`: encoded and written on a worker thread (encode_worker.hpp; the same
// files), finish() waits for them; else each frame() writes its file before it returns.
std::unique_ptr<FrameSink> make_png_frames_sink(const OutputPattern& pattern, const std::vector<int>& frames,
                                                bool background);

// A contact sheet of up to 48 of the `frame_count` frames (evenly spread), each scaled into 256 x 256.
std::unique_ptr<FrameSink> make_contact_sheet_sink(const std::string& path, int frame_count);

// A video of every frame (video/video_writer.hpp), at `fps`.
std::unique_ptr<FrameSink> make_video_sink(const std::string& path, double fps, int crf, int frame_count);

// --depth: per frame a 16-bit greyscale PNG (the pattern with "depth_" before the number) of the depth in
// millimetres (value = round(1000 x metres), 0 = nothing drawn, 65535 = 65.535 m or farther).
std::unique_ptr<FrameSink> make_depth_sink(const OutputPattern& pattern, const std::vector<int>& frames);

// --id-mask PATTERN (mask_sink.cpp): per frame of `frames` a 16-bit PNG of primitive ids, and the id table
// `table` (mask_table_path; "" = not written, e.g. by all shards but the first) after the last frame.
std::string mask_table_path(const OutputPattern& pattern);
std::unique_ptr<FrameSink> make_mask_sink(const OutputPattern& pattern, const std::vector<int>& frames,
                                          const std::string& table, const scene::Asset& asset, int scene);

// --annotations FILE.json: per frame the camera and every joint projected (annotations.cpp).
std::unique_ptr<FrameSink> make_annotations_sink(const std::string& path, const scene::Asset& asset,
                                                 int scene, const OutputPattern* frames, int width,
                                                 int height);

}  // namespace glskin::app

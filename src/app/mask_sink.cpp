// --id-mask PATTERN: per frame a 16-bit greyscale PNG of primitive ids (gpu/id_pass.hpp: drawn single-sampled
// at the colour frame's size, so ids are never blended; 0 = background, id = 1 + the primitive's draw
// index) and, once per run, the table of what each id is beside the frames (<pattern> with "ids" for the
// number, .json).
#include "app/frame_selection.hpp"
#include "app/frame_sink.hpp"
#include "app/json_writer.hpp"
#include "gpu/id_pass.hpp"
#include "image/atomic_file.hpp"
#include "image/png_io.hpp"

#include <filesystem>

namespace glskin::app {
namespace {

constexpr const char* kEncoding =
    "16-bit greyscale PNG, pixel-aligned with the colour frame: 0 = background, else 1 + the index of the "
    "primitive in \"ids\" (the mesh primitives of the scene's nodes in scene order)";
constexpr const char* kSampling =
    "ids are never blended: they are drawn single-sampled at the colour frame's size, so a pixel holds the "
    "id of the nearest surface covering its centre; the colour frame resolves 4 samples per pixel, so an "
    "edge pixel it shows partly covered has an id exactly when its centre is covered. MASK materials cut "
    "at their alphaCutoff, BLEND surfaces count where their alpha is at least 0.5/255 (the nearest one "
    "owns the pixel), hidden nodes (KHR_node_visibility) are not drawn but keep their ids";

class MaskSink final : public FrameSink {
 public:
  MaskSink(const OutputPattern& pattern, const std::vector<int>& frames, std::string table,
           const scene::Asset& asset, int scene)
      : selection_(pattern, frames),
        table_(std::move(table)),
        asset_(asset),
        draws_(gpu::id_draws(asset, scene)) {}

  void outputs(std::vector<std::string>& paths) const override {
    selection_.outputs(paths);
    if (!table_.empty()) paths.push_back(table_);
  }
  bool wants_ids() const override { return true; }
  std::string frame(const FrameInfo& info, const image::Image& rgba) override {
    if (draws_.size() > 65535) return "--id-mask: more than 65535 primitives do not fit a 16-bit id";
    if (!selection_.wants(info.index)) return {};
    ids16_.resize(info.ids->size());
    for (size_t i = 0; i < ids16_.size(); ++i) ids16_[i] = static_cast<uint16_t>((*info.ids)[i]);
    return image::write_png_gray16(selection_.path(info.index), rgba.width, rgba.height, ids16_);
  }
  std::string finish() override { return table_.empty() ? std::string() : write_table(); }
  std::string summary() const override { return table_.empty() ? std::string() : "mask ids: " + table_; }

 private:
  std::string write_table() const {
    image::AtomicFile file;
    if (std::string e = file.open(table_); !e.empty()) return e;
    JsonWriter j(file.get());
    j.begin_object();
    j.key("format");
    j.value(std::string("glskin mask ids 1"));
    j.key("encoding");
    j.value(std::string(kEncoding));
    j.key("sampling");
    j.value(std::string(kSampling));
    j.key("ids");
    j.begin_array();
    for (size_t i = 0; i < draws_.size(); ++i) {
      const gpu::IdDraw& d = draws_[i];
      j.begin_object();
      j.key("id");
      j.value(static_cast<int>(i + 1));
      j.key("node");
      j.value(d.node);
      j.key("node_name");
      j.value(asset_.nodes[static_cast<size_t>(d.node)].name);
      j.key("mesh");
      j.value(d.mesh);
      j.key("mesh_name");
      j.value(asset_.meshes[static_cast<size_t>(d.mesh)].name);
      j.key("primitive");
      j.value(d.primitive);
      j.end_object();
    }
    j.end_array();
    j.end_object();
    std::fputc('\n', file.get());
    return file.commit();
  }

  FrameSelection selection_;
  std::string table_;
  const scene::Asset& asset_;
  std::vector<gpu::IdDraw> draws_;
  std::vector<uint16_t> ids16_;  // reused frame to frame
};

}  // namespace

std::string mask_table_path(const OutputPattern& pattern) {
  return std::filesystem::path(pattern.named("ids")).replace_extension(".json").string();
}

std::unique_ptr<FrameSink> make_mask_sink(const OutputPattern& pattern, const std::vector<int>& frames,
                                          const std::string& table, const scene::Asset& asset, int scene) {
  return std::make_unique<MaskSink>(pattern, frames, table, asset, scene);
}

}  // namespace glskin::app

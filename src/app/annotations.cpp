// --annotations FILE.json: for datasets, per frame the camera (OpenCV intrinsics K and extrinsics R, t;
// OpenGL view and projection), every joint's world position and its projected pixel with a flag (in the
// image, occluded by the mesh, outside it, behind the camera), and the skinned mesh's 2D bounding box
// (computed by frame_annotation.hpp, which the Python module shares). The projection is the renderer's own
// (Camera::view and ::projection), so the pixels are where the joints are drawn.
#include "app/frame_annotation.hpp"
#include "app/frame_sink.hpp"
#include "app/json_writer.hpp"
#include "image/atomic_file.hpp"

#include <glm/gtc/type_ptr.hpp>

namespace glskin::app {
namespace {

constexpr const char* kPixels =
    "u right, v down, origin at the image's top-left corner; pixel (i, j) covers [i, i+1) x [j, j+1) and has "
    "its centre at (i + 0.5, j + 0.5): subtract 0.5 for OpenCV's integer pixel centres";
constexpr const char* kOpenCv =
    "x_cam = R X_world + t (R row-major); the camera looks along +Z with +X right and +Y down; "
    "[u, v, 1] ~ K x_cam (K row-major, square pixels: fx = fy = H / (2 tan(fov_y / 2)), cx = W / 2, cy = H / "
    "2)";
constexpr const char* kOpenGl =
    "view and projection column-major as glTF; eye space looks along -Z with +Y up; clip = projection view "
    "X_world, NDC in [-1, 1], u = (x_ndc + 1) W / 2, v = (1 - y_ndc) H / 2; depth = -z_eye in metres";
constexpr const char* kVisibility =
    "\"in_image\": the joint projects inside [0, W] x [0, H] and no other part of the mesh hides it; "
    "\"occluded\": it projects inside the image but the rendered surface at its pixel is nearer than it by "
    "more than its tolerance; \"outside\": in front of the camera but outside the image; \"behind\": not "
    "in front of the camera (no pixel)";
constexpr const char* kOcclusion =
    "per joint in the image, surface_depth is the rendered depth (metres along the view axis, 0 = nothing "
    "drawn) at the pixel holding it, and tolerance = r + 0.01 x the mesh's size: r is the largest distance "
    "this frame from the joint to a skinned vertex whose largest weight is the joint's (the reach of its "
    "own body part, whose surface always lies in front of it; a joint that is no vertex's largest weight "
    "takes the largest r of its parent and child joints), the size the diagonal of the skinned vertices' "
    "bounding box; occluded when surface_depth > 0 and surface_depth < depth - tolerance";

class AnnotationsSink final : public FrameSink {
 public:
  AnnotationsSink(const std::string& path, const scene::Asset& asset, int scene, const OutputPattern* frames,
                  int width, int height)
      : path_(path), asset_(asset), width_(width), height_(height), annotator_(asset, scene, width, height) {
    if (frames) frames_ = *frames, has_frames_ = true;
  }

  void outputs(std::vector<std::string>& paths) const override { paths.push_back(path_); }
  bool wants_depth() const override { return true; }  // the occlusion test

  std::string frame(const FrameInfo& info, const image::Image&) override {
    if (!json_) {
      if (std::string e = file_.open(path_); !e.empty()) return e;
      json_ = std::make_unique<JsonWriter>(file_.get());
      begin();
    }
    if (std::string e = annotator_.annotate(*info.pose, *info.camera, info.depth, annotation_); !e.empty())
      return path_ + ": " + e;
    const FrameAnnotation& a = annotation_;
    JsonWriter& j = *json_;
    j.begin_object();
    j.key("index");
    j.value(info.index);
    j.key("time");
    j.value(info.time);
    if (has_frames_) {
      j.key("image");
      j.value(frames_.frame(info.index));
    }
    write_camera(a);
    j.key("joints");
    j.begin_array();
    for (const JointAnnotation& joint : a.joints) {
      j.begin_object();
      j.key("world");
      write_vec(glm::value_ptr(joint.world), 3);
      j.key("depth");
      j.value(joint.depth);
      if (joint.has_pixel) {
        j.key("pixel");
        write_vec(glm::value_ptr(joint.pixel), 2);
      }
      if (joint.tested) {
        j.key("surface_depth");
        j.value(joint.surface_depth);
        j.key("tolerance");
        j.value(joint.tolerance);
      }
      j.key("visibility");
      j.value(std::string(joint_visibility_name(joint.visibility)));
      j.end_object();
    }
    j.end_array();
    j.key("bbox");
    if (a.has_bbox)
      write_vec(a.bbox, 4);
    else
      j.null();
    j.end_object();
    return {};
  }

  std::string finish() override {
    if (!json_) return {};
    json_->end_array();
    json_->end_object();
    std::fputc('\n', file_.get());
    return file_.commit();
  }

 private:
  void begin() {
    JsonWriter& j = *json_;
    j.begin_object();
    j.key("format");
    j.value(std::string("glskin annotations 1"));
    j.key("image");
    j.begin_object();
    j.key("width");
    j.value(width_);
    j.key("height");
    j.value(height_);
    j.end_object();
    j.key("conventions");
    j.begin_object();
    j.key("world");
    j.value(std::string("glTF: metres, right-handed, +Y up"));
    j.key("pixels");
    j.value(std::string(kPixels));
    j.key("opencv");
    j.value(std::string(kOpenCv));
    j.key("opengl");
    j.value(std::string(kOpenGl));
    j.key("visibility");
    j.value(std::string(kVisibility));
    j.key("occlusion");
    j.value(std::string(kOcclusion));
    j.key("bbox");
    j.value(
        std::string("[u_min, v_min, u_max, v_max] of the skinned vertices in front of the camera, clipped "
                    "to the image; null when none is in it"));
    j.end_object();
    j.key("joints");
    j.begin_array();
    for (int n : annotator_.joints()) {
      j.begin_object();
      j.key("node");
      j.value(n);
      j.key("name");
      j.value(asset_.nodes[static_cast<size_t>(n)].name);
      j.end_object();
    }
    j.end_array();
    j.key("frames");
    j.begin_array();
  }

  void write_vec(const double* v, int n) {
    json_->begin_array();
    for (int i = 0; i < n; ++i) json_->value(v[i]);
    json_->end_array();
  }

  void write_camera(const FrameAnnotation& a) {
    JsonWriter& j = *json_;
    j.key("camera");
    j.begin_object();
    j.key("K");
    write_vec(a.K, 9);
    j.key("R");
    write_vec(a.R, 9);
    j.key("t");
    write_vec(a.t, 3);
    j.key("view");
    write_vec(glm::value_ptr(a.view), 16);
    j.key("projection");
    write_vec(glm::value_ptr(a.projection), 16);
    j.key("fov_y_degrees");
    j.value(a.fov_y_degrees);
    j.end_object();
  }

  std::string path_;
  const scene::Asset& asset_;
  int width_, height_;
  OutputPattern frames_;
  bool has_frames_ = false;
  Annotator annotator_;
  FrameAnnotation annotation_;  // reused frame to frame
  image::AtomicFile file_;
  std::unique_ptr<JsonWriter> json_;
};

}  // namespace

std::unique_ptr<FrameSink> make_annotations_sink(const std::string& path, const scene::Asset& asset,
                                                 int scene, const OutputPattern* frames, int width,
                                                 int height) {
  return std::make_unique<AnnotationsSink>(path, asset, scene, frames, width, height);
}

}  // namespace glskin::app

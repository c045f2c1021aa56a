#include "render.hpp"

#include "app/camera_option.hpp"
#include "app/cli.hpp"
#include "app/environment_option.hpp"
#include "app/frame_annotation.hpp"
#include "app/pose_source.hpp"
#include "context/context.hpp"
#include "gpu/depth_readback.hpp"
#include "gpu/gl_api.hpp"
#include "gpu/renderer.hpp"

#include <vector>

namespace py = pybind11;

namespace glskin::python {

app::ParsedArgs pose_options(const py::kwargs& kwargs);  // glskin_module.cpp

namespace {

py::list numbers(const double* v, int n) {
  py::list out;
  for (int i = 0; i < n; ++i) out.append(v[i]);
  return out;
}

// The same keys and values as one frame of annotations.cpp's JSON.
py::dict annotation_dict(const scene::Asset& asset, const app::FrameAnnotation& a) {
  py::dict camera;
  camera["K"] = numbers(a.K, 9);
  camera["R"] = numbers(a.R, 9);
  camera["t"] = numbers(a.t, 3);
  camera["view"] = numbers(&a.view[0][0], 16);
  camera["projection"] = numbers(&a.projection[0][0], 16);
  camera["fov_y_degrees"] = a.fov_y_degrees;
  py::list joints;
  for (const app::JointAnnotation& j : a.joints) {
    py::dict joint;
    joint["node"] = j.node;
    joint["name"] = asset.nodes[static_cast<size_t>(j.node)].name;
    joint["world"] = numbers(&j.world[0], 3);
    joint["depth"] = j.depth;
    if (j.has_pixel) joint["pixel"] = numbers(&j.pixel[0], 2);
    if (j.tested) {
      joint["surface_depth"] = j.surface_depth;
      joint["tolerance"] = j.tolerance;
    }
    joint["visibility"] = app::joint_visibility_name(j.visibility);
    joints.append(joint);
  }
  py::dict out;
  out["camera"] = camera;
  out["joints"] = joints;
  out["bbox"] = a.has_bbox ? py::object(numbers(a.bbox, 4)) : py::object(py::none());
  return out;
}

}  // namespace

py::object render(const std::shared_ptr<const scene::Asset>& asset, int clip, float time, int width,
                  int height, const std::string& camera_text, const std::string& backend_text,
                  bool annotations, const py::kwargs& pose_args) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw py::value_error("size must be 1..16384 pixels each way");
  context::Backend backend;
  if (!context::parse_backend(backend_text, backend))
    throw py::value_error("backend " + backend_text + ": expected auto, egl or osmesa");
  if (app::is_file_camera(camera_text))
    throw py::value_error("camera " + camera_text + ": the file's cameras are glskin render's (--camera N)");
  const app::ParsedArgs options = pose_options(pose_args);
  std::vector<uint8_t> rgba;
  app::FrameAnnotation annotation;
  std::string error;
  {
    // The context lives on this thread for this call only, so calls on several threads do not share GL state.
    py::gil_scoped_release release;
    [&] {
      app::PoseSource poses;
      if (error = poses.init(*asset, clip, options); !error.empty()) return;
      const int scene = asset->default_scene < 0 ? 0 : asset->default_scene;
      gpu::Camera camera;
      if (error = app::camera_from_option(camera_text, *asset, scene, clip, poses, {time},
                                          static_cast<float>(width) / static_cast<float>(height), camera);
          !error.empty())
        return;
      std::unique_ptr<context::Context> context = context::create_headless(backend, &error);
      if (!context) return;
      gpu::GlApi gl;
      if (error = gpu::load_gl_api(gl, reinterpret_cast<gpu::ProcLoader>(context->proc_loader()));
          !error.empty())
        return;
      gpu::RenderOptions render_options;
      render_options.width = width;
      render_options.height = height;
      // glskin render's default shading: the studio environment in place of the constant ambient.
      render_options.shading.environment = app::studio_environment();
      render_options.shading.ambient = 0.0f;
      gpu::Renderer renderer(gl);
      if (error = renderer.upload(*asset); !error.empty()) return;
      const anim::Pose& pose = poses.evaluate(time);
      renderer.draw(*asset, scene, pose, camera, render_options);
      renderer.framebuffer().read_rgba(rgba);  // rows top to bottom
      if (!annotations) return;
      // As `glskin render --annotations`: the same frame's depth for the occlusion test.
      std::vector<float> depth;
      gpu::DepthReadback depth_reader(gl);
      if (error = depth_reader.read(renderer.framebuffer(), camera, depth); !error.empty()) return;
      app::Annotator annotator(*asset, scene, width, height);
      error = annotator.annotate(pose, camera, &depth, annotation);
    }();
  }
  if (!error.empty()) throw py::value_error(error);
  // The pixels are handed to NumPy as they are (no copy): the array owns the vector through a capsule.
  auto* pixels = new std::vector<uint8_t>(std::move(rgba));
  py::capsule owner(pixels, [](void* p) { delete static_cast<std::vector<uint8_t>*>(p); });
  py::array_t<uint8_t> image({height, width, 4}, pixels->data(), owner);
  if (!annotations) return std::move(image);
  return py::make_tuple(image, annotation_dict(*asset, annotation));
}

}  // namespace glskin::python

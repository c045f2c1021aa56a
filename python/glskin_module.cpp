// The `glskin` Python module: load a glTF file, evaluate a clip (or a blend, a cross-fade, IK: the
// same options and the same code as `glskin pose`) and get NumPy arrays back.
//
//   import glskin
//   model = glskin.load("assets/humanoid.gltf")          # raises glskin.LoadError on a bad file
//   pose = model.evaluate("walk", 0.25)                    # dict of arrays
//   ev = glskin.Evaluator(model, crossfade="walk,run,0.2,0.6,sync")  # reusable, one per thread
//   pose = ev.evaluate(0.5)
//   image = glskin.render(model, "wave", 1.0, size=(320, 240))  # H×W×4 uint8, as `glskin render`
//   (render.hpp)
//
// Arrays: "world" (nodes × 4 × 4, float32, row-major view: world[n] @ (x, y, z, 1)), "palettes" (per
// skin: joints × 4 × 4), "morph_weights" (per node), "positions"/"normals" (per mesh primitive of the
// scene, world space, vertices × 3) and "primitives" (node, mesh, primitive, skin of each). The arrays
// are views of the evaluator's own buffers (no copy): an Evaluator's arrays are read-only and valid
// until its next evaluate(); Model.evaluate() uses a fresh evaluator each call, so its arrays stay
// valid. The GIL is released while evaluating, so evaluators on several threads run in parallel.
#include "app/cli.hpp"
#include "app/pose_source.hpp"
#include "gltf/load.hpp"
#include "render.hpp"
#include "scene/asset.hpp"
#include "scene/hierarchy.hpp"
#include "skin/lbs.hpp"
#include "skin/morph.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace py = pybind11;
using namespace glskin;

namespace glskin::python {

// The CLI's option texts (blend="walk:1,run:1" is --blend walk:1,run:1), parsed by the CLI's parser.
app::ParsedArgs pose_options(const py::kwargs& kwargs) {
  app::CommandSpec spec{"python", "", "", app::pose_source_options(), 0, 0};
  std::vector<std::string> args;
  for (const auto& [key, value] : kwargs) {
    std::string name = py::str(key);
    for (char& c : name)
      if (c == '_') c = '-';
    if (value.is_none()) continue;
    if (py::isinstance<py::bool_>(value)) {
      if (value.cast<bool>()) args.push_back("--" + name);
      continue;
    }
    args.push_back("--" + name);
    if (py::isinstance<py::tuple>(value) || py::isinstance<py::list>(value)) {
      std::string joined;
      for (const py::handle& item : value) joined += (joined.empty() ? "" : ",") + std::string(py::str(item));
      args.push_back(joined);
    } else {
      args.push_back(py::str(value));
    }
  }
  app::ParsedArgs parsed;
  if (std::string e = app::parse_args(spec, args, parsed); !e.empty()) throw py::value_error(e);
  return parsed;
}

}  // namespace glskin::python

namespace {

using python::pose_options;

// A loaded asset, shared by the Model and every evaluator made from it (they keep it alive).
struct Model {
  std::shared_ptr<const scene::Asset> asset;
  std::string path;
};

// Exceptions: glskin.LoadError for a file that does not load, ValueError for bad options.
PyObject* g_load_error = nullptr;

int clip_index(const scene::Asset& asset, const py::object& clip) {
  if (clip.is_none()) return -1;
  if (py::isinstance<py::int_>(clip)) {
    const int i = clip.cast<int>();
    if (i < -1 || i >= static_cast<int>(asset.animations.size()))
      throw py::value_error("animation " + std::to_string(i) + " out of range (" +
                            std::to_string(asset.animations.size()) + " animations)");
    return i;
  }
  const std::string name = py::str(clip);
  for (size_t i = 0; i < asset.animations.size(); ++i)
    if (asset.animations[i].name == name) return static_cast<int>(i);
  throw py::value_error("no animation named '" + name + "'");
}

// One evaluator: the CLI's PoseSource plus the CPU skinning buffers of every primitive of the scene.
class Evaluator {
 public:
  Evaluator(const Model& model, const py::object& clip, const py::kwargs& kwargs) : asset_(model.asset) {
    clip_ = clip_index(*asset_, clip);
    options_ = pose_options(kwargs);
    if (std::string e = source_.init(*asset_, clip_, options_); !e.empty()) throw py::value_error(e);
    const int scene = asset_->default_scene >= 0 ? asset_->default_scene : 0;
    for (int n : scene::scene_nodes(*asset_, scene)) {
      const scene::Node& node = asset_->nodes[n];
      if (node.mesh < 0) continue;
      for (size_t p = 0; p < asset_->meshes[node.mesh].primitives.size(); ++p)
        outputs_.push_back({n, node.mesh, static_cast<int>(p), node.skin, {}, {}});
    }
  }

  // Evaluates at `time` with the GIL released; `skin` = false skips the vertices.
  py::dict evaluate(float time, bool skin, py::object owner) {
    const anim::Pose* pose = nullptr;
    {
      py::gil_scoped_release release;
      pose = &source_.evaluate(time);
      if (skin) skin_all(*pose);
    }
    return arrays(*pose, skin, owner);
  }

  int clip() const { return clip_; }

 private:
  struct Output {
    int node, mesh, primitive, skin;
    std::vector<glm::vec3> positions, normals;
  };

  void skin_all(const anim::Pose& pose) {
    for (Output& o : outputs_) {
      const scene::Primitive& prim = asset_->meshes[o.mesh].primitives[o.primitive];
      if (o.skin >= 0) {
        skin::skin_primitive(prim, pose.palettes[o.skin], pose.morph_weights[o.node], o.positions,
                             &o.normals);
        continue;
      }
      // Unskinned: morphed in its own space, then moved by its node's world matrix (as `glskin pose`).
      skin::morph_primitive(prim, pose.morph_weights[o.node], o.positions, &o.normals);
      const glm::mat4& world = pose.world[o.node];
      const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(world)));
      for (glm::vec3& p : o.positions) p = glm::vec3(world * glm::vec4(p, 1.0f));
      for (glm::vec3& n : o.normals) {
        const glm::vec3 m = normal_matrix * n;
        const float len = glm::length(m);
        n = len > 0.0f ? m / len : m;
      }
    }
  }

  // Row-major 4×4 views of column-major glm matrices: element [i, r, c] is matrices[i][c][r].
  static py::array matrices(const std::vector<glm::mat4>& m, py::object owner) {
    return readonly(py::array(
        py::dtype::of<float>(), {static_cast<py::ssize_t>(m.size()), py::ssize_t(4), py::ssize_t(4)},
        {py::ssize_t(sizeof(glm::mat4)), py::ssize_t(sizeof(float)), py::ssize_t(4 * sizeof(float))},
        m.empty() ? nullptr : &m[0][0][0], owner));
  }
  static py::array vec3s(const std::vector<glm::vec3>& v, py::object owner) {
    return readonly(py::array(py::dtype::of<float>(), {static_cast<py::ssize_t>(v.size()), py::ssize_t(3)},
                              {py::ssize_t(sizeof(glm::vec3)), py::ssize_t(sizeof(float))},
                              v.empty() ? nullptr : &v[0].x, owner));
  }
  static py::array floats(const std::vector<float>& v, py::object owner) {
    return readonly(py::array(py::dtype::of<float>(), {static_cast<py::ssize_t>(v.size())},
                              {py::ssize_t(sizeof(float))}, v.empty() ? nullptr : v.data(), owner));
  }
  static py::array readonly(py::array a) {
    py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return a;
  }

  py::dict arrays(const anim::Pose& pose, bool skin, py::object owner) {
    py::dict out;
    out["world"] = matrices(pose.world, owner);
    py::list palettes, weights, positions, normals, primitives;
    for (const std::vector<glm::mat4>& p : pose.palettes) palettes.append(matrices(p, owner));
    for (const std::vector<float>& w : pose.morph_weights) weights.append(floats(w, owner));
    out["palettes"] = palettes;
    out["morph_weights"] = weights;
    for (const Output& o : outputs_) {
      py::dict d;
      d["node"] = o.node;
      d["mesh"] = o.mesh;
      d["primitive"] = o.primitive;
      d["skin"] = o.skin >= 0 ? py::object(py::int_(o.skin)) : py::object(py::none());
      primitives.append(d);
      if (skin) {
        positions.append(vec3s(o.positions, owner));
        normals.append(vec3s(o.normals, owner));
      }
    }
    out["primitives"] = primitives;
    if (skin) {
      out["positions"] = positions;
      out["normals"] = normals;
    }
    return out;
  }

  std::shared_ptr<const scene::Asset> asset_;
  int clip_ = -1;
  app::ParsedArgs options_;
  app::PoseSource source_;
  std::vector<Output> outputs_;
};

Model load_model(const std::string& path, bool load_images, const std::string& resource_root) {
  auto asset = std::make_shared<scene::Asset>();
  gltf::LoadOptions options;
  options.load_images = load_images;
  options.resource_root = resource_root;  // "" = the model's folder (glskin render --resource-root)
  std::string error;
  {
    py::gil_scoped_release release;
    error = gltf::load(path, *asset, options);
  }
  if (!error.empty()) {
    PyErr_SetString(g_load_error, error.c_str());
    throw py::error_already_set();
  }
  return Model{asset, path};
}

py::list node_list(const scene::Asset& a) {
  py::list out;
  for (const scene::Node& n : a.nodes) {
    py::dict d;
    d["name"] = n.name;
    d["parent"] = n.parent;
    d["children"] = n.children;
    d["mesh"] = n.mesh >= 0 ? py::object(py::int_(n.mesh)) : py::object(py::none());
    d["skin"] = n.skin >= 0 ? py::object(py::int_(n.skin)) : py::object(py::none());
    out.append(d);
  }
  return out;
}

}  // namespace

PYBIND11_MODULE(glskin, m) {
  m.doc() = "glskin: glTF 2.0 skeletal animation (load, evaluate, blend, IK, CPU skinning) as NumPy arrays";
  g_load_error = PyErr_NewExceptionWithDoc(
      "glskin.LoadError", "a glTF file that does not load (one-line reason)", PyExc_RuntimeError, nullptr);
  m.attr("LoadError") = py::handle(g_load_error);

  py::class_<Model>(m, "Model")
      .def_property_readonly("path", [](const Model& self) { return self.path; })
      .def_property_readonly("nodes", [](const Model& self) { return node_list(*self.asset); })
      .def_property_readonly("skins",
                             [](const Model& self) {
                               py::list out;
                               for (const scene::Skin& s : self.asset->skins) {
                                 py::dict d;
                                 d["name"] = s.name;
                                 d["joints"] = s.joints;
                                 out.append(d);
                               }
                               return out;
                             })
      .def_property_readonly("animations",
                             [](const Model& self) {
                               py::list out;
                               for (const scene::Animation& a : self.asset->animations) {
                                 py::dict d;
                                 d["name"] = a.name;
                                 d["duration"] = a.duration;
                                 out.append(d);
                               }
                               return out;
                             })
      .def(
          "evaluate",
          [](const Model& self, const py::object& clip, float time, bool skin, const py::kwargs& kwargs) {
            auto ev = std::make_shared<Evaluator>(self, clip, kwargs);
            py::object owner = py::cast(ev);
            return ev->evaluate(time, skin, owner);
          },
          py::arg("clip"), py::arg("time"), py::arg("skin") = true,
          "The pose of `clip` (an index, a name, or None for the rest pose) at `time` seconds. Keyword "
          "options are the CLI's: blend='walk:1,run:1', crossfade='walk,run,0.2,0.6,sync', "
          "additive=, mask=, root_motion=True, ik_chain='A,B', ik_target=(x, y, z), ik_solver=, ...");

  py::class_<Evaluator, std::shared_ptr<Evaluator>>(m, "Evaluator")
      .def(py::init([](const Model& model, const py::object& clip, const py::kwargs& kwargs) {
             return std::make_shared<Evaluator>(model, clip, kwargs);
           }),
           py::arg("model"), py::arg("clip") = py::none(),
           "A reusable evaluator (one per thread): the clip and the CLI's blend/IK options are fixed here.")
      .def(
          "evaluate",
          [](py::object self, float time, bool skin) {
            return self.cast<Evaluator&>().evaluate(time, skin, self);
          },
          py::arg("time"), py::arg("skin") = true,
          "The pose at `time`: read-only views of this evaluator's buffers, valid until its next "
          "evaluate().");

  m.def(
      "render",
      [](const Model& model, const py::object& clip, float time, std::pair<int, int> size,
         const std::string& camera, const std::string& backend, bool annotations, const py::kwargs& kwargs) {
        return python::render(model.asset, clip_index(*model.asset, clip), time, size.first, size.second,
                              camera, backend, annotations, kwargs);
      },
      py::arg("model"), py::arg("clip"), py::arg("time"), py::arg("size") = std::make_pair(512, 512),
      py::arg("camera") = "auto", py::arg("backend") = "auto", py::arg("annotations") = false,
      "One frame headless (EGL, else OSMesa) as an H×W×4 uint8 array, as `glskin render --time T`: "
      "size=(W, H), camera='auto' or 'EX,EY,EZ,TX,TY,TZ,FOVY', and the pose options of evaluate(). "
      "annotations=True returns (image, dict): the frame's camera (K, R, t, view, projection), every "
      "joint's world position, depth, pixel and visibility (in_image, occluded, outside, behind) and the "
      "skinned mesh's bounding box, as one frame of `glskin render --annotations`.");
  m.def("load", &load_model, py::arg("path"), py::arg("load_images") = true, py::arg("resource_root") = "",
        "Loads a .gltf/.glb file (load_images=False skips decoding textures: evaluation does not need them). "
        "External buffers and images are read only from inside resource_root (default: the model's folder). "
        "Raises glskin.LoadError with the loader's one-line reason.");
}

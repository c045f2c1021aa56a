#include "gltf/decode.hpp"

#include "gltf/error.hpp"
#include "gltf/layout.hpp"
#include "gltf/rotation.hpp"
#include "scene/hierarchy.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <set>
#include <utility>

namespace glskin::gltf::detail {
namespace {

// local = T * R * S (glTF 2.0, 3.5.3): translation is column 3, the scales are the lengths of
// columns 0..2 (one negated when the determinant is negative), the rotation what remains. Shear or a
// projective row cannot be expressed as TRS; then `rest` is only the closest TRS and has_matrix rules.
scene::Transform decompose(const glm::mat4& m) {
  scene::Transform t;
  t.translation = glm::vec3(m[3]);
  glm::vec3 x(m[0]), y(m[1]), z(m[2]);
  t.scale = {glm::length(x), glm::length(y), glm::length(z)};
  if (glm::determinant(glm::mat3(m)) < 0.0f) t.scale.x = -t.scale.x;
  if (t.scale.x != 0.0f && t.scale.y != 0.0f && t.scale.z != 0.0f) {
    const glm::mat3 r(x / t.scale.x, y / t.scale.y, z / t.scale.z);
    t.rotation = glm::normalize(glm::quat_cast(r));
  }
  return t;
}

// A zero rotation becomes the identity, any other non-unit one is normalized, each with a warning: the
// file is invalid but still drawable.
glm::quat unit_rotation(std::vector<double> xyzw, const std::string& at, std::vector<std::string>& warnings) {
  double length = 0.0;
  switch (make_unit_rotation(xyzw.data(), kUnitTolerance, &length)) {
    case RotationFix::ReplacedZero:
      warnings.push_back(at + ": rotation [0, 0, 0, 0] has length 0; replaced by the identity");
      break;
    case RotationFix::Normalized:
      warnings.push_back(at + ": rotation of length " + length_text(length) +
                         " is not a unit quaternion; normalized");
      break;
    case RotationFix::None:
      break;
  }
  // glTF (x, y, z, w) → glm::quat(w, x, y, z)
  return glm::quat(float(xyzw[3]), float(xyzw[0]), float(xyzw[1]), float(xyzw[2]));
}

scene::Node decode_node(const tinygltf::Node& src, const std::string& at,
                        std::vector<std::string>& warnings) {
  scene::Node node;
  node.name = src.name;
  node.children = src.children;
  node.mesh = src.mesh;
  node.skin = src.skin;
  node.camera = src.camera;
  for (double w : src.weights) node.weights.push_back(float(w));
  if (src.matrix.size() == 16) {
    node.has_matrix = true;
    for (int i = 0; i < 16; ++i) glm::value_ptr(node.matrix)[i] = float(src.matrix[i]);  // column-major
    node.rest = decompose(node.matrix);
    return node;
  }
  if (src.translation.size() == 3)
    node.rest.translation = {float(src.translation[0]), float(src.translation[1]), float(src.translation[2])};
  if (src.rotation.size() == 4)
    node.rest.rotation = unit_rotation(src.rotation, ptr(at, "rotation"), warnings);
  if (src.scale.size() == 3)
    node.rest.scale = {float(src.scale[0]), float(src.scale[1]), float(src.scale[2])};
  return node;
}

scene::Skin decode_skin(const Document& doc, const tinygltf::Skin& src, const std::string& at) {
  scene::Skin skin;
  skin.name = src.name;
  skin.joints = src.joints;
  skin.skeleton = src.skeleton;
  skin.inverse_bind_matrices.assign(skin.joints.size(), glm::mat4(1.0f));  // 3.7.3.2: identity when absent
  if (src.inverseBindMatrices >= 0) {
    const std::string iat = ptr(at, "inverseBindMatrices");
    const AccessorInfo info = accessor_info(doc, src.inverseBindMatrices);
    const std::string name = "accessor " + std::to_string(src.inverseBindMatrices);
    if (info.type != "MAT4" || info.component_type != kFloat)
      fail(iat, name + " has type " + info.type + " of " + component_name(info.component_type) +
                    ", expected MAT4 of FLOAT");
    if (info.count < skin.joints.size())
      fail(iat, name + " has " + std::to_string(info.count) + " matrices for " +
                    std::to_string(skin.joints.size()) + " joints");
    const std::vector<float> f = read_floats(doc, src.inverseBindMatrices);
    for (size_t j = 0; j < skin.joints.size(); ++j) {
      // A NaN or infinite inverse bind matrix poisons every vertex the joint influences.
      for (int i = 0; i < 16; ++i)
        if (!std::isfinite(f[16 * j + i])) fail(iat, "matrix " + std::to_string(j) + " is not finite");
      skin.inverse_bind_matrices[j] = glm::make_mat4(f.data() + 16 * j);
    }
  }
  return skin;
}

// Joint indices index the skin of the node that instantiates the mesh (3.7.3.3). An index past the
// skin with weight 0 is harmless in the file but not on a GPU (palette lookup): it becomes 0.
void check_joints(scene::Asset& asset, int node_index) {
  const scene::Node& node = asset.nodes[node_index];
  if (node.mesh < 0 || node.skin < 0) return;
  const size_t joints = asset.skins[node.skin].joints.size();
  scene::Mesh& mesh = asset.meshes[node.mesh];
  for (size_t p = 0; p < mesh.primitives.size(); ++p) {
    scene::Primitive& prim = mesh.primitives[p];
    for (int set = 0; set < 2; ++set) {
      auto& js = set == 0 ? prim.joints0 : prim.joints1;
      const auto& ws = set == 0 ? prim.weights0 : prim.weights1;
      for (size_t v = 0; v < js.size(); ++v)
        for (int c = 0; c < 4; ++c) {
          if (js[v][c] < joints) continue;
          if (ws[v][c] == 0.0f) {
            js[v][c] = 0;
            continue;
          }
          fail(
              ptr("/meshes/" + std::to_string(node.mesh) + "/primitives/" + std::to_string(p) + "/attributes",
                  "JOINTS_" + std::to_string(set)),
              "joint index " + std::to_string(js[v][c]) + " (vertex " + std::to_string(v) +
                  ") out of range for skin " + std::to_string(node.skin) + " of node " +
                  std::to_string(node_index) + " (" + std::to_string(joints) + " joints)");
        }
    }
  }
}

}  // namespace

void decode_nodes(const Document& doc, scene::Asset& asset) {
  const tinygltf::Model& model = doc.model;
  for (size_t n = 0; n < model.nodes.size(); ++n)
    asset.nodes.push_back(decode_node(model.nodes[n], ptr("/nodes", n), asset.warnings));

  for (size_t s = 0; s < model.skins.size(); ++s)
    asset.skins.push_back(decode_skin(doc, model.skins[s], ptr("/skins", s)));

  for (const tinygltf::Camera& src : model.cameras) {
    scene::Camera camera;
    camera.name = src.name;
    camera.perspective = src.type == "perspective";
    if (camera.perspective) {
      camera.yfov = float(src.perspective.yfov);
      camera.aspect = float(src.perspective.aspectRatio);
      camera.znear = float(src.perspective.znear);
      camera.zfar = float(src.perspective.zfar);
    } else {
      camera.xmag = float(src.orthographic.xmag);
      camera.ymag = float(src.orthographic.ymag);
      camera.znear = float(src.orthographic.znear);
      camera.zfar = float(src.orthographic.zfar);
    }
    asset.cameras.push_back(camera);
  }

  for (const tinygltf::Scene& src : model.scenes) asset.scenes.push_back({src.name, src.nodes});
  asset.default_scene = model.defaultScene >= 0 ? model.defaultScene : (asset.scenes.empty() ? -1 : 0);

  // Joint indices depend only on the (mesh, skin) pair: checking each pair once keeps a file with many
  // nodes instancing one big skinned mesh linear, not nodes x vertices.
  std::set<std::pair<int, int>> checked;
  for (size_t n = 0; n < asset.nodes.size(); ++n) {
    const scene::Node& node = asset.nodes[n];
    const std::string at = ptr("/nodes", n);
    // Every node that instances a mesh carries its own morph weights in the pose (nodes x targets
    // floats), which a small file can make huge: they count against the decode budget.
    if (node.mesh >= 0)
      charge_decoded(doc, ptr(at, "mesh"), asset.meshes[node.mesh].weights.size() * sizeof(float));
    if (node.mesh >= 0 && !node.weights.empty() &&
        node.weights.size() != asset.meshes[node.mesh].weights.size())
      fail(ptr(at, "weights"), std::to_string(node.weights.size()) + " weights but mesh " +
                                   std::to_string(node.mesh) + " has " +
                                   std::to_string(asset.meshes[node.mesh].weights.size()) + " morph targets");
    if (checked.insert({node.mesh, node.skin}).second) check_joints(asset, int(n));
  }

  const std::string hierarchy = scene::compute_hierarchy(asset);
  if (!hierarchy.empty()) {
    const size_t colon = hierarchy.find(": ");
    if (hierarchy[0] == '/' && colon != std::string::npos)
      fail(hierarchy.substr(0, colon), hierarchy.substr(colon + 2));
    fail("", hierarchy);
  }
}

}  // namespace glskin::gltf::detail

#include "app/frame_annotation.hpp"

#include "scene/hierarchy.hpp"
#include "skin/lbs.hpp"
#include "skin/morph.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace glskin::app {

const char* joint_visibility_name(JointVisibility visibility) {
  switch (visibility) {
    case JointVisibility::InImage:
      return "in_image";
    case JointVisibility::Occluded:
      return "occluded";
    case JointVisibility::Outside:
      return "outside";
    case JointVisibility::Behind:
      return "behind";
  }
  return "?";
}

// The tolerance's allowance for depth and pixel quantisation, as a fraction of the mesh's size.
constexpr double kToleranceOfSize = 0.01;

Annotator::Annotator(const scene::Asset& asset, int scene, int width, int height)
    : asset_(asset), width_(width), height_(height) {
  std::set<int> joints;
  for (const scene::Skin& skin : asset.skins) joints.insert(skin.joints.begin(), skin.joints.end());
  joints_.assign(joints.begin(), joints.end());
  slot_of_node_.assign(asset.nodes.size(), -1);
  for (size_t s = 0; s < joints_.size(); ++s) slot_of_node_[static_cast<size_t>(joints_[s])] = int(s);
  neighbours_.resize(joints_.size());
  for (size_t s = 0; s < joints_.size(); ++s) {
    const int parent = asset.nodes[static_cast<size_t>(joints_[s])].parent;
    if (parent >= 0 && slot_of_node_[static_cast<size_t>(parent)] >= 0) {
      const int p = slot_of_node_[static_cast<size_t>(parent)];
      neighbours_[s].push_back(p);
      neighbours_[static_cast<size_t>(p)].push_back(int(s));
    }
  }
  for (int n : scene::scene_nodes(asset, scene)) {
    const scene::Node& node = asset.nodes[static_cast<size_t>(n)];
    if (node.mesh < 0) continue;
    mesh_nodes_.push_back(n);
    auto& per_primitive = dominant_.emplace_back();
    for (const scene::Primitive& p : asset.meshes[static_cast<size_t>(node.mesh)].primitives) {
      std::vector<int>& slots = per_primitive.emplace_back();
      if (node.skin < 0 || p.joints0.empty()) continue;
      const std::vector<int>& skin_joints = asset.skins[static_cast<size_t>(node.skin)].joints;
      slots.assign(p.positions.size(), -1);
      // The first of the (up to 8) largest weights: ties go to the earlier influence.
      for (size_t v = 0; v < p.positions.size() && v < p.joints0.size(); ++v) {
        float best = 0.0f;
        int joint = -1;
        const auto consider = [&](const glm::u16vec4& j, const glm::vec4& w) {
          for (int k = 0; k < 4; ++k)
            if (w[k] > best && j[k] < skin_joints.size()) best = w[k], joint = skin_joints[j[k]];
        };
        consider(p.joints0[v], p.weights0[v]);
        if (v < p.joints1.size() && v < p.weights1.size()) consider(p.joints1[v], p.weights1[v]);
        if (joint >= 0) slots[v] = slot_of_node_[static_cast<size_t>(joint)];
      }
    }
  }
}

bool Annotator::project(const glm::dvec3& world, double& u, double& v, double& depth) const {
  const glm::dvec4 eye = view_ * glm::dvec4(world, 1.0);
  depth = -eye.z;
  if (!(depth > 0.0)) return false;
  const glm::dvec4 clip = projection_ * eye;
  u = (clip.x / clip.w + 1.0) * 0.5 * width_;
  v = (1.0 - clip.y / clip.w) * 0.5 * height_;
  return true;
}

// Skins every primitive once (as `pose` and the renderer: by the node's skin, else morphed and moved by
// the node's world matrix) for the bounding box, each joint's reach and the mesh's size.
void Annotator::measure_mesh(const anim::Pose& pose, FrameAnnotation& out) {
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  glm::dvec3 world_lo(1e300), world_hi(-1e300);
  bool any = false, any_vertex = false;
  reach_.assign(joints_.size(), 0.0);
  for (size_t m = 0; m < mesh_nodes_.size(); ++m) {
    const int n = mesh_nodes_[m];
    const scene::Node& node = asset_.nodes[static_cast<size_t>(n)];
    const auto& primitives = asset_.meshes[static_cast<size_t>(node.mesh)].primitives;
    for (size_t pi = 0; pi < primitives.size(); ++pi) {
      const scene::Primitive& p = primitives[pi];
      if (node.skin >= 0) {
        skin::skin_primitive(p, pose.palettes[static_cast<size_t>(node.skin)], pose.morph_weights[n],
                             positions_, nullptr);
      } else {
        skin::morph_primitive(p, pose.morph_weights[n], positions_, nullptr);
        for (glm::vec3& q : positions_)
          q = glm::vec3(pose.world[static_cast<size_t>(n)] * glm::vec4(q, 1.0f));
      }
      const std::vector<int>& slots = dominant_[m][pi];
      for (size_t v = 0; v < positions_.size(); ++v) {
        const glm::dvec3 q(positions_[v]);
        any_vertex = true;
        world_lo = glm::min(world_lo, q), world_hi = glm::max(world_hi, q);
        if (v < slots.size() && slots[v] >= 0) {
          const size_t s = static_cast<size_t>(slots[v]);
          const glm::dvec3 joint(pose.world[static_cast<size_t>(joints_[s])][3]);
          reach_[s] = std::max(reach_[s], glm::length(q - joint));
        }
        double u, pv, depth;
        if (!project(q, u, pv, depth)) continue;
        any = true;
        lo[0] = std::min(lo[0], u), lo[1] = std::min(lo[1], pv);
        hi[0] = std::max(hi[0], u), hi[1] = std::max(hi[1], pv);
      }
    }
  }
  size_ = any_vertex ? glm::length(world_hi - world_lo) : 0.0;
  reach_filled_ = reach_;
  for (size_t s = 0; s < joints_.size(); ++s)
    if (reach_[s] == 0.0)
      for (int k : neighbours_[s])
        reach_filled_[s] = std::max(reach_filled_[s], reach_[static_cast<size_t>(k)]);
  const double box[4] = {std::clamp(lo[0], 0.0, double(width_)), std::clamp(lo[1], 0.0, double(height_)),
                         std::clamp(hi[0], 0.0, double(width_)), std::clamp(hi[1], 0.0, double(height_))};
  out.has_bbox = any && box[0] < box[2] && box[1] < box[3];
  std::copy(box, box + 4, out.bbox);
}

std::string Annotator::annotate(const anim::Pose& pose, const gpu::Camera& camera,
                                const std::vector<float>* depth, FrameAnnotation& out) {
  if (camera.orthographic) return "--annotations needs a perspective camera";
  view_ = glm::dmat4(camera.view());
  projection_ = glm::dmat4(camera.projection(static_cast<float>(width_) / height_));
  out.view = view_;
  out.projection = projection_;
  out.fov_y_degrees = camera.fov_y_degrees;
  const double f = 0.5 * height_ / std::tan(0.5 * glm::radians(double(camera.fov_y_degrees)));
  const double k[9] = {f, 0, 0.5 * width_, 0, f, 0.5 * height_, 0, 0, 1};
  std::copy(k, k + 9, out.K);
  // OpenCV's camera axes are OpenGL's eye axes with Y and Z flipped.
  for (int row = 0; row < 3; ++row) {
    const double flip = row == 0 ? 1.0 : -1.0;
    for (int col = 0; col < 3; ++col) out.R[row * 3 + col] = flip * view_[col][row];
    out.t[row] = flip * view_[3][row];
  }
  measure_mesh(pose, out);
  const bool can_test = depth && depth->size() == static_cast<size_t>(width_) * height_;
  out.joints.resize(joints_.size());
  for (size_t s = 0; s < joints_.size(); ++s) {
    JointAnnotation& j = out.joints[s];
    j = JointAnnotation{};
    j.node = joints_[s];
    j.world = glm::dvec3(pose.world[static_cast<size_t>(j.node)][3]);
    double u = 0, v = 0;
    j.has_pixel = project(j.world, u, v, j.depth);
    j.pixel = {u, v};
    if (!j.has_pixel) {
      j.visibility = JointVisibility::Behind;
      continue;
    }
    if (!(u >= 0 && u <= width_ && v >= 0 && v <= height_)) {
      j.visibility = JointVisibility::Outside;
      continue;
    }
    j.visibility = JointVisibility::InImage;
    if (!can_test) continue;
    const int x = std::clamp(static_cast<int>(std::floor(u)), 0, width_ - 1);
    const int y = std::clamp(static_cast<int>(std::floor(v)), 0, height_ - 1);
    j.tested = true;
    j.surface_depth = (*depth)[static_cast<size_t>(y) * width_ + x];
    j.tolerance = reach_filled_[s] + kToleranceOfSize * size_;
    if (j.surface_depth > 0.0 && j.surface_depth < j.depth - j.tolerance)
      j.visibility = JointVisibility::Occluded;
  }
  return {};
}

}  // namespace glskin::app

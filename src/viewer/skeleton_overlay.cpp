#include "viewer/skeleton_overlay.hpp"

namespace glskin::viewer {
namespace {
const glm::vec3 kBoneColor(1.0f, 0.85f, 0.2f);
const glm::vec3 kJointColor(1.0f, 1.0f, 1.0f);
const glm::vec3 kSelectedColor(1.0f, 0.2f, 0.9f);
}  // namespace

void add_skeleton(const Model& model, const anim::Pose& pose, int selected, float axis_length, bool axes,
                  gpu::DebugLines& lines) {
  const int count = static_cast<int>(model.joint_nodes.size());
  auto valid = [&](int i) {
    return model.joint_nodes[i] >= 0 && model.joint_nodes[i] < static_cast<int>(pose.world.size());
  };
  for (int i = 0; i < count; ++i) {
    if (!valid(i)) continue;
    const glm::vec3 p(pose.world[model.joint_nodes[i]][3]);
    const bool is_selected = i == selected;
    if (const int parent = model.joint_parent[i]; parent >= 0 && valid(parent))
      lines.add_line(glm::vec3(pose.world[model.joint_nodes[parent]][3]), p,
                     is_selected ? kSelectedColor : kBoneColor);
    lines.add_point(p, is_selected ? kSelectedColor : kJointColor);
  }
  // Axes after every bone, so a bone running along an axis does not hide it.
  for (int i = 0; i < count; ++i) {
    if (!valid(i) || !(axes || i == selected)) continue;
    const glm::mat4& world = pose.world[model.joint_nodes[i]];
    const glm::vec3 p(world[3]);
    // The columns of the world matrix are the joint's axes; normalized, so scale does not hide them.
    const float length = i == selected ? 2.0f * axis_length : axis_length;
    for (int a = 0; a < 3; ++a) {
      const glm::vec3 axis(world[a]);
      const float n = glm::length(axis);
      if (!(n > 0.0f)) continue;
      glm::vec3 color(0.0f);
      color[a] = 1.0f;
      lines.add_line(p, p + axis * (length / n), color);
    }
  }
}

int pick_joint(const Model& model, const anim::Pose& pose, const glm::mat4& view_projection, int width,
               int height, float cursor_x, float cursor_y, float max_pixels) {
  int best = -1;
  float best_d2 = max_pixels * max_pixels;
  for (size_t i = 0; i < model.joint_nodes.size(); ++i) {
    const int node = model.joint_nodes[i];
    if (node < 0 || node >= static_cast<int>(pose.world.size())) continue;
    const glm::vec4 clip = view_projection * glm::vec4(glm::vec3(pose.world[node][3]), 1.0f);
    if (!(clip.w > 0.0f)) continue;  // behind the eye
    const float sx = (clip.x / clip.w * 0.5f + 0.5f) * width;
    const float sy = (0.5f - clip.y / clip.w * 0.5f) * height;
    const float d2 = (sx - cursor_x) * (sx - cursor_x) + (sy - cursor_y) * (sy - cursor_y);
    if (d2 < best_d2) {
      best_d2 = d2;
      best = static_cast<int>(i);
    }
  }
  return best;
}

}  // namespace glskin::viewer

// What --annotations records of one rendered frame, as plain values: the camera (OpenCV K, R, t and the
// OpenGL view and projection), every skin joint's world position, depth, pixel and visibility, and the
// skinned mesh's 2D bounding box. `glskin render --annotations` writes it as JSON (annotations.cpp); the
// Python module's render(..., annotations=True) returns it as a dict (python/render.cpp): one computation.
//
// Occlusion ("occluded"): the rendered depth at the joint's pixel is nearer than the joint by more than
// the joint's tolerance. Joints lie inside the mesh, so the surface of the joint's own body part is always
// in front of it; the tolerance is that part's reach: r_j, the largest distance (this frame, world
// space) from joint j to a skinned vertex whose largest weight is j's, plus 1% of the frame's mesh size
// (the diagonal of the skinned vertices' bounding box) for depth and pixel quantisation. A joint that is
// no vertex's largest weight (an end joint, a root) takes the largest r of its parent and child joints.
// Any point of j's own part is within r_j of j, hence at most r_j nearer along the view axis, so only
// another part can hide a joint (a part seen end-on hides the joints behind it along its length).
#pragma once

#include "anim/pose.hpp"
#include "gpu/camera.hpp"
#include "scene/asset.hpp"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace glskin::app {

enum class JointVisibility { InImage, Occluded, Outside, Behind };
// "in_image", "occluded", "outside", "behind"
const char* joint_visibility_name(JointVisibility visibility);

struct JointAnnotation {
  int node = -1;
  glm::dvec3 world{0.0};
  double depth = 0.0;      // -z_eye, metres (negative or 0 behind the camera)
  bool has_pixel = false;  // in front of the camera
  glm::dvec2 pixel{0.0};   // u right, v down, top-left corner at (0, 0)
  JointVisibility visibility = JointVisibility::Behind;
  bool tested = false;       // in the image with a depth image to test against
  double surface_depth = 0;  // the rendered depth at the joint's pixel, 0 = nothing drawn there
  double tolerance = 0;      // see above
};

struct FrameAnnotation {
  double K[9] = {}, R[9] = {}, t[3] = {};  // row-major
  glm::dmat4 view{1.0}, projection{1.0};
  double fov_y_degrees = 0;
  std::vector<JointAnnotation> joints;  // Annotator::joints() order
  bool has_bbox = false;
  double bbox[4] = {};  // u_min, v_min, u_max, v_max clipped to the image
};

class Annotator {
 public:
  Annotator(const scene::Asset& asset, int scene, int width, int height);
  // Every skin's joints, by node index, ascending.
  const std::vector<int>& joints() const { return joints_; }
  // `depth`: the frame's metric depth (rows top to bottom, width x height, 0 = nothing drawn) or null
  // (then no joint is flagged "occluded"). Returns "" or the reason (an orthographic camera).
  std::string annotate(const anim::Pose& pose, const gpu::Camera& camera, const std::vector<float>* depth,
                       FrameAnnotation& out);

 private:
  void measure_mesh(const anim::Pose& pose, FrameAnnotation& out);
  bool project(const glm::dvec3& world, double& u, double& v, double& depth) const;

  const scene::Asset& asset_;
  int width_, height_;
  std::vector<int> joints_, mesh_nodes_;
  std::vector<int> slot_of_node_;  // node → index into joints_, -1
  // Per mesh node, per primitive, per vertex: the joints_ slot of its largest weight (-1: unskinned).
  std::vector<std::vector<std::vector<int>>> dominant_;
  std::vector<std::vector<int>> neighbours_;  // per joint slot: parent and child joints' slots
  std::vector<double> reach_, reach_filled_;  // r_j per slot, this frame
  double size_ = 0;                           // this frame's mesh diagonal
  glm::dmat4 view_{1.0}, projection_{1.0};
  std::vector<glm::vec3> positions_;  // reused
};

}  // namespace glskin::app

// Procedural meshes for the demo pictures: tubes along polylines (curves that read at any size, unlike
// 1-px lines), ribbons (show a frame's twist), sphere markers, arrows, flat panels and a paper plane.
// Every function returns a triangle list in world space with smooth normals, ready for DemoScene.
#pragma once

#include "scene/asset.hpp"

#include <glm/glm.hpp>

#include <span>
#include <vector>

namespace glskin::demo {

struct TubeOptions {
  float radius = 0.03f;
  int sides = 12;
  bool closed = false;  // joins the last ring to the first (a closed curve); no caps then
  bool caps = true;     // flat discs on the two ends of an open tube
};

// A tube of rings around points[i], each ring perpendicular to the polyline's direction there
// (the mean of the neighbouring segments). Ring frames are parallel-transported from one point to the
// next, so the tube does not twist. Vertices: points.size() * sides, plus 2 * (sides + 1) for caps.
// Fewer than 2 points (or only coincident ones) give an empty primitive.
scene::Primitive tube(std::span<const glm::vec3> points, const TubeOptions& options = {});

// A flat strip through points[i], reaching side[i] to either side (width = 2 * |side[i]|), its front
// facing tangent × side. One-sided: pair it with ribbon(points, side, true) (the back) in another
// colour, and the two faces show which way the strip has turned. Vertices: 2 * points.size().
scene::Primitive ribbon(std::span<const glm::vec3> points, std::span<const glm::vec3> side,
                        bool back = false);

// A UV sphere: (stacks + 1) * (slices + 1) vertices.
scene::Primitive sphere(const glm::vec3& centre, float radius, int slices = 16, int stacks = 10);

// An arrow from `from` to `to`: a capped cylinder shaft and a cone head of length head_length
// (clamped to the arrow's length), head radius 2.2 * shaft radius. Empty when from == to.
scene::Primitive arrow(const glm::vec3& from, const glm::vec3& to, float shaft_radius, float head_length,
                       int sides = 10);

// A rectangle in the plane z = `z`, facing +Z: a panel background.
scene::Primitive panel(const glm::vec2& min, const glm::vec2& max, float z);

// A small paper plane of length ~1 in its own axes: nose along +Z, wings along ±X, fin along +Y
// (how path::Frame orientations expect an object). Flat shaded; draw it double-sided.
scene::Primitive paper_plane();

// Appends b to a (indices offset). Both triangle lists with normals.
void append(scene::Primitive& a, const scene::Primitive& b);

// Applies an affine transform to positions and (by the inverse transpose) normals.
void transform(scene::Primitive& primitive, const glm::mat4& matrix);

}  // namespace glskin::demo

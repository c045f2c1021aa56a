// The demos' shared colour code and a few drawing idioms built on geometry.hpp.
#pragma once

#include "demo/demo_scene.hpp"

#include <glm/glm.hpp>

#include <span>

namespace glskin::demo {

// One colour per technique, the same in every demo (the legend names them).
namespace colors {
inline const glm::vec3 kBackground = rgb(0x1d2026);
inline const glm::vec3 kPanel = rgb(0x2a2f38);
inline const glm::vec3 kPolygon = rgb(0x8a93a3);
inline const glm::vec3 kControlPoint = rgb(0xf2f2f2);
inline const glm::vec3 kBezier = rgb(0xff9f1c);      // orange
inline const glm::vec3 kBSpline = rgb(0x5ad45a);     // green
inline const glm::vec3 kHermite = rgb(0xe05cd8);     // magenta
inline const glm::vec3 kCatmullRom = rgb(0x34c6f4);  // cyan
inline const glm::vec3 kTangent = rgb(0xffe14d);     // Hermite tangents (yellow)
inline const glm::vec3 kAxisT = rgb(0xf0473c);       // T / local +Z: red
inline const glm::vec3 kAxisN = rgb(0x4fd65a);       // N / local +X: green
inline const glm::vec3 kAxisB = rgb(0x3f7df5);       // B / local +Y: blue
inline const glm::vec3 kObject = rgb(0xf4f1e6);      // the moving object
inline const glm::vec3 kEuler = rgb(0xff9f1c);       // orange
inline const glm::vec3 kSlerp = rgb(0x34c6f4);       // cyan
inline const glm::vec3 kSquad = rgb(0xe05cd8);       // magenta
}  // namespace colors

// The background colour as RenderOptions wants it (0xRRGGBB).
uint32_t background_hex();

// Light from the upper left and in front of the image plane, so tubes seen straight on are shaded
// across their width; plus a strong ambient so flat panels are not dark.
void set_demo_lighting(DemoScene& scene);

// A tube through points (a curve, a polygon), in one colour.
void add_polyline(DemoScene& scene, std::span<const glm::vec3> points, float radius, const glm::vec3& color,
                  bool closed = false);

// Small spheres at points.
void add_markers(DemoScene& scene, std::span<const glm::vec3> points, float radius, const glm::vec3& color);

// The panel rectangle [centre - half, centre + half] in the plane z (behind the content).
void add_panel(DemoScene& scene, const glm::vec2& centre, const glm::vec2& half, float z = -0.4f);

// A colour between a and b.
glm::vec3 mix_color(const glm::vec3& a, const glm::vec3& b, float t);

}  // namespace glskin::demo

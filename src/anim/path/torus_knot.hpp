#pragma once
// The (p, q) torus knot, a closed curve for the path-frames demo.
#include "math/curve.hpp"

namespace glskin::anim::path {

// With φ = 2π u, u in [0, 1] and ρ = R + r cos(qφ):
// r(u) = (ρ cos(pφ), r sin(qφ), ρ sin(pφ)): winds p times around the Y axis and q times through the hole
// of a torus (major radius R, minor radius r) lying in the XZ plane. Analytic r' and r''.
math::Curve torus_knot(int p = 2, int q = 3, float major_radius = 2.0f, float minor_radius = 0.8f);

}  // namespace glskin::anim::path

// Sampling one glTF animation sampler at a time t (glTF 2.0, Appendix C "Interpolation").
#pragma once

#include "scene/asset.hpp"

#include <cmath>

namespace glskin::anim {

// Keys closer than this (|a·b| ≥ cos 30°: rotations up to 60° apart) interpolate by the corrected
// nlerp below, farther ones by the exact slerp formula.
constexpr float kCloseKeysDot = 0.8660254f;

// Shortest-path rotation interpolation of unit quaternions a, b ((x, y, z, w)) at u ∈ [0, 1].
// Close keys: nlerp with the time correction u' = u + u(u − ½)(u − 1)·k(d), k = A(d)(u − ½)² + B(d),
// polynomials fitted by A. Kapoulkine ("Approximating slerp", zeux.io, 2015); measured here (tests/anim
// test_sample RotationInterpolationAccuracy) within 3.3e-5 rad of slerp's rotation for keys up to 60° apart,
// at a tenth of acos + 2 sin. Far keys: sin((1−u)θ)/sin θ · a + sin(uθ)/sin θ · b (glTF 2.0, Appendix C).
inline void interpolate_rotation(const float* a, const float* b, float u, float* out) {
  float d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  const float sign = d < 0.0f ? -1.0f : 1.0f;
  d *= sign;
  float wa, wb;
  if (d >= kCloseKeysDot) {
    const float A = 1.0904f + d * (-3.2452f + d * (3.55645f - d * 1.43519f));
    const float B = 0.848013f + d * (-1.06021f + d * 0.215638f);
    const float h = u - 0.5f;
    const float k = A * h * h + B;
    const float v = u + u * h * (u - 1.0f) * k;
    wa = 1.0f - v;
    wb = v * sign;
    float q[4];
    for (int i = 0; i < 4; ++i) q[i] = wa * a[i] + wb * b[i];
    const float inv = 1.0f / std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (int i = 0; i < 4; ++i) out[i] = q[i] * inv;
    return;
  }
  const float theta0 = std::acos(d);
  const float inv_sin = 1.0f / std::sin(theta0);
  wa = std::sin((1.0f - u) * theta0) * inv_sin;
  wb = std::sin(u * theta0) * inv_sin * sign;
  for (int i = 0; i < 4; ++i) out[i] = wa * a[i] + wb * b[i];
}

// Samples `s` at time t into out[0..s.components). Clamps before the first and after the last key
// (a NaN time reads as the first key). STEP: the key at or before t. LINEAR: lerp, or for rotations
// (is_rotation; (x, y, z, w) quaternions) interpolate_rotation (slerp on the shortest path). CUBICSPLINE: the
// Hermite form with tangents scaled by the key interval; rotations are normalized afterwards. A 1-key sampler
// returns that key. A malformed sampler (no keys, too few values) writes zeros ((0,0,0,1) for a rotation).
void sample(const scene::Sampler& s, float t, bool is_rotation, float* out);

// The same, remembering the key interval in `cursor` between calls: forward playback finds its
// interval without a search, a seek falls back to a binary search. Any cursor value is valid input.
void sample(const scene::Sampler& s, float t, bool is_rotation, float* out, int& cursor);

// The k in [0, n-2] with times[k] <= t < times[k+1], for times[0] < t < times[n-1] and n >= 2.
// Tries the cursor's interval and the one after it before searching; stores the answer in cursor.
int find_key(const float* times, int n, float t, int& cursor);

}  // namespace glskin::anim

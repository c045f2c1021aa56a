#include "anim/sample.hpp"

#include <algorithm>
#include <cmath>

namespace glskin::anim {

namespace {

void write_default(int components, bool is_rotation, float* out) {
  std::fill(out, out + components, 0.0f);
  if (is_rotation && components == 4) out[3] = 1.0f;
}

void normalize4(float* q) {
  const float n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (n > 0.0f)
    for (int i = 0; i < 4; ++i) q[i] /= n;
}

}  // namespace

int find_key(const float* times, int n, float t, int& cursor) {
  const int k = cursor;
  if (k >= 0 && k < n - 1 && times[k] <= t) {
    if (t < times[k + 1]) return k;
    if (k + 2 < n && t < times[k + 2]) return cursor = k + 1;
  }
  const int found = static_cast<int>(std::upper_bound(times, times + n, t) - times) - 1;
  return cursor = std::clamp(found, 0, n - 2);
}

void sample(const scene::Sampler& s, float t, bool is_rotation, float* out) {
  int cursor = 0;
  sample(s, t, is_rotation, out, cursor);
}

void sample(const scene::Sampler& s, float t, bool is_rotation, float* out, int& cursor) {
  const int c = s.components;
  if (c <= 0) return;
  const int n = static_cast<int>(s.times.size());
  const bool cubic = s.interpolation == scene::Interpolation::CubicSpline;
  // CUBICSPLINE keys hold (in-tangent a_k, value v_k, out-tangent b_k), each `c` floats.
  const int stride = cubic ? 3 * c : c;
  const int value_at = cubic ? c : 0;
  if (n == 0 || s.values.size() < static_cast<size_t>(n) * stride) {
    write_default(c, is_rotation, out);
    return;
  }
  const float* times = s.times.data();
  const float* v = s.values.data();

  if (n == 1 || !(t > times[0])) {
    cursor = 0;
    std::copy(v + value_at, v + value_at + c, out);
    return;
  }
  if (t >= times[n - 1]) {
    cursor = n - 2;
    const float* last = v + static_cast<size_t>(n - 1) * stride + value_at;
    std::copy(last, last + c, out);
    return;
  }

  const int k = find_key(times, n, t, cursor);
  const float* k0 = v + static_cast<size_t>(k) * stride;
  const float* k1 = k0 + stride;
  const float dt = times[k + 1] - times[k];
  const float u = (t - times[k]) / dt;

  switch (s.interpolation) {
    case scene::Interpolation::Step:
      std::copy(k0, k0 + c, out);
      return;
    case scene::Interpolation::Linear:
      if (is_rotation && c == 4) {
        interpolate_rotation(k0, k1, u, out);
      } else {
        for (int i = 0; i < c; ++i) out[i] = k0[i] + u * (k1[i] - k0[i]);
      }
      return;
    case scene::Interpolation::CubicSpline: {
      // Appendix C: p(u) = (2u³-3u²+1)v_k + (u³-2u²+u)·dt·b_k + (-2u³+3u²)v_{k+1} + (u³-u²)·dt·a_{k+1}.
      const float u2 = u * u;
      const float u3 = u2 * u;
      const float h_v0 = 2.0f * u3 - 3.0f * u2 + 1.0f;
      const float h_b0 = (u3 - 2.0f * u2 + u) * dt;
      const float h_v1 = -2.0f * u3 + 3.0f * u2;
      const float h_a1 = (u3 - u2) * dt;
      const float* v0 = k0 + c;
      const float* b0 = k0 + 2 * c;
      const float* a1 = k1;
      const float* v1 = k1 + c;
      for (int i = 0; i < c; ++i) out[i] = h_v0 * v0[i] + h_b0 * b0[i] + h_v1 * v1[i] + h_a1 * a1[i];
      if (is_rotation && c == 4) normalize4(out);
      return;
    }
  }
}

}  // namespace glskin::anim

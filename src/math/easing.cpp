#include "math/easing.hpp"

#include <algorithm>

#include <glm/gtc/constants.hpp>

#include <cmath>

namespace glskin::math {

float smoothstep(float t) {
  t = std::clamp(t, 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

float smootherstep(float t) {
  t = std::clamp(t, 0.0f, 1.0f);
  return t * t * t * (t * (6.0f * t - 15.0f) + 10.0f);
}

float ease_sine(float t) {
  t = std::clamp(t, 0.0f, 1.0f);
  const float pi = glm::pi<float>();
  return (std::sin(t * pi - pi / 2.0f) + 1.0f) / 2.0f;
}

VelocityCurve::VelocityCurve(float t1, float t2)
    : t1_(std::clamp(t1, 0.0f, 1.0f)),
      t2_(std::clamp(t2, t1_, 1.0f)),
      // Area: v0 t1 / 2 + v0 (t2 - t1) + v0 (1 - t2) / 2 = v0 (1 + t2 - t1) / 2 = 1.
      v0_(2.0f / (1.0f + t2_ - t1_)) {}

float VelocityCurve::speed(float t) const {
  t = std::clamp(t, 0.0f, 1.0f);
  if (t < t1_) return v0_ * t / t1_;
  if (t <= t2_) return v0_;
  return v0_ * (1.0f - t) / (1.0f - t2_);
}

float VelocityCurve::distance(float t) const {
  t = std::clamp(t, 0.0f, 1.0f);
  if (t < t1_) return v0_ * t * t / (2.0f * t1_);
  const float after_acceleration = v0_ * t1_ / 2.0f;
  if (t <= t2_) return after_acceleration + v0_ * (t - t1_);
  const float d = t - t2_;
  return after_acceleration + v0_ * (t2_ - t1_) + v0_ * d * (1.0f - d / (2.0f * (1.0f - t2_)));
}

}  // namespace glskin::math

#pragma once
// Ease-in/ease-out: maps normalized time t in [0,1] to normalized distance s in [0,1].

namespace glskin::math {

// 3t² - 2t³: zero slope at both ends.
float smoothstep(float t);

// 6t⁵ - 15t⁴ + 10t³: zero slope and zero second derivative at both ends.
float smootherstep(float t);

// The lecture's sinusoidal ease: ease(t) = (sin(tπ - π/2) + 1) / 2.
float ease_sine(float t);

// The lecture's velocity curve: constant acceleration on [0, t1], constant speed v0 on [t1, t2], constant
// deceleration on [t2, 1] to rest. The area under it is 1 (distance(1) = 1), so v0 = 2 / (1 + t2 - t1).
class VelocityCurve {
 public:
  // 0 <= t1 <= t2 <= 1; t1 = 0, t2 = 1 is constant speed.
  VelocityCurve(float t1, float t2);

  float t1() const { return t1_; }
  float t2() const { return t2_; }
  float max_speed() const { return v0_; }

  // v(t), clamped to t in [0,1].
  float speed(float t) const;

  // s = V(t) = integral of v from 0 to t, in closed form (a parabola, a line, a parabola).
  float distance(float t) const;

 private:
  float t1_, t2_, v0_;
};

}  // namespace glskin::math

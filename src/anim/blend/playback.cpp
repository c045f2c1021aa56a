#include "anim/blend/playback.hpp"

#include <algorithm>
#include <cmath>

namespace glskin::anim {

float wrap_time(float t, float duration) {
  if (!(duration > 0.0f) || !std::isfinite(t)) return 0.0f;
  float w = t - std::floor(t / duration) * duration;
  // floor() of a quotient rounded up can leave w == duration or a tiny negative: fold those in.
  if (w >= duration) w -= duration;
  if (w < 0.0f) w = 0.0f;
  return w;
}

float normalized_time(const Playback& p, float duration) {
  return duration > 0.0f ? p.time / duration : 0.0f;
}

PlaybackEvents advance(Playback& p, float duration, float dt) {
  PlaybackEvents events;
  const float step = p.speed * dt;
  if (!std::isfinite(step)) return events;
  if (!(duration > 0.0f)) {
    p.time = 0.0f;
    return events;
  }

  switch (p.mode) {
    case PlayMode::Loop: {
      const double x = static_cast<double>(p.time) + step;
      const double k = std::clamp(std::floor(x / duration), -1e9, 1e9);  // fits the int count
      events.wraps = static_cast<int>(k);
      double t = x - k * duration;
      if (t >= duration) {
        t -= duration;
        ++events.wraps;
      }
      p.time = static_cast<float>(t < 0.0 ? 0.0 : t);
      if (p.time >= duration) {  // a double just below duration rounding up in float
        p.time = 0.0f;
        ++events.wraps;
      }
      break;
    }
    case PlayMode::Once: {
      const float x = p.time + step;
      if (x >= duration && step > 0.0f) {
        events.ended = p.time < duration;
        p.time = duration;
      } else if (x <= 0.0f && step < 0.0f) {
        events.ended = p.time > 0.0f;
        p.time = 0.0f;
      } else {
        p.time = std::fmin(std::fmax(x, 0.0f), duration);
      }
      break;
    }
    case PlayMode::PingPong: {
      // Unfold the back-and-forth onto a line of period 2·duration: u in [0, D] is the forward leg,
      // u in [D, 2D] the way back. Every multiple of D crossed is a bounce.
      const double d = duration;
      const double u = p.direction >= 0 ? p.time : 2.0 * d - p.time;
      const double v = u + step;
      events.bounces = static_cast<int>(std::fmin(std::fabs(std::floor(v / d) - std::floor(u / d)), 1e9));
      double m = std::fmod(v, 2.0 * d);
      if (m < 0.0) m += 2.0 * d;
      if (m < d) {
        p.time = static_cast<float>(m);
        p.direction = 1;
      } else {
        p.time = static_cast<float>(2.0 * d - m);
        p.direction = -1;
      }
      break;
    }
  }
  return events;
}

}  // namespace glskin::anim

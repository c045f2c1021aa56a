#include "anim/blend/crossfade.hpp"

#include <algorithm>
#include <cmath>

namespace glskin::anim {

CrossFadeState crossfade_at(const CrossFade& fade, float from_duration, float to_duration, float time) {
  CrossFadeState state;
  const double tau = static_cast<double>(time) - fade.start;
  const double length = fade.duration > 0.0f ? fade.duration : 0.0;
  if (length > 0.0)
    state.weight = static_cast<float>(std::clamp(tau / length, 0.0, 1.0));
  else
    state.weight = tau >= 0.0 ? 1.0f : 0.0f;

  if (!fade.sync || !(from_duration > 0.0f) || !(to_duration > 0.0f)) {
    state.from_time = time;
    state.to_time = static_cast<float>(tau);
    return state;
  }

  // Phase in double: a long-running clock minus the fade start loses float digits otherwise.
  const double rate_from = 1.0 / from_duration, rate_to = 1.0 / to_duration;
  double phase = fade.start * rate_from;
  if (tau <= 0.0) {
    phase += tau * rate_from;
  } else if (tau < length) {
    phase += tau * rate_from + tau * tau / (2.0 * length) * (rate_to - rate_from);
  } else {
    phase += length * (rate_from + rate_to) / 2.0 + (tau - length) * rate_to;
  }
  state.from_time = static_cast<float>(phase * from_duration);
  state.to_time = static_cast<float>(phase * to_duration);
  return state;
}

}  // namespace glskin::anim

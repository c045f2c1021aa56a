// Cross-fade from one looping clip to another over a time window, optionally time-warped in phase.
#pragma once

namespace glskin::anim {

struct CrossFade {
  int from = -1;          // clip playing before the fade
  int to = -1;            // clip playing after it
  float start = 0.0f;     // seconds (of the caller's clock) when the fade begins
  float duration = 0.0f;  // seconds it lasts; <= 0 switches at `start`
  bool sync = false;      // time-warp: both clips run at one normalized phase (walk → run in step)
};

// Where both clips are at `time`: unwrapped clip seconds (wrap them with wrap_time, or feed them to
// RootMotion::between unwrapped) and the weight of `to` (1 - weight is `from`'s). The weight ramps
// linearly from 0 at `start` to 1 at start + duration, so the pose is continuous at both ends.
//
// Without sync, `from` plays at `time` and `to` starts from 0 at `start` (three.js crossFadeTo).
// With sync, the fade plays one phase φ through both clips: φ advances at 1/D_from before the fade,
// at the weight-blended rate (1-w)/D_from + w/D_to during it, at 1/D_to after it, and each clip reads
// φ·D (the "sync group" time warp of blend trees). With w = τ/L (τ = time - start, L the duration):
//   φ(τ) = start/D_from + τ/D_from + τ²/(2L)·(1/D_to - 1/D_from),
// which is continuous, with a continuous rate, so the feet neither jump nor stutter.
// Clips of duration <= 0 have no phase: sync then acts as off.
struct CrossFadeState {
  float from_time = 0.0f;
  float to_time = 0.0f;
  float weight = 0.0f;
};
CrossFadeState crossfade_at(const CrossFade& fade, float from_duration, float to_duration, float time);

}  // namespace glskin::anim

// The viewer's clock: which animation, the time in it, play/pause, loop, speed, frame steps, bind pose.
#pragma once

#include "scene/asset.hpp"

#include <vector>

namespace glskin::viewer {

class Playback {
 public:
  static constexpr float kStepFps = 30.0f;  // what one ←/→ step is: 1/30 s of clip time

  // Selects animation `index` of `asset` (-1 = none) and rewinds to its start. Collects its key times
  // (sorted, unique) for the timeline ticks; allocates, so it is not part of the per-frame path.
  void select(const scene::Asset& asset, int index);

  // Plays a span of time with no clip behind it (a lecture demo): no key ticks, animation -1.
  void set_range(float start, float end);

  // Advances by `seconds` of wall time × speed when playing; loops or stops at the ends.
  void advance(float seconds);
  void step(int frames);  // pauses and moves by frames / kStepFps, wrapping when looping
  void set_time(float t);

  int animation() const { return animation_; }
  float time() const { return time_; }
  float start() const { return start_; }
  float end() const { return end_; }
  const std::vector<float>& key_times() const { return key_times_; }
  // The animation to evaluate: -1 when the bind-pose toggle is on.
  int evaluated_animation() const { return bind_pose ? -1 : animation_; }

  bool playing = true;
  bool loop = true;
  bool bind_pose = false;
  float speed = 1.0f;

 private:
  void wrap();

  int animation_ = -1;
  float time_ = 0.0f;
  float start_ = 0.0f;
  float end_ = 0.0f;
  std::vector<float> key_times_;
};

}  // namespace glskin::viewer

// Playback state of one clip instance: where it is, how fast it goes, what happens at the ends.
//
// Kept apart from the clip (scene::Animation is immutable and shared); many instances may play one clip.
#pragma once

#include "scene/asset.hpp"

#include <cstdint>

namespace glskin::anim {

enum class PlayMode : uint8_t {
  Loop,      // past an end, start again from the other
  Once,      // stop at the end it runs into
  PingPong,  // turn round at either end
};

struct Playback {
  int clip = -1;       // index into Asset::animations
  float time = 0.0f;   // clip seconds, in [0, duration]
  float speed = 1.0f;  // clip seconds per second; negative plays backwards
  PlayMode mode = PlayMode::Loop;
  int direction = 1;  // PingPong: +1 on the forward leg, -1 on the way back (speed applies on top)
};

// What happened during one advance(); no callbacks, so the caller decides what an event does.
struct PlaybackEvents {
  int wraps = 0;       // Loop: times the clip wrapped, + past the end, - backwards past the start
  int bounces = 0;     // PingPong: times it turned at an end
  bool ended = false;  // Once: arrived at the end it was heading for (not fired again while it stays)
};

// Moves `p` on by dt seconds of wall time (dt·speed clip seconds) in a clip of `duration` seconds.
// Any number of wraps or bounces per call (a large dt is counted, not looped over). A duration <= 0
// keeps time at 0; a non-finite dt or speed changes nothing.
PlaybackEvents advance(Playback& p, float duration, float dt);

inline PlaybackEvents advance(Playback& p, const scene::Animation& clip, float dt) {
  return advance(p, clip.duration, dt);
}

// time / duration in [0, 1] (0 for an empty clip): the phase two clips of different length share.
float normalized_time(const Playback& p, float duration);

// t wrapped into [0, duration) (0 for duration <= 0 or a non-finite t): a looping clip's time.
float wrap_time(float t, float duration);

}  // namespace glskin::anim

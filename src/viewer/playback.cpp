#include "viewer/playback.hpp"

#include <algorithm>
#include <cmath>

namespace glskin::viewer {

void Playback::select(const scene::Asset& asset, int index) {
  key_times_.clear();
  if (index < 0 || index >= static_cast<int>(asset.animations.size())) {
    animation_ = -1;
    start_ = end_ = time_ = 0.0f;
    return;
  }
  animation_ = index;
  const scene::Animation& clip = asset.animations[index];
  start_ = clip.start;
  end_ = clip.duration;
  time_ = start_;
  for (const scene::Sampler& s : clip.samplers)
    key_times_.insert(key_times_.end(), s.times.begin(), s.times.end());
  std::sort(key_times_.begin(), key_times_.end());
  key_times_.erase(std::unique(key_times_.begin(), key_times_.end()), key_times_.end());
}

void Playback::set_range(float start, float end) {
  key_times_.clear();
  animation_ = -1;
  start_ = start;
  end_ = end > start ? end : start;
  time_ = start_;
}

void Playback::advance(float seconds) {
  if (!playing || !(end_ > start_)) return;
  time_ += seconds * speed;
  wrap();
}

void Playback::step(int frames) {
  playing = false;
  time_ += frames / kStepFps;
  wrap();
}

void Playback::set_time(float t) {
  time_ = t;
  // An explicit time outside the clip is kept as is (the evaluator clamps), so `--time` means
  // exactly what it means for `glskin render`.
}

void Playback::wrap() {
  const float length = end_ - start_;
  if (!(length > 0.0f)) {
    time_ = start_;
    return;
  }
  if (loop) {
    float offset = std::fmod(time_ - start_, length);
    if (offset < 0.0f) offset += length;
    time_ = start_ + offset;
  } else if (time_ >= end_ || time_ <= start_) {
    time_ = std::clamp(time_, start_, end_);
    playing = false;
  }
}

}  // namespace glskin::viewer

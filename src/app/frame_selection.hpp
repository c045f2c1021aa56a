// Which frames of a run a per-frame file sink (PNG frames, depth, mask) writes.
#pragma once

#include "app/output_pattern.hpp"

#include <string>
#include <vector>

namespace glskin::app {

// The frames a per-frame file sink writes, of all the frames a run draws: a resumed batch job draws
// every frame for its missing sheet or video but writes only the missing files.
class FrameSelection {
 public:
  FrameSelection(const OutputPattern& pattern, const std::vector<int>& frames)
      : pattern_(pattern), frames_(frames) {
    for (int i : frames) {
      if (static_cast<size_t>(i) >= wanted_.size()) wanted_.resize(static_cast<size_t>(i) + 1, 0);
      wanted_[static_cast<size_t>(i)] = 1;
    }
  }
  void outputs(std::vector<std::string>& paths) const {
    for (int i : frames_) paths.push_back(pattern_.frame(i));
  }
  bool wants(int index) const {
    return static_cast<size_t>(index) < wanted_.size() && wanted_[static_cast<size_t>(index)];
  }
  std::string path(int index) const { return pattern_.frame(index); }

 private:
  OutputPattern pattern_;
  std::vector<int> frames_;
  std::vector<char> wanted_;  // by frame number
};

}  // namespace glskin::app

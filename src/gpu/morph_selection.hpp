// Which morph targets skin.vert applies in a draw: it has room for kMaxMorphTargets of them.
#pragma once

namespace glskin::gpu {

// skin.vert's uniform arrays of morph target indices and weights.
constexpr int kMaxMorphTargets = 32;

struct MorphSelection {
  int count = 0;
  int index[kMaxMorphTargets];  // target numbers, ascending (the order the CPU sums them in)
  float weight[kMaxMorphTargets];
};

// A primitive with at most kMaxMorphTargets targets: all of them, weights as given. With more, the
// kMaxMorphTargets of largest |weight| (ties: the lower index), so a file with many targets but few
// active at once (faces: dozens of shapes, a handful non-zero) is drawn exactly; only a frame with more
// than kMaxMorphTargets non-zero weights drops the smallest. `weights` has `count` entries (count >= 0).
void select_morph_targets(const float* weights, int count, MorphSelection& out);

}  // namespace glskin::gpu

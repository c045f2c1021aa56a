#include "gpu/morph_selection.hpp"

#include <algorithm>
#include <cmath>

namespace glskin::gpu {

void select_morph_targets(const float* weights, int count, MorphSelection& out) {
  out.count = 0;
  if (count <= kMaxMorphTargets) {
    for (int t = 0; t < count; ++t) {
      out.index[t] = t;
      out.weight[t] = weights[t];
    }
    out.count = std::max(count, 0);
    return;
  }
  // Keep the kMaxMorphTargets largest |w| seen so far; a later target replaces the smallest kept
  // one only when strictly larger, so ties keep the lower index. Zero weights are never worth a slot.
  for (int t = 0; t < count; ++t) {
    const float magnitude = std::fabs(weights[t]);
    if (!(magnitude > 0.0f)) continue;  // zero or NaN
    if (out.count < kMaxMorphTargets) {
      out.index[out.count++] = t;
      continue;
    }
    int smallest = 0;
    for (int k = 1; k < kMaxMorphTargets; ++k)
      if (std::fabs(weights[out.index[k]]) < std::fabs(weights[out.index[smallest]])) smallest = k;
    if (magnitude > std::fabs(weights[out.index[smallest]])) out.index[smallest] = t;
  }
  std::sort(out.index, out.index + out.count);
  for (int k = 0; k < out.count; ++k) out.weight[k] = weights[out.index[k]];
}

}  // namespace glskin::gpu

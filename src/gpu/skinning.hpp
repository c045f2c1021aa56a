// The skinning method of a draw or a capture, and its command-line spelling.
#pragma once

#include <string>

namespace glskin::gpu {

// Lbs: linear blend skinning (blended matrices). Dqs: dual quaternion skinning, with a per-vertex
// LBS fallback where a joint is not rigid (skin::is_rigid, shaders/skin.vert).
enum class Skinning { Lbs, Dqs };

// "lbs" or "dqs" (exactly, lower case) → true and `out`; anything else → false, `out` untouched.
inline bool parse_skinning(const std::string& text, Skinning& out) {
  if (text == "lbs") {
    out = Skinning::Lbs;
    return true;
  }
  if (text == "dqs") {
    out = Skinning::Dqs;
    return true;
  }
  return false;
}

}  // namespace glskin::gpu

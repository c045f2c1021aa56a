// What the panel's Material section says about a picked primitive's material: its factors, which
// texture (and UV set) each slot reads, the alpha mode and the extensions in effect. Plain lines of
// text, so `view --pick` can print them and a test can read them without looking at pixels.
#pragma once

#include "scene/asset.hpp"

#include <string>
#include <vector>

namespace glskin::viewer {

struct PickedPrimitive {
  int node = -1;  // -1 = nothing picked
  int mesh = -1;
  int primitive = -1;
  float depth = 0.0f;  // NDC depth of the hit, for the nearest-wins choice
};

// `materials`: the frame's (animated) materials, or the asset's. The first line names the node, mesh,
// primitive and material; a primitive without a material gets the glTF default material's lines.
std::vector<std::string> material_lines(const scene::Asset& asset,
                                        const std::vector<scene::Material>& materials,
                                        const PickedPrimitive& picked);

}  // namespace glskin::viewer

// What the evaluator produces for one time: everything the renderer and CPU skinning need.
#pragma once

#include "scene/asset.hpp"

#include <glm/glm.hpp>
#include <vector>

namespace glskin::anim {

struct Pose {
  std::vector<scene::Transform> local;            // per node: sampled TRS (rest TRS where not animated)
  std::vector<glm::mat4> world;                   // per node: parent world × local
  std::vector<std::vector<glm::mat4>> palettes;   // per skin, per joint: world(joint) × inverseBind
  std::vector<std::vector<float>> morph_weights;  // per node with a mesh: node.weights or mesh.weights,
                                                  // animated by `weights` channels; empty otherwise
};

}  // namespace glskin::anim

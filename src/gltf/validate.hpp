// Structural validation of the glTF JSON (glTF 2.0, 5 "Properties Reference"), before tinygltf sees it:
// JSON types, enum values, every index in range, buffer view and accessor byte ranges against the
// declared buffer lengths, extensionsRequired. Fails with a LoadFailure naming the JSON pointer.
#pragma once

#include <nlohmann/json.hpp>

namespace glskin::gltf::detail {

// Extensions glskin implements (and therefore accepts in extensionsRequired).
bool extension_supported(const std::string& name);

void validate_document(const nlohmann::json& root);

}  // namespace glskin::gltf::detail

// Internal: the loader's failure value. Thrown only inside src/gltf and caught by load_from_memory(),
// which turns it into the one-line error string; it never crosses the layer boundary.
#pragma once

#include <string>

namespace glskin::gltf::detail {

struct LoadFailure {
  std::string pointer;  // JSON pointer ("" when the whole file is the problem)
  std::string reason;
};

[[noreturn]] inline void fail(std::string pointer, std::string reason) {
  throw LoadFailure{std::move(pointer), std::move(reason)};
}

// "/meshes" + 3 → "/meshes/3"; "/attributes" + "JOINTS_0" → "/attributes/JOINTS_0" (RFC 6901 escaping).
inline std::string ptr(const std::string& base, size_t index) {
  return base + "/" + std::to_string(index);
}
inline std::string ptr(const std::string& base, const std::string& key) {
  std::string out = base + "/";
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}
inline std::string ptr(const std::string& base, const char* key) {
  return ptr(base, std::string(key));
}

}  // namespace glskin::gltf::detail

#include "app/commands.hpp"

#include <cstdio>

namespace glskin::app {

int fail_usage(const std::string& command, const std::string& message) {
  std::fprintf(stderr, "glskin %s: %s\n", command.c_str(), message.c_str());
  return 2;
}

}  // namespace glskin::app

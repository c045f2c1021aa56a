// `--environment studio|none|FILE.hdr`: the image-based lighting of render, batch lines and the Python
// module. Each environment is prefiltered once per process and shared (a batch or crowd of many jobs with
// one environment pays for it once).
#pragma once

#include "gpu/environment.hpp"

#include <memory>
#include <string>

namespace glskin::app {

// "studio" (the built-in procedural studio), "none" (out = null) or the path of an equirectangular
// Radiance HDR. Returns "" or a one-line reason naming the file.
std::string environment_from_option(const std::string& value,
                                    std::shared_ptr<const gpu::PrefilteredEnvironment>& out);

// The built-in studio, prefiltered on first use.
std::shared_ptr<const gpu::PrefilteredEnvironment> studio_environment();

}  // namespace glskin::app

// The shading options of `render` (--light, --ambient, --file-lights, --environment, --exposure,
// --tone-mapping, --debug-view, --background transparent), parsed into gpu::RenderOptions in one place so
// another command or a batch job can take the same list.
#pragma once

#include "app/cli.hpp"
#include "gpu/renderer.hpp"

#include <string>
#include <vector>

namespace glskin::app {

std::vector<OptionSpec> shading_cli_options();

// Fills options.shading, options.background and options.transparent_background from `opt`. Returns ""
// or a one-line reason naming the option.
std::string parse_shading_cli(const ParsedArgs& opt, gpu::RenderOptions& options);

}  // namespace glskin::app

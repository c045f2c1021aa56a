// Screenshots of the window: the back buffer read before the swap (what the next swap shows).
#pragma once

#include "gpu/gl_api.hpp"
#include "image/image.hpp"

#include <string>

namespace glskin::viewer {

// Reads the default framebuffer's back buffer (width x height) into `out`, rows top to bottom,
// alpha forced to 255: a window's picture is opaque whatever the visual's alpha bits hold.
void read_back_buffer(const gpu::GlApi& gl, int width, int height, image::Image& out);

// The first "<folder>/<stem>_NNNN.png" (NNNN from 0001) that does not exist yet, so a screenshot
// never replaces an earlier one. "" when all 9999 are taken.
std::string next_free_path(const std::string& folder, const std::string& stem);

}  // namespace glskin::viewer

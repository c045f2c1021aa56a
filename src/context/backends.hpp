// The concrete headless backends behind create_headless (context.cpp). Each lives in its own
// translation unit so that GL/osmesa.h (which pulls in GL/gl.h) never meets EGL's headers.
#pragma once

#include <memory>
#include <string>

#include "context/context.hpp"

namespace glskin::context {

// EGL: the device platform when a non-software EGL device exists, else the surfaceless platform.
std::unique_ptr<Context> create_egl(std::string* error);

// OSMesa: a core-profile context made current on a small RGBA buffer the context owns.
std::unique_ptr<Context> create_osmesa(std::string* error);

// Every EGL device seen, on one line (software or hardware, DRM node, extensions): for logs and tests.
std::string describe_egl_devices();

}  // namespace glskin::context

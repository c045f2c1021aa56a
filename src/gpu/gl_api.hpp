// The OpenGL function table: every GL call in glskin goes through one of these pointers.
//
// Why not call gl* directly: one binary links libOpenGL and libOSMesa, and with libOpenGL first the
// OSMesa path silently turns every direct call into a no-op (DESIGN.md, "the link-order trap").
// Loading the functions from the current backend's GetProcAddress makes both paths work.
#pragma once

#include <GL/glcorearb.h>  // types and enums only: GL_GLEXT_PROTOTYPES is not defined

#include <string>

namespace glskin::gpu {

// The signature of eglGetProcAddress / OSMesaGetProcAddress / glfwGetProcAddress.
using ProcAddress = void (*)();
using ProcLoader = ProcAddress (*)(const char* name);

struct GlApi {
#define GLSKIN_GL(ret, name, params) ret(APIENTRYP name) params = nullptr;
#include "gpu/gl_functions.inc"
#undef GLSKIN_GL
  int major_version = 0;
  int minor_version = 0;
};

// Loads every function of gl_functions.inc through `loader` from the context that is current on
// this thread, then checks the context's version. GetProcAddress returns non-NULL even for names
// the driver lacks, so the version is what decides. Returns "" on success, else the reason.
std::string load_gl_api(GlApi& gl, ProcLoader loader, int required_major = 3, int required_minor = 3);

}  // namespace glskin::gpu

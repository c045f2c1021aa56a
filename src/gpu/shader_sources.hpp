// The GLSL sources of shaders/, compiled into the binary (embed_shader.cmake) so glskin runs from any
// folder.
#pragma once

namespace glskin::gpu::shaders {

extern const char* const kSkinVert;  // shaders/skin.vert: linear blend skinning, 4 influences
extern const char* const kMeshFrag;  // shaders/mesh.frag: directional light + ambient, sRGB output
extern const char* const kIblGlsl;   // shaders/ibl.glsl: image-based lighting, for mesh.frag's HAS_IBL
extern const char* const kIdFrag;    // shaders/id.frag: primitive ids for --id-mask (id_pass.hpp)
extern const char* const
    kShadowFrag;  // shaders/shadow.frag: the ground shadow map, depth only (shadow_pass.hpp)
extern const char* const kLinesVert;   // shaders/lines.vert: debug lines and points
extern const char* const kLinesFrag;   // shaders/lines.frag
extern const char* const kGroundVert;  // shaders/ground.vert: the ground quad (src/gpu/ground.cpp)
extern const char* const kGroundFrag;  // shaders/ground.frag: grid lines and the shadow-map shadow

}  // namespace glskin::gpu::shaders

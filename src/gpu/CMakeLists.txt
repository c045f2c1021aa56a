# glskin_gpu: the GL function table, shaders (built into the binary), mesh upload, the renderer.

# shaders/<name>.<stage> → ${CMAKE_CURRENT_BINARY_DIR}/shaders/<name>_<stage>.cpp with a raw string.
set(GLSKIN_SHADER_DIR ${CMAKE_SOURCE_DIR}/shaders)
set(glskin_shaders
  skin.vert kSkinVert
  mesh.frag kMeshFrag
  ibl.glsl kIblGlsl
  id.frag kIdFrag
  shadow.frag kShadowFrag
  lines.vert kLinesVert
  lines.frag kLinesFrag
  ground.vert kGroundVert
  ground.frag kGroundFrag
)
set(glskin_shader_sources)
list(LENGTH glskin_shaders shader_list_length)
math(EXPR shader_last "${shader_list_length} - 1")
foreach(i RANGE 0 ${shader_last} 2)
  math(EXPR j "${i} + 1")
  list(GET glskin_shaders ${i} shader_file)
  list(GET glskin_shaders ${j} shader_symbol)
  string(REPLACE "." "_" shader_stem ${shader_file})
  set(generated ${CMAKE_CURRENT_BINARY_DIR}/shaders/${shader_stem}.cpp)
  add_custom_command(
    OUTPUT ${generated}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${GLSKIN_SHADER_DIR}/${shader_file} -DOUTPUT=${generated}
            -DSYMBOL=${shader_symbol} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shader.cmake
    DEPENDS ${GLSKIN_SHADER_DIR}/${shader_file} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shader.cmake
    COMMENT "Embedding shader ${shader_file}"
    VERBATIM)
  list(APPEND glskin_shader_sources ${generated})
endforeach()

add_library(glskin_gpu STATIC
  gl_api.cpp
  shader.cpp
  framebuffer.cpp
  depth_readback.cpp
  id_pass.cpp
  shadow_pass.cpp
  readback_ring.cpp
  program_cache.cpp
  disk_cache.cpp
  mip_cache.cpp
  camera.cpp
  gpu_asset.cpp
  renderer.cpp
  debug_lines.cpp
  ground.cpp
  skin_capture.cpp
  shading_options.cpp
  environment.cpp
  environment_sh.cpp
  environment_prefilter.cpp
  brdf_lut.cpp
  environment_textures.cpp
  morph_selection.cpp
  ${glskin_shader_sources}
)
target_link_libraries(glskin_gpu PUBLIC glskin_scene)
if(TARGET glskin_anim)
  target_link_libraries(glskin_gpu PUBLIC glskin_anim)
endif()
glskin_install_library(glskin_gpu gpu HEADERS
  gpu/renderer.hpp
  gpu/camera.hpp
  gpu/framebuffer.hpp
  gpu/gl_api.hpp
  gpu/gl_functions.inc
  gpu/gpu_asset.hpp
  gpu/morph_selection.hpp
  gpu/skinning.hpp
  gpu/shading_options.hpp
  gpu/environment.hpp
  gpu/environment_textures.hpp)

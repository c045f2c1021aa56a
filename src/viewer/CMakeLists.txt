# glskin_viewer: the interactive viewer (`glskin view`): a GLFW window context, Dear ImGui panel,
# orbit camera, skeleton/normal overlays, screenshots and the app loop.
#
# The window context lives here rather than in src/context so that glskin_context (used by every
# headless path and test) never links GLFW. Neither GLFW nor ImGui's OpenGL3 backend links libGL:
# both dlopen libGL.so.1 at run time, so the link-order trap (DESIGN.md) does not reach OSMesa.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_library(glskin_viewer STATIC
  glfw_window.cpp
  orbit_camera.cpp
  playback.cpp
  blend_mixer.cpp
  model_state.cpp
  skeleton_overlay.cpp
  joint_names.cpp
  normals_overlay.cpp
  material_info.cpp
  primitive_pick.cpp
  screenshot.cpp
  panel.cpp
  demo_view.cpp
  viewer.cpp
)
target_link_libraries(glskin_viewer
  PUBLIC glskin_options glskin_gltf glskin_anim glskin_anim_blend glskin_anim_ik glskin_skin glskin_gpu glskin_context glskin_image
  PRIVATE glfw PkgConfig::IMGUI
)
# The lecture demos (`view --demo NAME`) when their library is part of the build (src/demo is added
# before src/viewer at the top level).
if(TARGET glskin_demo)
  target_link_libraries(glskin_viewer PRIVATE glskin_demo)
  target_compile_definitions(glskin_viewer PRIVATE GLSKIN_VIEWER_HAS_DEMO)
endif()

# glskin_anim: clip sampling, poses, hierarchy and joint palettes (no GL).
add_library(glskin_anim STATIC
  evaluator.cpp
  evaluator_world.cpp
  hot.cpp
  pointer.cpp
  sample.cpp
)
target_link_libraries(glskin_anim PUBLIC glskin_scene glskin_math glskin_options)
glskin_install_library(glskin_anim anim HEADERS
  anim/pose.hpp
  anim/evaluator.hpp
  anim/slerp.hpp
  anim/pointer.hpp)

# glskin_math: curves, easing, arc length, rotations (GLM only, no GL).
add_library(glskin_math STATIC
  arc_length.cpp
  bezier.cpp
  bezier_spline.cpp
  bspline.cpp
  dual_quat.cpp
  curve.cpp
  easing.cpp
  euler.cpp
  hermite.cpp
  interpolation.cpp
  quaternion.cpp
)
target_link_libraries(glskin_math PUBLIC glskin_options)

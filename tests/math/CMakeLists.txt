# Tests of glskin_math: analytic and hand-computed values; ctest -R "^math_".
foreach(name curves easing arc_length quaternion euler dual_quat)
  add_executable(test_math_${name} test_math_${name}.cpp)
  target_link_libraries(test_math_${name} PRIVATE glskin_math GTest::gtest_main)
  gtest_discover_tests(test_math_${name} TEST_PREFIX "math_${name}." DISCOVERY_TIMEOUT 60)
endforeach()

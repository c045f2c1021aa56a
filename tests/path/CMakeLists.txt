# Tests of glskin_anim_path: frames and path animation; ctest -R "^path_".
foreach(name frames animation)
  add_executable(test_path_${name} test_path_${name}.cpp)
  target_link_libraries(test_path_${name} PRIVATE glskin_anim_path GTest::gtest_main)
  gtest_discover_tests(test_path_${name} TEST_PREFIX "path_${name}." DISCOVERY_TIMEOUT 60)
endforeach()

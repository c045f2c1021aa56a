# Tests of glskin_anim: every asset is built by hand in the test code.
foreach(name sample evaluator no_alloc)
  add_executable(test_anim_${name} test_${name}.cpp)
  target_link_libraries(test_anim_${name} PRIVATE glskin_anim GTest::gtest_main)
  gtest_discover_tests(test_anim_${name} TEST_PREFIX "anim_${name}." DISCOVERY_TIMEOUT 60)
endforeach()

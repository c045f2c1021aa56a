# Tests of glskin_anim_ik: chains are built by hand in the test code (and one sample rig).
foreach(name solvers limits chain linear no_alloc)
  add_executable(test_ik_${name} test_ik_${name}.cpp)
  target_link_libraries(test_ik_${name} PRIVATE glskin_anim_ik GTest::gtest_main)
  gtest_discover_tests(test_ik_${name} TEST_PREFIX "ik_${name}." DISCOVERY_TIMEOUT 60)
endforeach()

# A real glTF skeleton, once the loader links.
if(GLSKIN_HAVE_SAMPLES AND TARGET glskin_gltf)
  add_executable(test_ik_samples test_ik_samples.cpp)
  target_link_libraries(test_ik_samples PRIVATE glskin_anim_ik glskin_anim glskin_gltf GTest::gtest_main)
  target_compile_definitions(test_ik_samples PRIVATE GLSKIN_SAMPLES_DIR="${GLSKIN_SAMPLES_DIR}")
  gtest_discover_tests(test_ik_samples TEST_PREFIX "ik_samples." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS samples)
endif()

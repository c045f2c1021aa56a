# Tests of glskin_anim: every asset is built by hand in the test code.
foreach(name sample evaluator no_alloc compose pointer)
  add_executable(test_anim_${name} test_${name}.cpp)
  target_link_libraries(test_anim_${name} PRIVATE glskin_anim GTest::gtest_main)
  gtest_discover_tests(test_anim_${name} TEST_PREFIX "anim_${name}." DISCOVERY_TIMEOUT 60)
endforeach()

# Against the public sample files, once the glTF loader exists.
if(GLSKIN_HAVE_SAMPLES AND TARGET glskin_gltf)
  add_executable(test_anim_samples test_samples.cpp)
  target_link_libraries(test_anim_samples PRIVATE glskin_anim glskin_skin glskin_gltf GTest::gtest_main)
  target_compile_definitions(test_anim_samples PRIVATE GLSKIN_SAMPLES_DIR="${GLSKIN_SAMPLES_DIR}")
  gtest_discover_tests(test_anim_samples TEST_PREFIX "anim_samples." DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS samples)
endif()

# The AVX and baseline builds of the evaluator's and CPU skinning's passes, bit for bit on the bundled assets.
if(TARGET glskin_gltf)
  add_executable(test_anim_isa_clones test_isa_clones.cpp)
  target_link_libraries(test_anim_isa_clones PRIVATE glskin_anim glskin_skin glskin_gltf GTest::gtest_main)
  target_include_directories(test_anim_isa_clones PRIVATE ${CMAKE_SOURCE_DIR}/src)
  target_compile_definitions(test_anim_isa_clones PRIVATE GLSKIN_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets")
  gtest_discover_tests(test_anim_isa_clones TEST_PREFIX "anim_isa_clones." DISCOVERY_TIMEOUT 60)
endif()

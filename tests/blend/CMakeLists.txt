# Tests of glskin_anim_blend: the multi-clip robot rigs are built by hand in rig.hpp.
foreach(name playback pose crossfade root_motion options no_alloc morph restrict)
  add_executable(test_blend_${name} test_${name}.cpp)
  target_link_libraries(test_blend_${name} PRIVATE glskin_anim_blend GTest::gtest_main)
  gtest_discover_tests(test_blend_${name} TEST_PREFIX "blend_${name}." DISCOVERY_TIMEOUT 60)
endforeach()

# On the public sample files, once the glTF loader links.
if(GLSKIN_HAVE_SAMPLES AND TARGET glskin_gltf)
  add_executable(test_blend_samples test_samples.cpp)
  target_link_libraries(test_blend_samples PRIVATE glskin_anim_blend glskin_gltf GTest::gtest_main)
  target_compile_definitions(test_blend_samples PRIVATE GLSKIN_SAMPLES_DIR="${GLSKIN_SAMPLES_DIR}")
  gtest_discover_tests(test_blend_samples TEST_PREFIX "blend_samples." DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS samples)
endif()

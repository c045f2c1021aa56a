# GPU tests: a shader lint (glslangValidator) and real renders on a headless context.
find_program(GLSLANG_VALIDATOR glslangValidator)

add_executable(test_gpu_shader_lint test_gpu_shader_lint.cpp)
target_link_libraries(test_gpu_shader_lint PRIVATE GTest::gtest_main)
target_compile_definitions(test_gpu_shader_lint PRIVATE
  GLSKIN_SHADER_DIR="${CMAKE_SOURCE_DIR}/shaders"
  GLSKIN_GLSLANG_VALIDATOR="${GLSLANG_VALIDATOR}"
  GLSKIN_LINT_SCRATCH="${CMAKE_CURRENT_BINARY_DIR}/lint_scratch")
gtest_discover_tests(test_gpu_shader_lint DISCOVERY_TIMEOUT 60)

add_executable(test_gpu_camera test_gpu_camera.cpp)
target_link_libraries(test_gpu_camera PRIVATE glskin_gpu GTest::gtest_main)
gtest_discover_tests(test_gpu_camera DISCOVERY_TIMEOUT 60)

add_executable(test_gpu_morph_selection test_gpu_morph_selection.cpp)
target_link_libraries(test_gpu_morph_selection PRIVATE glskin_gpu GTest::gtest_main)
gtest_discover_tests(test_gpu_morph_selection DISCOVERY_TIMEOUT 60)

add_executable(test_gpu_render test_gpu_render.cpp)
target_link_libraries(test_gpu_render PRIVATE glskin_gpu glskin_context GTest::gtest_main PkgConfig::STB)
target_compile_definitions(test_gpu_render PRIVATE GLSKIN_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(test_gpu_render DISCOVERY_TIMEOUT 60)

add_executable(test_gpu_skin_capture test_gpu_skin_capture.cpp)
target_link_libraries(test_gpu_skin_capture PRIVATE glskin_gpu glskin_context GTest::gtest_main)
gtest_discover_tests(test_gpu_skin_capture DISCOVERY_TIMEOUT 60)
add_executable(test_gpu_tangent_capture test_gpu_tangent_capture.cpp)
target_link_libraries(test_gpu_tangent_capture PRIVATE glskin_gpu glskin_skin glskin_context GTest::gtest_main)
gtest_discover_tests(test_gpu_tangent_capture DISCOVERY_TIMEOUT 60)

add_executable(test_gpu_backends test_gpu_backends.cpp)
target_link_libraries(test_gpu_backends PRIVATE glskin_gpu glskin_context GTest::gtest_main)
gtest_discover_tests(test_gpu_backends DISCOVERY_TIMEOUT 60)

add_executable(test_gpu_no_alloc test_gpu_no_alloc.cpp)
target_link_libraries(test_gpu_no_alloc PRIVATE glskin_gpu glskin_context GTest::gtest_main)
gtest_discover_tests(test_gpu_no_alloc DISCOVERY_TIMEOUT 60)

add_executable(test_gpu_dqs test_gpu_dqs.cpp)
target_link_libraries(test_gpu_dqs PRIVATE glskin_gpu glskin_skin glskin_context GTest::gtest_main)
gtest_discover_tests(test_gpu_dqs DISCOVERY_TIMEOUT 60)

add_executable(test_gpu_pbr test_gpu_pbr.cpp)
target_link_libraries(test_gpu_pbr PRIVATE glskin_gpu glskin_context GTest::gtest_main)
gtest_discover_tests(test_gpu_pbr DISCOVERY_TIMEOUT 60)

# Image-based lighting, CPU side (no context): SH, the BRDF table, prefiltering, the RGBE reader.
add_executable(test_gpu_environment test_gpu_environment.cpp)
target_link_libraries(test_gpu_environment PRIVATE glskin_gpu glskin_image GTest::gtest_main)
gtest_discover_tests(test_gpu_environment DISCOVERY_TIMEOUT 60)

# Image-based lighting on a real context: white furnace tests.
add_executable(test_gpu_ibl test_gpu_ibl.cpp)
target_link_libraries(test_gpu_ibl PRIVATE glskin_gpu glskin_image glskin_context GTest::gtest_main)
gtest_discover_tests(test_gpu_ibl DISCOVERY_TIMEOUT 60)

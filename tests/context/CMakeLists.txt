add_executable(test_context_parse test_context_parse.cpp)
target_link_libraries(test_context_parse PRIVATE glskin_context GTest::gtest_main)
gtest_discover_tests(test_context_parse DISCOVERY_TIMEOUT 60)

add_executable(test_context_headless test_context_headless.cpp)
target_link_libraries(test_context_headless PRIVATE glskin_context GTest::gtest_main)
gtest_discover_tests(test_context_headless DISCOVERY_TIMEOUT 60)

# The link-order trap (DESIGN.md): the same tests in a binary that links libOpenGL ahead of
# libOSMesa, as the viewer's binary will. Loading through proc_loader() must keep both paths working.
find_package(OpenGL COMPONENTS OpenGL)
if(TARGET OpenGL::OpenGL)
  add_executable(test_context_libopengl_first test_context_headless.cpp)
  target_link_libraries(test_context_libopengl_first PRIVATE OpenGL::OpenGL glskin_context GTest::gtest_main)
  target_link_options(test_context_libopengl_first PRIVATE -Wl,--no-as-needed)
  gtest_discover_tests(test_context_libopengl_first DISCOVERY_TIMEOUT 60)
endif()

# Its own main(): it hides every EGL vendor before the first EGL call.
add_executable(test_context_fallback test_context_fallback.cpp)
target_link_libraries(test_context_fallback PRIVATE glskin_context GTest::gtest)
gtest_discover_tests(test_context_fallback DISCOVERY_TIMEOUT 60)

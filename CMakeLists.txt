cmake_minimum_required(VERSION 3.25)
project(glskin VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Position-independent static libraries: the Python module (a shared object) links them, and so may a
# user's shared library linking the installed ones.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GLSKIN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GLSKIN_BUILD_TESTS "Build the test suite" ON)

add_compile_options(-Wall -Wextra -Wno-missing-field-initializers)
if(GLSKIN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every dependency is a Debian package (see third_party/README.md).
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(glfw3 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
# Compressed glTF (src/gltf): Draco geometry, WebP images, meshopt buffer views.
pkg_check_modules(DRACO REQUIRED IMPORTED_TARGET draco)
pkg_check_modules(WEBP REQUIRED IMPORTED_TARGET libwebp)
find_package(meshoptimizer REQUIRED)

# Shared compile settings for glskin's own libraries.
add_library(glskin_options INTERFACE)
# Installed, the headers are under include/glskin: users write <glskin/anim/evaluator.hpp>, and the headers'
# own "scene/asset.hpp" resolve through include/glskin.
include(cmake/GlskinInstall.cmake)
target_include_directories(glskin_options INTERFACE $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/src>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> $<INSTALL_INTERFACE:${GLSKIN_INSTALL_INCLUDEDIR}>)
target_compile_definitions(glskin_options INTERFACE GLM_ENABLE_EXPERIMENTAL)
target_link_libraries(glskin_options INTERFACE glm::glm)
glskin_install_library(glskin_options options)

# Layers, bottom up (DESIGN.md: an arrow means "may include").
add_subdirectory(src/math)
add_subdirectory(src/scene)
add_subdirectory(src/gltf)
add_subdirectory(src/anim)
add_subdirectory(src/anim/path)
add_subdirectory(src/anim/ik)
add_subdirectory(src/anim/blend)
add_subdirectory(src/skin)
add_subdirectory(src/image)
add_subdirectory(src/video)
add_subdirectory(src/context)
add_subdirectory(src/gpu)
add_subdirectory(src/report)
add_subdirectory(src/demo)
add_subdirectory(src/viewer)
add_subdirectory(src/app)
add_subdirectory(tools)
add_subdirectory(python)  # the Python module (skipped with a message without pybind11/NumPy)
glskin_install_package()

# Benchmarks (Google Benchmark): programs that print figures; scripts/bench runs them.
option(GLSKIN_BUILD_BENCH "Build the benchmark programs" ON)
if(GLSKIN_BUILD_BENCH AND EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

# The libFuzzer harness needs clang; scripts/fuzz builds it in its own build folder.
if(EXISTS ${CMAKE_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()

# The public glTF sample models (the Khronos glTF-Sample-Models layout: NAME/NAME.gltf, and a README.md),
# which a clone does not have: the user names the folder, -DGLSKIN_SAMPLES_DIR=DIR or the environment
# variable GLSKIN_SAMPLES_DIR when the build folder is first configured (CI's .ci/run sets it). Tests that
# read them are registered only when it is set and holds the models, under the ctest label "samples";
# scripts/fuzz and scripts/update-goldens read the same setting (scripts/samples-dir).
set(GLSKIN_SAMPLES_DIR "" CACHE PATH "glTF sample models (default: the environment's GLSKIN_SAMPLES_DIR)")
if(GLSKIN_SAMPLES_DIR STREQUAL "" AND NOT "$ENV{GLSKIN_SAMPLES_DIR}" STREQUAL "")
  set_property(CACHE GLSKIN_SAMPLES_DIR PROPERTY VALUE "$ENV{GLSKIN_SAMPLES_DIR}")
endif()
if(NOT GLSKIN_SAMPLES_DIR STREQUAL "" AND EXISTS "${GLSKIN_SAMPLES_DIR}/README.md")
  set(GLSKIN_HAVE_SAMPLES ON)
else()
  set(GLSKIN_HAVE_SAMPLES OFF)
endif()

if(GLSKIN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

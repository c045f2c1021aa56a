# Benchmarks: programs that print figures (scripts/bench runs them and prints one table).
#   bench_anim   Google Benchmark: ns per joint / per vertex of the evaluator phases and CPU skinning
#   bench_count  a fixed number of frames of one phase, for callgrind's exact instruction counts
#   bench_load   glTF load time per MB;  bench_render  headless frames per second (EGL, OSMesa)
find_package(benchmark REQUIRED)

add_executable(bench_anim bench_anim.cpp)
target_link_libraries(bench_anim PRIVATE glskin_skin benchmark::benchmark)

add_executable(bench_count bench_count.cpp)
target_link_libraries(bench_count PRIVATE glskin_skin glskin_gltf glskin_anim_blend)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ik/CMakeLists.txt)
  add_subdirectory(ik)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/blend/CMakeLists.txt)
  add_subdirectory(blend)
endif()

add_executable(bench_load bench_load.cpp)
target_link_libraries(bench_load PRIVATE glskin_gltf)

add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE glskin_gpu glskin_skin glskin_gltf glskin_context)

# The crowd's CPU half (src/app/crowd.cpp is built here until src/app lists it).
find_package(Threads REQUIRED)
add_executable(bench_crowd bench_crowd.cpp ${CMAKE_SOURCE_DIR}/src/app/crowd.cpp)
target_link_libraries(bench_crowd PRIVATE glskin_image glskin_gpu glskin_skin glskin_gltf glskin_context Threads::Threads)

# The C++ half of bench/python_evaluate.py (Python module vs C++ per evaluate call).
add_executable(bench_evaluate_file bench_evaluate_file.cpp)
target_link_libraries(bench_evaluate_file PRIVATE glskin_gltf glskin_skin)

# Blend benchmarks (Google Benchmark): ns per joint per layer on a generated 64-joint rig.
# The top level adds this folder with add_subdirectory(bench/blend).
find_package(benchmark REQUIRED)
add_executable(bench_blend ${CMAKE_CURRENT_LIST_DIR}/bench_blend.cpp)
target_link_libraries(bench_blend PRIVATE glskin_anim_blend benchmark::benchmark)

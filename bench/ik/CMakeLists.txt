# bench_ik: microseconds and iterations per IK solve, per solver, on chains of 2, 5 and 20 joints.
find_package(benchmark REQUIRED)
add_executable(bench_ik bench_ik.cpp)
target_link_libraries(bench_ik PRIVATE glskin_anim_ik benchmark::benchmark)

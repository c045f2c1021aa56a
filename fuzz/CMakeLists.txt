# libFuzzer harness over the loader, the evaluator and CPU skinning. libFuzzer ships with clang only,
# so with GCC (the normal build) this folder adds nothing; scripts/fuzz configures build-fuzz/ with
# clang and the fuzzer, ASan and UBSan flags on every glskin library.
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  add_executable(fuzz_load fuzz_load.cpp)
  target_link_libraries(fuzz_load PRIVATE glskin_gltf glskin_anim glskin_skin)
  target_compile_options(fuzz_load PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
  target_link_options(fuzz_load PRIVATE -fsanitize=fuzzer,address,undefined)

  # Seed writer: the loader tests' skinned triangle (as .gltf and .glb) and its variants, so the
  # corpus starts from the files the tests write. A normal program, not a fuzzer.
  set(glskin_gltf_test_util ${CMAKE_SOURCE_DIR}/tests/gltf/gltf_test_util.cpp)
  if(EXISTS ${glskin_gltf_test_util})
    add_executable(fuzz_make_seeds make_seeds.cpp ${glskin_gltf_test_util})
    target_include_directories(fuzz_make_seeds PRIVATE ${CMAKE_SOURCE_DIR}/tests/gltf)
    target_link_libraries(fuzz_make_seeds PRIVATE glskin_gltf nlohmann_json::nlohmann_json)
  endif()
endif()

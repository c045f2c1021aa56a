# Tests of the demo pictures: the geometry helpers and the numbers behind the pictures (no GL), the command's listing and errors, and a
# golden image of every demo with EGL and with OSMesa.
add_executable(test_demo_geometry test_demo_geometry.cpp)
target_link_libraries(test_demo_geometry PRIVATE glskin_demo GTest::gtest_main)
gtest_discover_tests(test_demo_geometry DISCOVERY_TIMEOUT 60)

add_executable(test_demo_claims test_demo_claims.cpp)
target_link_libraries(test_demo_claims PRIVATE glskin_demo GTest::gtest_main)
gtest_discover_tests(test_demo_claims DISCOVERY_TIMEOUT 60)

if(NOT TARGET glskin)
  return()
endif()
set(GLSKIN_BIN $<TARGET_FILE:glskin>)
set(EXPECT_FAILURE ${CMAKE_SOURCE_DIR}/tests/app/expect_failure.sh)
set(DEMO_OUT ${CMAKE_CURRENT_BINARY_DIR}/demo-out)

# --list names every demo, one line each.
add_test(NAME demo_list COMMAND ${GLSKIN_BIN} demo --list)
set_tests_properties(demo_list PROPERTIES
  PASS_REGULAR_EXPRESSION "curves [^\n]+\nspeed [^\n]+\npath-frames [^\n]+\nrotation [^\n]+\nik [^\n]+\ntwist [^\n]+\n")

# Bad usage: exit 2 and one line on stderr naming the problem. NAME|TEXT|ARGUMENTS separated by ^.
file(MAKE_DIRECTORY ${DEMO_OUT})
file(WRITE ${DEMO_OUT}/exists.png "")
set(failure_cases
  "unknown_demo|no demo 'curvez'|demo^curvez"
  "missing_name|missing argument NAME|demo"
  "still_with_time|is a still picture|demo^curves^--time^1"
  "time_and_frames|either --time or --frames|demo^rotation^--time^1^--frames^3"
  "bad_frames|--frames zero|demo^rotation^--frames^zero"
  "frames_without_number|needs a frame number|demo^rotation^--frames^3^--output^${DEMO_OUT}/x.png"
  "bad_size|--size 12:34|demo^curves^--size^12:34"
  "bad_backend|--backend vulkan|demo^curves^--backend^vulkan"
  "existing_output|use --overwrite|demo^curves^--output^${DEMO_OUT}/exists.png"
  "unknown_option|unknown option '--colour'|demo^curves^--colour^red"
)
foreach(case IN LISTS failure_cases)
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 expected)
  list(GET parts 2 joined_args)
  string(REPLACE "^" ";" command_args "${joined_args}")
  add_test(NAME demo_rejects_${name} COMMAND ${EXPECT_FAILURE} 2 "${expected}" ${GLSKIN_BIN} ${command_args})
endforeach()

# --frames writes a numbered sequence.
add_test(NAME demo_frames_sequence
  COMMAND ${CMAKE_COMMAND} -DGLSKIN=${GLSKIN_BIN} -DOUT=${DEMO_OUT}/frames
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_frames.cmake)

# Golden images, strict on llvmpipe (GLSKIN_GOLDEN_COMPARE, shared with tests/app, relaxes it elsewhere).
if(NOT DEFINED GLSKIN_GOLDEN_COMPARE)
  set(GLSKIN_GOLDEN_COMPARE "--max-diff;0")
endif()
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/golden_cases.txt demo_cases)
foreach(line IN LISTS demo_cases)
  separate_arguments(words UNIX_COMMAND "${line}")
  list(POP_FRONT words name)
  foreach(backend egl osmesa)
    add_test(NAME demo_golden_${name}_${backend}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/demo_golden.sh ${GLSKIN_BIN} ${CMAKE_SOURCE_DIR}/tests/golden
              ${CMAKE_BINARY_DIR}/golden-out ${name} ${backend} ${GLSKIN_GOLDEN_COMPARE} -- ${words}
              --backend ${backend})
  endforeach()
endforeach()

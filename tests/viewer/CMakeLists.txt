# glskin view: unit tests of the viewer's logic (no window), and end-to-end tests in a real GLFW
# window under Xvfb: a --no-ui screenshot must equal `glskin render` of the same model, time, size and
# camera (strict on llvmpipe), bad models keep the viewer alive, odd sizes and resizes work, and no
# display gives exit 2 with a one-line message.
add_executable(test_viewer_logic test_viewer_logic.cpp)
target_link_libraries(test_viewer_logic PRIVATE glskin_viewer GTest::gtest_main)
target_compile_definitions(test_viewer_logic PRIVATE GLSKIN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(test_viewer_logic DISCOVERY_TIMEOUT 60)

find_program(XVFB_RUN xvfb-run)
if(NOT XVFB_RUN)
  message(STATUS "xvfb-run not found: the viewer's window tests are not registered")
  return()
endif()

set(GLSKIN_BIN $<TARGET_FILE:glskin>)
set(VIEWER_TEST ${CMAKE_CURRENT_SOURCE_DIR}/viewer_test.sh)
set(VIEWER_OUT ${CMAKE_BINARY_DIR}/viewer-out)
set(TENTACLE ${CMAKE_SOURCE_DIR}/assets/tentacle.gltf)
# -a picks a free display number, so these tests can run in parallel with each other.
set(XVFB ${XVFB_RUN} -a -s "-screen 0 1280x1024x24")
set(BAD_MODEL ${CMAKE_CURRENT_BINARY_DIR}/bad_node.gltf)
file(WRITE ${BAD_MODEL} "{\"asset\":{\"version\":\"2.0\"},\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"mesh\":5}]}")

function(viewer_test name)
  add_test(NAME viewer_${name} COMMAND ${XVFB} ${VIEWER_TEST} ${ARGN})
  set_tests_properties(viewer_${name} PROPERTIES TIMEOUT 120 LABELS viewer)
endfunction()

viewer_test(matches_render_wave_0.7 match ${GLSKIN_BIN} ${VIEWER_OUT} ${TENTACLE} 256x256 0.7 --animation wave)
viewer_test(matches_render_curl_1.0 match ${GLSKIN_BIN} ${VIEWER_OUT} ${TENTACLE} 320x240 1.0 --animation curl)
viewer_test(matches_render_rest match ${GLSKIN_BIN} ${VIEWER_OUT} ${TENTACLE} 200x300 0 --animation none)
viewer_test(matches_render_odd_size match ${GLSKIN_BIN} ${VIEWER_OUT} ${TENTACLE} 333x207 0.35)
viewer_test(matches_render_background match ${GLSKIN_BIN} ${VIEWER_OUT} ${TENTACLE} 128x128 0.2 --background ff8000)
# KHR_node_visibility: at 1.5 s the middle quad and its child are hidden; the viewer must skip them as render does.
viewer_test(matches_render_hidden_node match ${GLSKIN_BIN} ${VIEWER_OUT}
            ${CMAKE_SOURCE_DIR}/tests/app/data/visibility_quads.gltf 256x256 1.5)
viewer_test(resize_to_odd_size resize ${GLSKIN_BIN} ${VIEWER_OUT} ${TENTACLE} 256x256 317x199 0.7)
# Keys, pressed through --keys after the first frame: Home rewinds, B then F shows the bind pose framed, two steps
# back from 0.7 s land on 0.7 - 2/30 s, Space resumes play (so the picture is not the paused one).
viewer_test(key_home_rewinds keys ${GLSKIN_BIN} ${VIEWER_OUT} ${TENTACLE} 256x256 1.2 ^ 0)
viewer_test(key_b_bind_pose keys ${GLSKIN_BIN} ${VIEWER_OUT} ${TENTACLE} 256x256 1.2 BF 0 --animation none)
viewer_test(key_steps_back keys ${GLSKIN_BIN} ${VIEWER_OUT} ${TENTACLE} 256x256 0.7 << 0.6333333)
# Blend mode (--blend-weights, one weight per clip): one clip at 1 is that clip; two at 0.5 are render --blend.
viewer_test(blend_weights_one_clip scripted ${GLSKIN_BIN} ${VIEWER_OUT} blend_1_0 ${TENTACLE} 256x256 0.7
            --blend-weights 1,0 -- --animation 0)
viewer_test(blend_weights_half_half scripted ${GLSKIN_BIN} ${VIEWER_OUT} blend_half ${TENTACLE} 256x256 0.7
            --blend-weights 0.5,0.5 -- --blend wave:0.5,curl:0.5)
viewer_test(blend_weights_past_a_clip_end scripted ${GLSKIN_BIN} ${VIEWER_OUT} blend_late ${TENTACLE} 300x200 2.9
            --blend-weights 0.3,0.7 -- --blend wave:0.3,curl:0.7)
# IK from the start (--ik-chain/--ik-target): the solved pose is render's with the same options.
viewer_test(ik_two_bone_matches_render scripted ${GLSKIN_BIN} ${VIEWER_OUT} ik_two_bone ${TENTACLE} 256x256 0.4
            --ik-chain Joint2,Joint4 --ik-target 0.6,2.6,0.4 -- --ik-chain Joint2,Joint4 --ik-target 0.6,2.6,0.4)
viewer_test(ik_dls_matches_render scripted ${GLSKIN_BIN} ${VIEWER_OUT} ik_dls ${TENTACLE} 256x256 1.3
            --ik-chain Joint1,Joint4 --ik-target 1.0,2.5,0.5 -- --ik-chain Joint1,Joint4 --ik-target 1.0,2.5,0.5)
# Dual quaternion skinning (1.8 % of this picture differs from LBS): from the start, and switched on by D.
viewer_test(skinning_dqs_matches_render scripted ${GLSKIN_BIN} ${VIEWER_OUT} dqs ${TENTACLE} 256x256 0.7
            --skinning dqs -- --skinning dqs)
viewer_test(key_d_switches_to_dqs keys ${GLSKIN_BIN} ${VIEWER_OUT} ${TENTACLE} 256x256 0.7 D 0.7 --skinning dqs)
# The file's cameras (tests/app/data/camera_quad.gltf; its clip moves camera 0): --camera N from the start, and C
# cycling orbit -> 0 -> 1 -> 2 -> orbit (camera 3 is on no node, so it is skipped).
set(CAMERA_QUAD ${CMAKE_SOURCE_DIR}/tests/app/data/camera_quad.gltf)
viewer_test(file_camera_matches_render scripted ${GLSKIN_BIN} ${VIEWER_OUT} file_camera ${CAMERA_QUAD} 256x256 0.5
            --camera 0 -- --camera 0)
viewer_test(key_c_second_camera keys ${GLSKIN_BIN} ${VIEWER_OUT} ${CAMERA_QUAD} 256x256 0.5 CC 0.5 --camera 1)
viewer_test(key_c_back_to_orbit keys ${GLSKIN_BIN} ${VIEWER_OUT} ${CAMERA_QUAD} 256x256 0.5 CCCC 0.5)
viewer_test(key_w_wireframe wireframe ${GLSKIN_BIN} ${VIEWER_OUT} ${TENTACLE} 256x256 0.7)
viewer_test(key_p_screenshots_never_overwrite screenshot_key ${GLSKIN_BIN} ${VIEWER_OUT} ${TENTACLE})
viewer_test(opens_without_a_model empty ${GLSKIN_BIN} ${VIEWER_OUT})
viewer_test(bad_model_keeps_running bad_model ${GLSKIN_BIN} ${VIEWER_OUT} ${TENTACLE} ${BAD_MODEL})
viewer_test(panel_screenshot panel ${GLSKIN_BIN} ${VIEWER_OUT} ${TENTACLE} 900x640 0.7 ${VIEWER_OUT}/panel.png)
# J: the joint names over the skeleton (drawn with image::draw_text into the frame).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME viewer_joint_names_key
    COMMAND ${XVFB} ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/joint_names_check.py ${GLSKIN_BIN} ${TENTACLE}
            ${VIEWER_OUT}/joint_names)
  set_tests_properties(viewer_joint_names_key PROPERTIES TIMEOUT 120 LABELS viewer)
endif()
# The ground (G) and its shadow (S): --ground/--shadow from the start and the keys equal render --ground on; the grid
# lines and the shadow land where ground_check.py computes them from the camera, the clip's bounds and the light.
viewer_test(ground_matches_render scripted ${GLSKIN_BIN} ${VIEWER_OUT} ground ${TENTACLE} 300x240 0.7
            --ground on --shadow on --light 1,1,0.3 -- --ground on --light 1,1,0.3)
viewer_test(key_g_s_ground_and_shadow keys ${GLSKIN_BIN} ${VIEWER_OUT} ${TENTACLE} 256x256 0.7 GS 0.7 --ground on)
# Debug views: M steps through the panel combo's list (none, base-color, normal-geometry, ...); --debug-view and the
# other shading options from the start are render's.
viewer_test(key_m_debug_view keys ${GLSKIN_BIN} ${VIEWER_OUT} ${TENTACLE} 256x256 0.7 MM 0.7 --debug-view normal-geometry)
viewer_test(debug_view_matches_render scripted ${GLSKIN_BIN} ${VIEWER_OUT} debug_roughness
            ${CMAKE_SOURCE_DIR}/assets/pbr/spheres.gltf 256x256 0 --debug-view roughness -- --debug-view roughness)
viewer_test(shading_options_match_render scripted ${GLSKIN_BIN} ${VIEWER_OUT} shading
            ${CMAKE_SOURCE_DIR}/assets/pbr/spheres.gltf 256x256 0 --light -1,0.5,1,4 --ambient 0.2 --exposure 0.5
            --tone-mapping pbr-neutral -- --light -1,0.5,1,4 --ambient 0.2 --exposure 0.5 --tone-mapping pbr-neutral)
# KHR_animation_pointer in the viewer: material factors, texture transforms, the spot light and (camera 0) the lens
# animate as in render.
set(POINTER_SCENE ${CMAKE_SOURCE_DIR}/tests/app/data/pointer_scene.gltf)
viewer_test(animated_pointers_match_render match ${GLSKIN_BIN} ${VIEWER_OUT} ${POINTER_SCENE} 256x256 0.5)
viewer_test(animated_camera_lens_matches_render scripted ${GLSKIN_BIN} ${VIEWER_OUT} pointer_camera ${POINTER_SCENE}
            256x256 0.5 --camera 0 -- --camera 0)
if(Python3_FOUND)
  add_test(NAME viewer_ground_grid_and_shadow_positions
    COMMAND ${XVFB} ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/ground_check.py ${GLSKIN_BIN} ${TENTACLE}
            ${VIEWER_OUT}/ground)
  add_test(NAME viewer_pick_shows_the_animated_material
    COMMAND ${XVFB} ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/pick_check.py ${GLSKIN_BIN} ${POINTER_SCENE}
            ${VIEWER_OUT}/pick)
  set_tests_properties(viewer_ground_grid_and_shadow_positions viewer_pick_shows_the_animated_material
                       PROPERTIES TIMEOUT 120 LABELS viewer)
endif()
if(TARGET glskin_demo)
  viewer_test(demo_matches_glskin_demo_rotation demo ${GLSKIN_BIN} ${VIEWER_OUT} rotation 400x300 1.3)
  viewer_test(demo_matches_glskin_demo_curves demo ${GLSKIN_BIN} ${VIEWER_OUT} curves 333x211 -)
endif()
# Without xvfb-run: the case itself removes DISPLAY.
add_test(NAME viewer_no_display_exits_2 COMMAND ${VIEWER_TEST} no_display ${GLSKIN_BIN} ${VIEWER_OUT} ${TENTACLE})
set_tests_properties(viewer_no_display_exits_2 PROPERTIES LABELS viewer)

if(GLSKIN_HAVE_SAMPLES)
  viewer_test(matches_render_cesiumman match ${GLSKIN_BIN} ${VIEWER_OUT}
              ${GLSKIN_SAMPLES_DIR}/CesiumMan/CesiumMan.gltf 300x400 0.5)
  set_tests_properties(viewer_matches_render_cesiumman PROPERTIES LABELS "viewer;samples")
endif()

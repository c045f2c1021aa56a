# End-to-end tests of the glskin command: the bundled asset, error handling, golden images, CPU vs GPU.
set(GLSKIN_BIN $<TARGET_FILE:glskin>)
set(EXPECT_FAILURE ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.sh)
set(BAD_DIR ${CMAKE_CURRENT_BINARY_DIR}/bad_inputs)

# Each case: NAME|TEXT STDERR MUST CONTAIN|ARGUMENTS separated by ^ → test app_rejects_NAME (exit 2, one line).
function(add_failure_cases)
  foreach(case IN LISTS ARGN)
    string(REPLACE "|" ";" parts "${case}")
    list(GET parts 0 name)
    list(GET parts 1 expected)
    list(GET parts 2 joined_args)
    string(REPLACE "^" ";" command_args "${joined_args}")
    add_test(NAME app_rejects_${name} COMMAND ${EXPECT_FAILURE} 2 "${expected}" ${GLSKIN_BIN} ${command_args})
  endforeach()
endfunction()

# The committed default asset is exactly what its generator makes.
add_test(NAME app_asset_is_generated
  COMMAND ${CMAKE_COMMAND} -DGENERATOR=$<TARGET_FILE:glskin_make_tentacle>
          -DEXPECTED=${CMAKE_SOURCE_DIR}/assets/tentacle.gltf -DOUT=${CMAKE_CURRENT_BINARY_DIR}/tentacle.gltf
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_generated.cmake)

# The Khronos glTF validator reports no errors on it (installed by scripts/install-deps).
find_program(NODE_EXECUTABLE node)
if(NODE_EXECUTABLE)
  add_test(NAME app_asset_passes_gltf_validator
    COMMAND ${CMAKE_COMMAND} -E env NODE_PATH=${CMAKE_SOURCE_DIR}/.cache/gltf-validator/node_modules
            ${NODE_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/validate_gltf.js ${CMAKE_SOURCE_DIR}/assets/tentacle.gltf)
endif()

# The PBR test models (assets/pbr) are exactly what their generator makes, and valid glTF.
set(PBR_MODELS spheres.gltf textured.gltf alpha.gltf vertex_colors.gltf lights.gltf)
add_test(NAME app_pbr_models_are_generated
  COMMAND ${CMAKE_COMMAND} -DGENERATOR=$<TARGET_FILE:glskin_make_pbr_models>
          -DEXPECTED_DIR=${CMAKE_SOURCE_DIR}/assets/pbr -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/pbr
          "-DMODELS=${PBR_MODELS}" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_pbr_models.cmake)
if(NODE_EXECUTABLE)
  foreach(model ${PBR_MODELS})
    string(REPLACE ".gltf" "" stem ${model})
    add_test(NAME app_pbr_${stem}_passes_gltf_validator
      COMMAND ${CMAKE_COMMAND} -E env NODE_PATH=${CMAKE_SOURCE_DIR}/.cache/gltf-validator/node_modules
              ${NODE_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/validate_gltf.js ${CMAKE_SOURCE_DIR}/assets/pbr/${model})
  endforeach()
endif()

# Bad usage and bad input: exit 2, one line on stderr that names the problem, no crash.
# Each case: NAME|TEXT STDERR MUST CONTAIN|ARGUMENTS separated by ^.
file(MAKE_DIRECTORY ${BAD_DIR})
file(WRITE ${BAD_DIR}/not_json.gltf "this is not JSON {")
file(WRITE ${BAD_DIR}/truncated.glb "glTF")
file(WRITE ${BAD_DIR}/bad_node.gltf
  "{\"asset\":{\"version\":\"2.0\"},\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"mesh\":5}]}")
file(WRITE ${BAD_DIR}/missing_buffer.gltf
  "{\"asset\":{\"version\":\"2.0\"},\"buffers\":[{\"uri\":\"nowhere.bin\",\"byteLength\":12}]}")
set(TENTACLE ${CMAKE_SOURCE_DIR}/assets/tentacle.gltf)
set(failure_cases
  "unknown_command|glskin: unknown command 'rendr'|rendr"
  "unknown_option|unknown option '--frame'|render^${TENTACLE}^--frame^3"
  "missing_model|missing argument|render"
  "bad_size|--size 12:34|render^${TENTACLE}^--size^12:34"
  "bad_backend|--backend vulkan|render^${TENTACLE}^--backend^vulkan"
  "bad_time|--time soon|render^${TENTACLE}^--time^soon"
  "time_and_frames|either --time or --frames|render^${TENTACLE}^--time^1^--frames^3"
  "bad_animation|no animation of that name|render^${TENTACLE}^--animation^walk"
  "animation_out_of_range|the file has 2 animations|pose^${TENTACLE}^--animation^7"
  "bad_camera|seven numbers|render^${TENTACLE}^--camera^1,2,3"
  "bad_pattern|only %d|render^${TENTACLE}^--output^${BAD_DIR}/x_%s.png"
  "pattern_without_number|needs a frame number|render^${TENTACLE}^--frames^3^--output^${BAD_DIR}/x.png"
  "missing_file|no_such_file.gltf|info^${BAD_DIR}/no_such_file.gltf"
  "not_json|not_json.gltf|info^${BAD_DIR}/not_json.gltf"
  "truncated_glb|truncated.glb|info^${BAD_DIR}/truncated.glb"
  "node_mesh_out_of_range|/nodes/0/mesh|render^${BAD_DIR}/bad_node.gltf"
  "missing_buffer|nowhere.bin|pose^${BAD_DIR}/missing_buffer.gltf"
  "bad_times|--times 0,,1|pose^${TENTACLE}^--times^0,,1"
  "compare_missing_image|no_such.png|compare^${BAD_DIR}/no_such.png^${BAD_DIR}/no_such.png"
  "bad_light|--light 1,2: expected DX,DY,DZ|render^${TENTACLE}^--light^1,2"
  "zero_light|--light 0,0,0: the direction is zero|render^${TENTACLE}^--light^0,0,0"
  "bad_ambient|--ambient -1|render^${TENTACLE}^--ambient^-1"
  "bad_file_lights|--file-lights maybe|render^${TENTACLE}^--file-lights^maybe"
  "bad_exposure|--exposure bright|render^${TENTACLE}^--exposure^bright"
  "bad_tone_mapping|--tone-mapping filmic: expected none, pbr-neutral or aces|render^${TENTACLE}^--tone-mapping^filmic"
  "bad_debug_view|--debug-view depth: expected none|render^${TENTACLE}^--debug-view^depth"
  "bad_background|expected a hex colour RRGGBB or transparent|render^${TENTACLE}^--background^clear"
  "bad_ground|--ground yes: expected on or off|render^${TENTACLE}^--ground^yes"
  "ground_with_crowd|--ground draws under one model, not a --crowd|render^${TENTACLE}^--ground^on^--crowd^4"
  "view_bad_ground|--ground maybe: expected on or off|view^${TENTACLE}^--ground^maybe"
  "view_bad_shadow|--shadow 1: expected on or off|view^${TENTACLE}^--shadow^1"
  "view_bad_pick|--pick 3: expected pixel coordinates X,Y|view^${TENTACLE}^--pick^3"
  "view_bad_debug_view|--debug-view foo: expected none|view^${TENTACLE}^--debug-view^foo"
)
add_failure_cases(${failure_cases})

# --environment FILE.hdr: a missing, foreign, malformed, truncated or oversized Radiance file is one line
# and exit 2 (the oversized header is refused before any pixel memory is taken).
file(WRITE ${BAD_DIR}/truncated.hdr "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 8 +X 16\nabcdefgh")
file(WRITE ${BAD_DIR}/square.hdr "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 16 +X 16\n")
file(WRITE ${BAD_DIR}/huge.hdr "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 30000 +X 60000\n")
file(WRITE ${BAD_DIR}/no_format.hdr "#?RADIANCE\nEXPOSURE=1\n\n-Y 8 +X 16\n")
add_failure_cases(
  "environment_missing|--environment ${BAD_DIR}/nowhere.hdr: no such file|render^${TENTACLE}^--environment^${BAD_DIR}/nowhere.hdr"
  "environment_not_hdr|not a Radiance HDR file|render^${TENTACLE}^--environment^${TENTACLE}"
  "environment_truncated|truncated pixel data (scanline 0)|render^${TENTACLE}^--environment^${BAD_DIR}/truncated.hdr"
  "environment_not_equirect|16x16: an equirectangular map is twice as wide as high|render^${TENTACLE}^--environment^${BAD_DIR}/square.hdr"
  "environment_oversized|60000x30000, larger than the 4096x2048 glskin reads|render^${TENTACLE}^--environment^${BAD_DIR}/huge.hdr"
  "environment_no_format|no FORMAT=32-bit_rle_rgbe line|render^${TENTACLE}^--environment^${BAD_DIR}/no_format.hdr")

# Golden images: every case with EGL and with OSMesa against the same PNG (byte-identical on llvmpipe).
set(GLSKIN_GOLDEN_COMPARE "--max-diff;0" CACHE STRING
    "glskin compare options for golden tests (strict on llvmpipe; e.g. --threshold;8;--max-diff;255;--max-fraction;0.002 on other drivers)")
file(STRINGS ${CMAKE_SOURCE_DIR}/tests/golden/cases.txt golden_lines REGEX "^(core|samples) ")
foreach(line IN LISTS golden_lines)
  string(REPLACE "@SAMPLES@" "${GLSKIN_SAMPLES_DIR}" line "${line}")
  separate_arguments(words UNIX_COMMAND "${line}")
  list(POP_FRONT words label name)
  if(label STREQUAL "samples" AND NOT GLSKIN_HAVE_SAMPLES)
    continue()
  endif()
  foreach(backend egl osmesa)
    add_test(NAME golden_${name}_${backend}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden.sh ${GLSKIN_BIN} ${CMAKE_SOURCE_DIR}/tests/golden
              ${CMAKE_BINARY_DIR}/golden-out ${name} ${backend} ${GLSKIN_GOLDEN_COMPARE} -- ${words} --backend ${backend}
      WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    if(label STREQUAL "samples")
      set_tests_properties(golden_${name}_${backend} PROPERTIES LABELS samples)
    endif()
  endforeach()
endforeach()

add_executable(test_app_cpu_gpu_skinning test_app_cpu_gpu_skinning.cpp)
target_link_libraries(test_app_cpu_gpu_skinning PRIVATE glskin_gltf glskin_anim glskin_skin glskin_gpu
                      glskin_context GTest::gtest_main)
target_compile_definitions(test_app_cpu_gpu_skinning PRIVATE GLSKIN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(test_app_cpu_gpu_skinning DISCOVERY_TIMEOUT 60)

# `glskin pose` against an independent evaluator in plain Python (pose_reference.py).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  set(POSE_REFERENCE ${CMAKE_CURRENT_SOURCE_DIR}/pose_reference.py)
  # Times before the first key, between keys, on a key and after the last key.
  add_test(NAME app_pose_matches_reference_tentacle_wave
    COMMAND ${Python3_EXECUTABLE} ${POSE_REFERENCE} ${GLSKIN_BIN} ${TENTACLE} 0 -0.5,0,0.123,0.5,1.01,1.999,3)
  add_test(NAME app_pose_matches_reference_tentacle_curl
    COMMAND ${Python3_EXECUTABLE} ${POSE_REFERENCE} ${GLSKIN_BIN} ${TENTACLE} 1 0,0.25,0.5,1,1.6,2,2.5)
  add_test(NAME app_pose_matches_reference_tentacle_rest
    COMMAND ${Python3_EXECUTABLE} ${POSE_REFERENCE} ${GLSKIN_BIN} ${TENTACLE} none 0)
  if(GLSKIN_HAVE_SAMPLES)
    foreach(sample SimpleSkin RiggedSimple RiggedFigure CesiumMan BoxAnimated AnimatedTriangle SimpleMorph)
      add_test(NAME app_pose_matches_reference_${sample}
        COMMAND ${Python3_EXECUTABLE} ${POSE_REFERENCE} ${GLSKIN_BIN} ${GLSKIN_SAMPLES_DIR}/${sample}/${sample}.gltf
                0 -1,0,0.1,0.25,0.5,0.77,1.0,1.3,2.2,6)
      set_tests_properties(app_pose_matches_reference_${sample} PROPERTIES LABELS samples)
    endforeach()
    foreach(animation RANGE 0 8)
      add_test(NAME app_pose_matches_reference_InterpolationTest_${animation}
        COMMAND ${Python3_EXECUTABLE} ${POSE_REFERENCE} ${GLSKIN_BIN}
                ${GLSKIN_SAMPLES_DIR}/InterpolationTest/InterpolationTest.gltf ${animation} 0,0.3,0.5,1.1,1.5,2.7,3.2)
      set_tests_properties(app_pose_matches_reference_InterpolationTest_${animation} PROPERTIES LABELS samples)
    endforeach()
  endif()
endif()

# IK and blending through the command line (the libraries have their own unit tests).
if(Python3_FOUND)
  set(POSE_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/pose_check.py)
  # Joint1..Joint4 of the tentacle is 2.4 long; the target is 2.03 from Joint1, so reachable: the tip
  # (node 7, Joint4) must land on it within 1e-4 of the chain length, whatever the clip does.
  foreach(solver two-bone ccd fabrik jacobian-dls jacobian-pinv)
    set(chain Joint1,Joint4)
    if(solver STREQUAL "two-bone")
      set(chain Joint2,Joint4)  # two bones exactly; target 1.3 from Joint2 (reach 1.6)
      set(target 0.6,2.6,0.4)
    else()
      set(target 1.0,2.5,0.5)
    endif()
    add_test(NAME app_ik_reaches_target_${solver}
      COMMAND ${Python3_EXECUTABLE} ${POSE_CHECK} tip ${GLSKIN_BIN} ${TENTACLE} 7 ${target} 2.4e-4
              --animation wave --times 0,0.4,1.3 --ik-chain ${chain} --ik-target ${target} --ik-solver ${solver})
  endforeach()
  add_test(NAME app_blend_one_zero_is_the_first_clip
    COMMAND ${Python3_EXECUTABLE} ${POSE_CHECK} same ${GLSKIN_BIN} ${TENTACLE}
            "--animation wave --times 0,0.3,1.1,1.9" "--blend wave:1,curl:0 --times 0,0.3,1.1,1.9" 0)
  add_test(NAME app_blend_clip_with_itself_is_the_clip
    COMMAND ${Python3_EXECUTABLE} ${POSE_CHECK} same ${GLSKIN_BIN} ${TENTACLE}
            "--animation curl --times 0.2,0.9,1.5" "--blend curl:0.3,curl:0.7 --times 0.2,0.9,1.5" 1e-5)
  add_test(NAME app_ik_weight_zero_changes_nothing
    COMMAND ${Python3_EXECUTABLE} ${POSE_CHECK} same ${GLSKIN_BIN} ${TENTACLE}
            "--animation wave --times 0.5" "--animation wave --times 0.5 --ik-chain Joint1,Joint4 --ik-target 1,2.5,0.5 --ik-weight 0" 0)
endif()
set(more_failure_cases
  "ik_unknown_joint|--ik-chain: |pose^${TENTACLE}^--ik-chain^Joint1,Elbow^--ik-target^1,2,3"
  "ik_target_without_chain|needs both --ik-chain and --ik-target|pose^${TENTACLE}^--ik-target^1,2,3"
  "ik_bad_solver|--ik-solver magic|pose^${TENTACLE}^--ik-chain^Joint1,Joint4^--ik-target^1,2,3^--ik-solver^magic"
  "ik_bad_weight|--ik-weight 2|render^${TENTACLE}^--ik-chain^Joint1,Joint4^--ik-target^1,2,3^--ik-weight^2"
  "blend_unknown_clip|walk|pose^${TENTACLE}^--blend^wave:1,walk:1"
  "blend_and_crossfade|--crossfade|pose^${TENTACLE}^--blend^wave:1,curl:1^--crossfade^wave,curl,0,1"
)
add_failure_cases(${more_failure_cases})

# A crowd of one (instanced, palettes in the crowd buffer) draws exactly the plain model; DQS of the rest pose
# (identity palettes) is LBS of it.
set(SAME_RENDER ${CMAKE_CURRENT_SOURCE_DIR}/same_render.sh)
set(fixed_view "${TENTACLE} --camera 2,2,6,0,1.5,0,40 --time 0.7 --size 160x160")
add_test(NAME app_crowd_of_one_is_the_model
  COMMAND ${SAME_RENDER} ${GLSKIN_BIN} ${CMAKE_CURRENT_BINARY_DIR}/same crowd1 "${fixed_view}" "" "--crowd 1")
add_test(NAME app_dqs_rest_pose_is_lbs
  COMMAND ${SAME_RENDER} ${GLSKIN_BIN} ${CMAKE_CURRENT_BINARY_DIR}/same dqs_rest "${fixed_view} --animation none"
          "--skinning lbs" "--skinning dqs")
if(Python3_FOUND)
  add_test(NAME app_pose_dqs_rest_pose_is_lbs
    COMMAND ${Python3_EXECUTABLE} ${POSE_CHECK} same ${GLSKIN_BIN} ${TENTACLE}
            "--animation none" "--animation none --skinning dqs" 1e-6)
endif()
list(APPEND more_bad "skinning_unknown|--skinning cpu|render^${TENTACLE}^--skinning^cpu"
                     "crowd_option_without_crowd|needs --crowd|render^${TENTACLE}^--crowd-spacing^2"
                     "crowd_bad_count|--crowd|render^${TENTACLE}^--crowd^many"
                     "crowd_bad_threads|--threads: expected a count|render^${TENTACLE}^--crowd^4^--threads^0")
add_failure_cases(${more_bad})

# --camera N: the file's cameras (tests/app/data/camera_quad.gltf, hand-made: a 1 x 0.5 quad at the origin,
# facing +Z). Where each camera must put the quad, by hand: "front" sits at z = 5 with tan(yfov / 2) = 0.2,
# so the plane z = 0 shows y in [-1, 1] over the image height and the quad covers the middle half of the
# width and a quarter of the height; the orthographic camera (ymag 1, at z = 50) shows the same box; clip
# "pan" moves "front" to x = 0.5 at t = 1 (the quad slides left by a quarter of the image); "wide" (aspect
# ratio 2) hangs under a node rolled 90 degrees about Z, so the quad stands upright, and with no --size the
# image is 1024 x 512.
if(Python3_FOUND)
  set(CAMERA_QUAD ${CMAKE_CURRENT_SOURCE_DIR}/data/camera_quad.gltf)
  set(PNG_BOX ${CMAKE_CURRENT_SOURCE_DIR}/png_box.py)
  set(camera_dir ${CMAKE_CURRENT_BINARY_DIR}/file_camera)
  file(MAKE_DIRECTORY ${camera_dir})
  foreach(case
      "front|256 256 64 192 96 160|--camera^0^--time^0^--size^256x256"
      "orthographic|256 256 64 192 96 160|--camera^1^--time^0^--size^256x256"
      "animated_halfway|256 256 32 160 96 160|--camera^0^--time^0.5^--size^256x256"
      "animated_end|256 256 0 128 96 160|--camera^0^--time^1^--size^256x256"
      "rolled_parent_and_aspect|1024 512 448 576 128 384|--camera^2^--time^0")
    string(REPLACE "|" ";" parts "${case}")
    list(GET parts 0 name)
    list(GET parts 1 box)
    list(GET parts 2 render_args)
    string(REPLACE " " ";" box "${box}")
    string(REPLACE "^" ";" render_args "${render_args}")
    add_test(NAME app_file_camera_${name}
      COMMAND ${Python3_EXECUTABLE} ${PNG_BOX} ${GLSKIN_BIN} ${camera_dir}/${name}.png ${box} --
              ${CAMERA_QUAD} --backend osmesa ${render_args})
  endforeach()
endif()
add_failure_cases(
  "camera_index_past_the_end|--camera 9: the file has 4 cameras (0..3)|render^${CMAKE_CURRENT_SOURCE_DIR}/data/camera_quad.gltf^--camera^9"
  "camera_on_no_node|--camera 3: no node of scene 0 uses camera 3|render^${CMAKE_CURRENT_SOURCE_DIR}/data/camera_quad.gltf^--camera^3"
  "camera_in_a_file_without_cameras|--camera 0: the file has no cameras|render^${TENTACLE}^--camera^0")
add_failure_cases("view_skinning_unknown|--skinning cpu|view^${TENTACLE}^--skinning^cpu")
add_failure_cases("view_camera_not_a_number|--camera front|view^${TENTACLE}^--camera^front")

# Tangents, vertex attributes and KHR_animation_pointer on the models of tools/make_pointer_models.py
# (tests/app/data/pointer_scene.gltf, tangent_skin.gltf; the committed files are what it writes).
set(POINTER_SCENE ${CMAKE_CURRENT_SOURCE_DIR}/data/pointer_scene.gltf)
set(TANGENT_SKIN ${CMAKE_CURRENT_SOURCE_DIR}/data/tangent_skin.gltf)
if(Python3_FOUND)
  set(pointer_models ${CMAKE_CURRENT_BINARY_DIR}/pointer_models)
  file(MAKE_DIRECTORY ${pointer_models})
  add_test(NAME app_pointer_models_are_generated
    COMMAND sh -c "'${Python3_EXECUTABLE}' '${CMAKE_SOURCE_DIR}/tools/make_pointer_models.py' '${pointer_models}' && for m in pointer_scene tangent_skin visibility_quads; do cmp \"${pointer_models}/$m.gltf\" \"${CMAKE_CURRENT_SOURCE_DIR}/data/$m.gltf\" || exit 1; done")
  # Every pointer value (materials, texture transforms, lights, cameras), the visibility and the node
  # channels made from pointers, before, between, on and after keys.
  add_test(NAME app_pose_matches_reference_pointer_scene
    COMMAND ${Python3_EXECUTABLE} ${POSE_REFERENCE} ${GLSKIN_BIN} ${POINTER_SCENE} 0 -1,0,0.25,0.5,1,1.3,1.5,2,2.5)
  # render draws the animated values: an unlit quad's baseColorFactor and a light's intensity.
  add_test(NAME app_render_applies_animated_material_and_light
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/animated_material_check.py ${GLSKIN_BIN}
            ${CMAKE_CURRENT_BINARY_DIR}/animated_material)
  # Skinned tangents: a rotating bone, a mirrored joint (w flips), a 3:1 blend, 8 influences, TANGENT morphs.
  add_test(NAME app_pose_matches_reference_tangent_skin
    COMMAND ${Python3_EXECUTABLE} ${POSE_REFERENCE} ${GLSKIN_BIN} ${TANGENT_SKIN} 0 -1,0,0.25,0.5,0.8,1,2 --tangents)
  add_test(NAME app_pose_matches_reference_tangent_skin_rest
    COMMAND ${Python3_EXECUTABLE} ${POSE_REFERENCE} ${GLSKIN_BIN} ${TANGENT_SKIN} none 0 --tangents)
  if(GLSKIN_HAVE_SAMPLES)  # TANGENT with TANGENT morph targets; TANGENT on static meshes
    add_test(NAME app_pose_matches_reference_AnimatedMorphCube_tangents
      COMMAND ${Python3_EXECUTABLE} ${POSE_REFERENCE} ${GLSKIN_BIN}
              ${GLSKIN_SAMPLES_DIR}/AnimatedMorphCube/AnimatedMorphCube.gltf 0 -1,0,0.1,0.5,1.0,1.3,2.2,6 --tangents)
    add_test(NAME app_pose_matches_reference_VertexColorTest_tangents
      COMMAND ${Python3_EXECUTABLE} ${POSE_REFERENCE} ${GLSKIN_BIN}
              ${GLSKIN_SAMPLES_DIR}/VertexColorTest/VertexColorTest.gltf none 0 --tangents)
    set_tests_properties(app_pose_matches_reference_AnimatedMorphCube_tangents
                         app_pose_matches_reference_VertexColorTest_tangents PROPERTIES LABELS samples)
  endif()
  # render skips hidden nodes and applies camera pointers: visibility_quads.gltf's unit quads sit at x = -1.5,
  # 0, +1.5. At t = 0 all are drawn and tan(yfov / 2) = 0.6 at distance 5: the image spans [-3, 3], so the
  # quads' [-2, 2] x [-0.5, 0.5] cover columns 256 (x + 3) / 6 = 42.7..213.3, rows 106.7..149.3. From t = 1
  # the middle quad and its child are hidden and tan(yfov / 2) = 0.3: the image spans [-1.5, 1.5] and only
  # the left quad's [-2, -1] x [-0.5, 0.5] shows, columns 0..42.7, rows 85.3..170.7.
  set(VISIBILITY_QUADS ${CMAKE_CURRENT_SOURCE_DIR}/data/visibility_quads.gltf)
  foreach(case "all_drawn|43 213 107 149|0" "middle_hidden_camera_zoomed|0 43 86 171|1.5")
    string(REPLACE "|" ";" parts "${case}")
    list(GET parts 0 name)
    list(GET parts 1 box)
    list(GET parts 2 time)
    string(REPLACE " " ";" box "${box}")
    add_test(NAME app_render_pointers_${name}
      COMMAND ${Python3_EXECUTABLE} ${PNG_BOX} ${GLSKIN_BIN} ${pointer_models}/${name}.png 256 256 ${box} --
              ${VISIBILITY_QUADS} --backend osmesa --camera 0 --time ${time} --size 256x256 --overwrite)
  endforeach()
endif()
add_test(NAME app_info_lists_new_attributes COMMAND ${GLSKIN_BIN} info ${POINTER_SCENE})
set_tests_properties(app_info_lists_new_attributes PROPERTIES PASS_REGULAR_EXPRESSION
  "POSITION NORMAL TANGENT\\(generated\\) TEXCOORD_0 TEXCOORD_1 COLOR_0, material 0.*pointer /nodes/1/extensions/KHR_node_visibility/visible")
if(NODE_EXECUTABLE)
  foreach(model pointer_scene tangent_skin visibility_quads)
    add_test(NAME app_${model}_passes_gltf_validator
      COMMAND ${CMAKE_COMMAND} -E env NODE_PATH=${CMAKE_SOURCE_DIR}/.cache/gltf-validator/node_modules
              ${NODE_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/validate_gltf.js ${CMAKE_CURRENT_SOURCE_DIR}/data/${model}.gltf)
  endforeach()
endif()

# The pipelined frame loop (PBO read-back ring, PNG writer thread) writes the synchronous loop's files byte for
# byte; the user cache of program binaries and mipmaps changes no byte, cold, warm or damaged (issue 14).
if(Python3_FOUND)
  add_test(NAME app_render_pipeline_matches_synchronous
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/pipeline_check.py ${GLSKIN_BIN} ${TENTACLE}
            ${CMAKE_SOURCE_DIR}/assets/pbr/textured.gltf ${CMAKE_CURRENT_BINARY_DIR}/pipeline)
endif()
# A crowd evaluated on 1 or 3 threads draws the same picture (each instance's palettes are its own).
add_test(NAME app_crowd_threads_agree
  COMMAND ${SAME_RENDER} ${GLSKIN_BIN} ${CMAKE_CURRENT_BINARY_DIR}/same crowd_threads
          "${TENTACLE} --time 0.7 --size 160x160 --crowd 10" "--threads 1" "--threads 3")

# Outputs are whole or absent (issue 18): SIGINT / SIGTERM stop a render after the current frame, leaving
# only complete PNGs (each decoded and CRC-checked) and no temporaries; a second SIGINT exits at once.
if(Python3_FOUND)
  foreach(sig INT TERM INTx2)
    add_test(NAME app_render_interrupted_by_${sig}
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_check.py ${GLSKIN_BIN} ${TENTACLE}
              ${CMAKE_CURRENT_BINARY_DIR}/interrupted_${sig} ${sig})
    set_tests_properties(app_render_interrupted_by_${sig} PROPERTIES TIMEOUT 120)
  endforeach()
endif()

# --shard K/N (and GLSKIN_SHARD/GLSKIN_SHARDS): N local processes together write exactly the frames of one
# run, byte for byte; 3 shards of 10 frames (unequal shares), and 4 of a crossfade with IK (poses that
# depend on the time only, never on the frames drawn before).
add_test(NAME app_render_shards_union_is_the_whole_run
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/shard_union.sh ${GLSKIN_BIN} ${CMAKE_CURRENT_BINARY_DIR}/shards_clip 3
          ${TENTACLE} --frames 10 --size 64x64 --backend osmesa)
add_test(NAME app_render_shards_union_blend_ik
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/shard_union.sh ${GLSKIN_BIN} ${CMAKE_CURRENT_BINARY_DIR}/shards_blend 4
          ${TENTACLE} --frames 9 --size 64x64 --crossfade wave,curl,0.1,0.2 --ik-chain Joint1,Joint4
          --ik-target 1,2.5,0.5)
add_failure_cases(
  "shard_past_the_end|--shard 3/3: expected K/N with 0 <= K < N|render^${TENTACLE}^--shard^3/3"
  "shard_not_a_fraction|--shard half|render^${TENTACLE}^--shard^half")
add_test(NAME app_rejects_shard_environment_half_set
  COMMAND ${CMAKE_COMMAND} -E env GLSKIN_SHARD=1 ${EXPECT_FAILURE} 2 "GLSKIN_SHARD and GLSKIN_SHARDS must be set together"
          ${GLSKIN_BIN} render ${TENTACLE})
add_test(NAME app_rejects_shard_environment_out_of_range
  COMMAND ${CMAKE_COMMAND} -E env GLSKIN_SHARD=4 GLSKIN_SHARDS=4 ${EXPECT_FAILURE} 2 "GLSKIN_SHARD=4 GLSKIN_SHARDS=4"
          ${GLSKIN_BIN} render ${TENTACLE})

# glskin batch: 54 jobs over three models, interrupted twice (SIGINT, then SIGTERM while resuming) and
# resumed with --skip-existing: whole outputs only, byte-identical to one uninterrupted run; three
# --shard K/3 batches write the same files.
if(Python3_FOUND)
  add_test(NAME app_batch_interrupted_resumed_and_sharded
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/batch_resume_check.py ${GLSKIN_BIN} ${CMAKE_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/batch_resume)
  set_tests_properties(app_batch_interrupted_resumed_and_sharded PROPERTIES TIMEOUT 300)
  add_test(NAME app_batch_pose_jobs_share_their_model
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/batch_pose_check.py ${GLSKIN_BIN} ${TENTACLE}
            ${CMAKE_SOURCE_DIR}/assets/humanoid.gltf ${CMAKE_CURRENT_BINARY_DIR}/batch_pose)
  add_test(NAME app_batch_failed_job_is_reported
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/batch_failure_check.py ${GLSKIN_BIN} ${TENTACLE}
            ${CMAKE_CURRENT_BINARY_DIR}/batch_failure)
endif()
set(BATCH_BAD ${CMAKE_CURRENT_BINARY_DIR}/bad_batches)
file(MAKE_DIRECTORY ${BATCH_BAD})
file(WRITE ${BATCH_BAD}/not_json.jsonl "{\"model\": \"${TENTACLE}\", \"output\": \"x_%d.png\"}\n{\"model\": oops}\n")
file(WRITE ${BATCH_BAD}/unknown_option.jsonl "{\"model\": \"${TENTACLE}\", \"output\": \"x_%d.png\", \"frame\": 3}\n")
file(WRITE ${BATCH_BAD}/bad_value.jsonl "{\"model\": \"${TENTACLE}\", \"output\": \"x_%d.png\", \"size\": \"big\"}\n")
file(WRITE ${BATCH_BAD}/no_model.jsonl "{\"output\": \"x_%d.png\"}\n")
file(WRITE ${BATCH_BAD}/no_output.jsonl "{\"model\": \"${TENTACLE}\"}\n")
file(WRITE ${BATCH_BAD}/nested.jsonl "{\"model\": \"${TENTACLE}\", \"output\": \"x_%d.png\", \"size\": [[[1]]]}\n")
file(WRITE ${BATCH_BAD}/object_value.jsonl "{\"model\": \"${TENTACLE}\", \"output\": \"x_%d.png\", \"size\": {\"w\": 1}}\n")
file(WRITE ${BATCH_BAD}/empty.jsonl "\n\n")
add_failure_cases(
  "batch_not_json|not_json.jsonl:2: not valid JSON|batch^${BATCH_BAD}/not_json.jsonl"
  "batch_unknown_option|unknown_option.jsonl:1: unknown option '--frame'|batch^${BATCH_BAD}/unknown_option.jsonl"
  "batch_bad_value|bad_value.jsonl:1: --size big|batch^${BATCH_BAD}/bad_value.jsonl"
  "batch_no_model|no_model.jsonl:1: \"model\"|batch^${BATCH_BAD}/no_model.jsonl"
  "batch_no_output|no_output.jsonl:1: a render job needs \"output\"|batch^${BATCH_BAD}/no_output.jsonl"
  "batch_nested|nested.jsonl:1: nested too deeply|batch^${BATCH_BAD}/nested.jsonl"
  "batch_object_value|object_value.jsonl:1: \"size\": expected a string|batch^${BATCH_BAD}/object_value.jsonl"
  "batch_empty|no jobs in the file|batch^${BATCH_BAD}/empty.jsonl"
  "batch_missing_file|no_such.jsonl: cannot read|batch^${BATCH_BAD}/no_such.jsonl"
  "batch_bad_jobs_count|--jobs 0|batch^${BATCH_BAD}/empty.jsonl^--jobs^0"
  "batch_skip_and_overwrite|either --skip-existing or --overwrite|batch^${BATCH_BAD}/empty.jsonl^--skip-existing^--overwrite")

# --video: bad values exit 2 with one line before anything is rendered.
add_failure_cases(
  "video_unknown_extension|the extension picks the format|render^${TENTACLE}^--video^${BAD_DIR}/clip.avi"
  "video_crf_on_gif|GIF has no quality setting|render^${TENTACLE}^--video^${BAD_DIR}/clip.gif^--crf^20"
  "video_crf_out_of_range|--crf 60: expected 0 to 51|render^${TENTACLE}^--video^${BAD_DIR}/clip.mp4^--crf^60"
  "video_crf_without_video|--crf needs --video|render^${TENTACLE}^--crf^20"
  "video_odd_size|needs an even width and height, not 65x64|render^${TENTACLE}^--video^${BAD_DIR}/clip.mp4^--size^65x64"
  "video_sharded|--video needs every frame|render^${TENTACLE}^--video^${BAD_DIR}/clip.mp4^--shard^0/2")

# --orbit: each turntable frame is exactly the render of a camera turned by hand.
add_test(NAME app_render_orbit_matches_hand_placed_cameras
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/orbit_check.sh ${GLSKIN_BIN} ${TENTACLE} ${CMAKE_CURRENT_BINARY_DIR}/orbit)
add_failure_cases(
  "orbit_bad|--orbit round|render^${TENTACLE}^--orbit^round"
  "orbit_elevation_too_steep|elevation from -89 to 89|render^${TENTACLE}^--orbit^360,90"
  "orbit_with_file_camera|not the file's camera 0|render^${CMAKE_CURRENT_SOURCE_DIR}/data/camera_quad.gltf^--camera^0^--orbit^360")

file(WRITE ${BAD_DIR}/still.gltf "{\"asset\":{\"version\":\"2.0\"},\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{}]}")
# --clips all: every clip as if rendered alone, and the overview's rows built from their frames.
if(Python3_FOUND)
  add_test(NAME app_render_clips_all_sheets_and_overview
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/clips_check.py ${GLSKIN_BIN} ${TENTACLE}
            ${CMAKE_CURRENT_BINARY_DIR}/clips wave curl)
endif()
add_failure_cases(
  "clips_not_all|--clips some: expected all|render^${TENTACLE}^--clips^some"
  "clips_with_animation|leave out --animation|render^${TENTACLE}^--clips^all^--animation^wave"
  "clips_in_a_file_without_animations|the file has no animations|render^${BAD_DIR}/still.gltf^--clips^all^--output^${BAD_DIR}/still_%d.png")

# --annotations: every joint's world position, pixel, depth and flag, K/R/t and the bounding box against an
# independent projection of `glskin pose`'s output through hand-placed cameras.
if(Python3_FOUND)
  add_test(NAME app_render_annotations_match_independent_projection
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/annotations_check.py ${GLSKIN_BIN} ${TENTACLE}
            ${CMAKE_CURRENT_BINARY_DIR}/annotations)
  # The "occluded" flag against a ray cast through the skinned triangles (tentacle from above and the side).
  add_test(NAME app_render_annotations_occlusion_matches_ray_cast
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/occlusion_check.py ${GLSKIN_BIN} ${TENTACLE}
            ${CMAKE_CURRENT_BINARY_DIR}/occlusion)
endif()
add_failure_cases(
  "annotations_with_crowd|--annotations describes one character|render^${TENTACLE}^--crowd^2^--annotations^${BAD_DIR}/a.json"
  "annotations_with_clips|write annotations per clip|render^${TENTACLE}^--clips^all^--annotations^${BAD_DIR}/a.json")

# --id-mask: primitive ids of two quads written by the test, against their projected rectangles and the
# colour frame's coverage; the id table; a batch job writes the same bytes.
if(Python3_FOUND)
  add_test(NAME app_render_id_mask_matches_projected_quads
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mask_check.py ${GLSKIN_BIN}
            ${CMAKE_CURRENT_BINARY_DIR}/id_mask)
endif()
add_failure_cases(
  "id_mask_with_crowd|--id-mask draws one character's primitives: not with --crowd|render^${TENTACLE}^--crowd^2^--id-mask^${BAD_DIR}/m_%d.png"
  "id_mask_with_clips|write id masks per clip|render^${TENTACLE}^--clips^all^--id-mask^${BAD_DIR}/m_%d.png"
  "id_mask_without_number|--id-mask ${BAD_DIR}/m.png: rendering 3 frames needs a frame number|render^${TENTACLE}^--frames^3^--id-mask^${BAD_DIR}/m.png^--output^${BAD_DIR}/c_%d.png"
  "id_mask_bad_pattern|--id-mask ${BAD_DIR}/m_%s.png: |render^${TENTACLE}^--id-mask^${BAD_DIR}/m_%s.png")

# --depth: 16-bit millimetre depth of a quad at a known distance, perspective and orthographic.
if(Python3_FOUND)
  add_test(NAME app_render_depth_is_metric
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/depth_check.py ${GLSKIN_BIN}
            ${CMAKE_CURRENT_SOURCE_DIR}/data/camera_quad.gltf ${CMAKE_CURRENT_BINARY_DIR}/depth)
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/humanoid.cmake)

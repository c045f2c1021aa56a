# Compressed glTF (issue 13): files made at test time by the real encoders (scripts/install-deps puts
# gltfpack and glTF-Transform with Draco into .cache/encoders), checked against the uncompressed file
# and against glTF-Transform's own decoding. Label `compressed`; the ones reading the sample models
# (GLSKIN_SAMPLES_DIR) also `samples`. Each runs in a few seconds (an encoder's Node.js start is most of it).
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_FOUND OR NOT EXISTS ${CMAKE_SOURCE_DIR}/.cache/encoders/node_modules/.bin/gltfpack)
  message(STATUS "compressed-glTF tests skipped: run scripts/install-deps for the encoders")
  return()
endif()
set(GLSKIN_BIN $<TARGET_FILE:glskin>)
set(HERE ${CMAKE_CURRENT_SOURCE_DIR})
set(OUT ${CMAKE_CURRENT_BINARY_DIR}/variants)
set(TENTACLE ${CMAKE_SOURCE_DIR}/assets/tentacle.gltf)
set(DRACO_BITS --position-bits 14 --weight-bits 12)
set(GLTFPACK_BITS --position-bits 14 --weight-bits 8 --rotation-bits 12 --translation-bits 16)

# NAME KIND MODEL LABEL BOUND... → test compressed_NAME (check_variant.sh)
function(add_variant_test name kind model label)
  add_test(NAME compressed_${name}
    COMMAND ${HERE}/check_variant.sh ${GLSKIN_BIN} ${OUT} ${kind} ${model} 0 0,0.5,1.3 0.5 ${label} -- ${ARGN})
  set_tests_properties(compressed_${name} PROPERTIES LABELS compressed)
endfunction()

add_variant_test(tentacle_draco draco ${TENTACLE} KHR_draco_mesh_compression ${DRACO_BITS})
add_variant_test(tentacle_meshopt meshopt ${TENTACLE} EXT_meshopt_compression exact-only)
add_variant_test(tentacle_meshopt_quant meshopt-quant ${TENTACLE} EXT_meshopt_compression ${GLTFPACK_BITS})
set_tests_properties(compressed_tentacle_draco PROPERTIES FIXTURES_SETUP tentacle_draco)
set_tests_properties(compressed_tentacle_meshopt_quant PROPERTIES FIXTURES_SETUP tentacle_meshopt)

add_test(NAME compressed_rejects_bad_streams
  COMMAND ${Python3_EXECUTABLE} ${HERE}/bad_streams_test.py ${GLSKIN_BIN} ${CMAKE_CURRENT_BINARY_DIR}/bad
          ${OUT}/tentacle_draco.glb ${OUT}/tentacle_meshopt-quant.glb)
set_tests_properties(compressed_rejects_bad_streams PROPERTIES LABELS compressed
  FIXTURES_REQUIRED "tentacle_draco;tentacle_meshopt")

add_test(NAME compressed_webp
  COMMAND ${Python3_EXECUTABLE} ${HERE}/webp_test.py ${GLSKIN_BIN} ${CMAKE_CURRENT_BINARY_DIR}/webp)
set_tests_properties(compressed_webp PROPERTIES LABELS compressed)

if(GLSKIN_HAVE_SAMPLES)
  set(S ${GLSKIN_SAMPLES_DIR})
  foreach(model CesiumMan RiggedFigure AnimatedMorphCube)
    add_variant_test(${model}_draco draco ${S}/${model}/${model}.gltf KHR_draco_mesh_compression ${DRACO_BITS})
    add_variant_test(${model}_meshopt_quant meshopt-quant ${S}/${model}/${model}.gltf EXT_meshopt_compression
                     ${GLTFPACK_BITS})
    set_tests_properties(compressed_${model}_draco compressed_${model}_meshopt_quant PROPERTIES
                         LABELS "compressed;samples")
  endforeach()
  add_variant_test(CesiumMan_meshopt meshopt ${S}/CesiumMan/CesiumMan.gltf EXT_meshopt_compression exact-only)
  set_tests_properties(compressed_CesiumMan_meshopt PROPERTIES LABELS "compressed;samples")

  # The compressed samples as shipped, against their uncompressed originals where they have one.
  set(shipped
    "BoxDraco|BoxDraco/Box_Draco.glb|KHR_draco_mesh_compression|BoxDraco/Box.glb"
    "CesiumManDraco|CesiumManDraco/CesiumMan.gltf|KHR_draco_mesh_compression|CesiumMan/CesiumMan.gltf"
    "PirateMeshopt|PirateMeshopt/pirate.glb|EXT_meshopt_compression|"
    "BoxTexturedMeshopt|BoxTexturedMeshopt/BoxTextured_meshopt.glb|EXT_meshopt_compression|")
  foreach(entry IN LISTS shipped)
    string(REPLACE "|" ";" parts "${entry}")
    list(GET parts 0 name)
    list(GET parts 1 file)
    list(GET parts 2 label)
    list(LENGTH parts n)
    set(plain "")
    if(n GREATER 3)
      list(GET parts 3 p)
      if(p)
        set(plain ${S}/${p})
      endif()
    endif()
    add_test(NAME compressed_sample_${name}
      COMMAND ${HERE}/check_sample.sh ${GLSKIN_BIN} ${CMAKE_CURRENT_BINARY_DIR}/shipped ${S}/${file} ${label} ${plain})
    set_tests_properties(compressed_sample_${name} PROPERTIES LABELS "compressed;samples")
  endforeach()
endif()

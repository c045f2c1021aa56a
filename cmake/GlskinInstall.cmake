# Installing glskin as a library: `cmake --install build --prefix P` puts the glskin command in P/bin, the
# static libraries in P/lib, the public headers in P/include/glskin, the exported targets glskin::<name>
# (and glskin::glskin for all of them) with a package config in P/lib/cmake/glskin, and glskin.pc for
# pkg-config. Each library calls glskin_install_library() once, next to its add_library, so adding a
# library is one line in its own CMakeLists.txt.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(GLSKIN_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/glskin)
set(GLSKIN_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/glskin)

# glskin_install_library(TARGET EXPORT_NAME [HEADERS h...]): installs TARGET as glskin::EXPORT_NAME
# and the listed headers (paths relative to src/, the deliberate public API: every header a user
# includes, and the ones those include; internal headers stay out).
function(glskin_install_library target export_name)
  cmake_parse_arguments(ARG "" "" "HEADERS" ${ARGN})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
  install(TARGETS ${target} EXPORT glskinTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  foreach(header IN LISTS ARG_HEADERS)
    get_filename_component(dir ${header} DIRECTORY)
    install(FILES ${PROJECT_SOURCE_DIR}/src/${header} DESTINATION ${GLSKIN_INSTALL_INCLUDEDIR}/${dir})
  endforeach()
  set_property(GLOBAL APPEND PROPERTY GLSKIN_INSTALLED_LIBRARIES ${target})
  if(NOT TARGET glskin::${export_name})
    add_library(glskin::${export_name} ALIAS ${target})
  endif()
endfunction()

# Called once at the end of the top-level CMakeLists.txt: glskin::glskin, the export set, the
# package config and version files, pkg-config, and CPack's .deb.
function(glskin_install_package)
  get_property(libraries GLOBAL PROPERTY GLSKIN_INSTALLED_LIBRARIES)
  add_library(glskin_all INTERFACE)
  target_link_libraries(glskin_all INTERFACE ${libraries})
  set_target_properties(glskin_all PROPERTIES EXPORT_NAME glskin)
  install(TARGETS glskin_all EXPORT glskinTargets)
  add_library(glskin::glskin ALIAS glskin_all)

  install(EXPORT glskinTargets NAMESPACE glskin:: DESTINATION ${GLSKIN_INSTALL_CMAKEDIR})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/glskinConfig.cmake.in
                                ${PROJECT_BINARY_DIR}/glskinConfig.cmake INSTALL_DESTINATION ${GLSKIN_INSTALL_CMAKEDIR})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/glskinConfigVersion.cmake
                                   COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/glskinConfig.cmake ${PROJECT_BINARY_DIR}/glskinConfigVersion.cmake
          DESTINATION ${GLSKIN_INSTALL_CMAKEDIR})

  # pkg-config: static libraries, so the linker needs them users-first, dependencies after.
  set(GLSKIN_PC_LIBS "")
  foreach(lib glskin_gpu glskin_context glskin_image glskin_skin glskin_anim_blend glskin_anim_ik
              glskin_anim_path glskin_anim glskin_gltf glskin_scene glskin_math)
    if(lib IN_LIST libraries)
      string(APPEND GLSKIN_PC_LIBS " -l${lib}")
    endif()
  endforeach()
  configure_file(${PROJECT_SOURCE_DIR}/cmake/glskin.pc.in ${PROJECT_BINARY_DIR}/glskin.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/glskin.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

  # CPack: `cpack -G DEB` in the build folder makes glskin_<version>_<arch>.deb of the same install.
  set(CPACK_PACKAGE_NAME glskin)
  set(CPACK_PACKAGE_VENDOR "glskin")
  set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "glTF 2.0 skeletal animation: evaluator, CPU and GPU skinning, headless rendering")
  set(CPACK_PACKAGE_CONTACT "glskin maintainers <glskin@example.org>")
  set(CPACK_GENERATOR DEB)
  set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # the glskin command's shared libraries
  # The headers and static libraries need the -dev packages of what they link and include, and
  # glskinConfig.cmake / glskin.pc look them up (pkg-config too): tests/install/check_deb.py derives this
  # list from the package's own files and fails when one is missing. The Python module imports NumPy.
  set(CPACK_DEBIAN_PACKAGE_DEPENDS
      "libglm-dev, libtinygltf-dev, nlohmann-json3-dev, zlib1g-dev, libstb-dev, libegl-dev, libosmesa6-dev, libdraco-dev, libmeshoptimizer-dev, libwebp-dev, pkgconf | pkg-config, python3-numpy")
  include(CPack)  # inside the function: CPackConfig.cmake is written from this scope's variables
endfunction()

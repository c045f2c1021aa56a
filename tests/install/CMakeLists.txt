# The installed package: cmake --install into a temporary prefix, then examples/consumer built against it
# with find_package(glskin) and with pkg-config, its output checked against the installed glskin pose.
# A sanitizer build's static libraries and module carry ASan/UBSan references that a program (or
# Python) built without the sanitizers cannot link or load: the normal build runs these.
if(GLSKIN_SANITIZE)
  return()
endif()
add_test(NAME install_consumer_builds_and_runs
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_install.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(install_consumer_builds_and_runs PROPERTIES TIMEOUT 300)

# The .deb CPack makes (cpack -G DEB into a folder of the build): its files and its declared Depends,
# against what those files need (check_deb.py). About 15 s on 2 busy cores; label `package`.
find_package(Python3 COMPONENTS Interpreter)
find_program(DPKG_DEB dpkg-deb)
if(Python3_FOUND AND DPKG_DEB)
  add_test(NAME install_deb_contents_and_depends
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_deb.py ${CMAKE_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/deb ${PROJECT_VERSION})
  set_tests_properties(install_deb_contents_and_depends PROPERTIES TIMEOUT 300 LABELS package)
endif()

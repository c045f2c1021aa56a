# The `glskin` Python module (pybind11 + NumPy, Debian's python3-dev, pybind11-dev and python3-numpy for
# Debian's /usr/bin/python3). Built into build/python/ (import it with PYTHONPATH=build/python) and
# installed into the prefix's site-packages. Skipped, with a message, where those are missing.
set(GLSKIN_PYTHON "/usr/bin/python3" CACHE FILEPATH "The Python interpreter the glskin module is built for")
if(NOT EXISTS "${GLSKIN_PYTHON}")
  message(STATUS "glskin Python module: skipped (no ${GLSKIN_PYTHON}; set GLSKIN_PYTHON)")
  return()
endif()
set(Python_EXECUTABLE "${GLSKIN_PYTHON}")
find_package(Python 3.8 COMPONENTS Interpreter Development.Module NumPy)
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "glskin Python module: skipped (needs python3-dev, python3-numpy and pybind11-dev for "
                 "${GLSKIN_PYTHON}; scripts/install-deps installs them)")
  return()
endif()

# The CLI's option parser, pose source, camera choice and frame annotations are compiled in, so
# blend/crossfade/IK, --camera and annotations mean exactly what `glskin pose` and `glskin render` mean.
# NO_EXTRAS: no LTO (minutes of serial link-time compilation on a small machine) and no strip.
pybind11_add_module(glskin_python NO_EXTRAS glskin_module.cpp render.cpp ${PROJECT_SOURCE_DIR}/src/app/pose_source.cpp
                    ${PROJECT_SOURCE_DIR}/src/app/cli.cpp ${PROJECT_SOURCE_DIR}/src/app/camera_option.cpp
                    ${PROJECT_SOURCE_DIR}/src/app/environment_option.cpp
                    ${PROJECT_SOURCE_DIR}/src/app/frame_annotation.cpp)
target_link_libraries(glskin_python PRIVATE glskin_gltf glskin_anim glskin_anim_blend glskin_anim_ik glskin_skin glskin_gpu
                      glskin_context glskin_image)
set_target_properties(glskin_python PROPERTIES OUTPUT_NAME glskin LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
set(GLSKIN_PYTHON_MODULE_DIR ${PROJECT_BINARY_DIR}/python PARENT_SCOPE)
set(GLSKIN_PYTHON_FOUND ON PARENT_SCOPE)

# Where the module goes under the prefix. Debian's python3 (the interpreter scripts/install-deps provides)
# searches PREFIX/lib/python3/dist-packages for /usr and /usr/local, not lib/python3.X/site-packages, so a
# .deb or a `cmake --install --prefix /usr/local` must use its layout; any other Python gets its own
# posix_prefix layout. -DGLSKIN_PYTHON_INSTALL_DIR=... overrides both.
execute_process(COMMAND "${GLSKIN_PYTHON}" -c
                  "import sysconfig; print('lib/python3/dist-packages' if 'deb_system' in sysconfig.get_scheme_names() else sysconfig.get_path('platlib', 'posix_prefix', vars={'platbase': '', 'base': ''}).lstrip('/'))"
                OUTPUT_VARIABLE GLSKIN_PYTHON_SITE_DEFAULT OUTPUT_STRIP_TRAILING_WHITESPACE)
set(GLSKIN_PYTHON_INSTALL_DIR "${GLSKIN_PYTHON_SITE_DEFAULT}" CACHE STRING
    "where `cmake --install` puts the Python module, relative to the prefix")
set(GLSKIN_PYTHON_SITE "${GLSKIN_PYTHON_INSTALL_DIR}")
install(TARGETS glskin_python LIBRARY DESTINATION ${GLSKIN_PYTHON_SITE})

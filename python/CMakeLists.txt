# The Python module vtp_geodesic (target vtp_geodesic_python), built with
# pybind11 from Debian (pybind11-dev) into build/python/, so that
#   PYTHONPATH=build/python /usr/bin/python3 -c "import vtp_geodesic"
# works, and installed into <prefix>/${SMVG_PYTHON_INSTALL_DIR}.  Without
# pybind11 or a Python with its headers, it is skipped with a message.

# Debian's interpreter, which has NumPy and pytest (python3-numpy,
# python3-pytest), rather than the first python3 on PATH (a pyenv shim, say).
# Give -DPython3_EXECUTABLE=... for another one.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(NOT Python3_FOUND)
  message(STATUS "SMVG_BUILD_PYTHON: no Python 3 with its headers (Debian: python3-dev): the Python module is skipped")
  return()
endif()
# Found after Python3, pybind11 uses it (its FindPython mode).
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "SMVG_BUILD_PYTHON: pybind11 not found (Debian: pybind11-dev): the Python module is skipped")
  return()
endif()
message(STATUS "SMVG_BUILD_PYTHON: module vtp_geodesic for ${Python3_EXECUTABLE} (Python ${Python3_VERSION}), pybind11 ${pybind11_VERSION}")

# One translation unit: link-time optimization would only double the link time.
pybind11_add_module(vtp_geodesic_python MODULE NO_EXTRAS vtp_geodesic.cpp)
set_target_properties(vtp_geodesic_python PROPERTIES
  OUTPUT_NAME vtp_geodesic
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(vtp_geodesic_python PRIVATE CGAL::Surface_mesh_vtp_geodesic)
smvg_use_tbb(vtp_geodesic_python)   # Solver.distance_matrix() on every core

# A site-packages directory under the prefix, as a virtual environment or
# `pip install --prefix` lays it out: PYTHONPATH=<prefix>/lib/python3.X/site-packages.
set(SMVG_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages" CACHE STRING
    "Where cmake --install puts the Python module, relative to the prefix")
install(TARGETS vtp_geodesic_python LIBRARY DESTINATION ${SMVG_PYTHON_INSTALL_DIR})

# pytest, run by ctest (label unit) with the module of this build.
if(SMVG_BUILD_TESTS)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy, pytest"
                  RESULT_VARIABLE smvg_python_test_modules OUTPUT_QUIET ERROR_QUIET)
  if(NOT smvg_python_test_modules EQUAL 0)
    message(STATUS "SMVG_BUILD_PYTHON: ${Python3_EXECUTABLE} lacks numpy or pytest (Debian: python3-numpy, "
                   "python3-pytest): the Python tests are not registered")
  else()
    set(environment
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
      "PYTHONDONTWRITEBYTECODE=1"
      "SMVG_CGAL_MESHES_DIR=${SMVG_CGAL_MESHES_DIR}"
      "SMVG_README=${PROJECT_SOURCE_DIR}/README.md")
    if(TARGET vtp_geodesic_distances)
      list(APPEND environment "SMVG_CLI_TOOL=$<TARGET_FILE:vtp_geodesic_distances>")
    endif()
    add_test(NAME python_vtp_geodesic
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(python_vtp_geodesic PROPERTIES LABELS unit ENVIRONMENT "${environment}" TIMEOUT 300)
  endif()
endif()

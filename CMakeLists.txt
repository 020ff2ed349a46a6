cmake_minimum_required(VERSION 3.14)
project(Surface_mesh_vtp_geodesic VERSION 0.1 LANGUAGES CXX)

# Top level, or included by a parent project with add_subdirectory()?  Only a
# top-level build chooses the build type, the output directory and the
# compiler launcher, and builds the tests, examples and benchmark by default.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  set(SMVG_TOP_LEVEL ON)
else()
  set(SMVG_TOP_LEVEL OFF)
endif()

option(SMVG_BUILD_TESTS "Build the tests (needs GoogleTest and Eigen)" ${SMVG_TOP_LEVEL})
option(SMVG_BUILD_EXAMPLES "Build the examples and the command-line tool" ${SMVG_TOP_LEVEL})
option(SMVG_BUILD_BENCHMARK "Build the benchmark (needs Eigen, for Heat_method_3)" ${SMVG_TOP_LEVEL})
option(SMVG_BUILD_PYTHON "Build the Python module vtp_geodesic (needs pybind11: skipped with a message without it)" ${SMVG_TOP_LEVEL})
# Off (scripts/ci/sanitizers.sh): the tool runs the rule sets vtp and
# approximation with the default merger and wavefront only, and refuses the
# others; it compiles in a quarter of the time (ASan: 103 s for 384 s).
option(SMVG_TOOL_VARIANTS "Build the command-line tool with every rule set, merger and wavefront" ON)

if(SMVG_TOP_LEVEL)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  # The programs go to build/bin/ (the README's commands run them there).
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  find_program(CCACHE_PROGRAM ccache)
  if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  endif()
endif()
# For this directory's own targets; consumers get C++17 from the target.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(CGAL REQUIRED)

# TBB runs Surface_mesh_vtp_geodesic::distance_matrix() on every core: CGAL's
# CGAL::TBB_support defines CGAL_LINKED_WITH_TBB.  Without it the fields of a
# batch run one after the other.  The package itself does not require it: a
# consumer links CGAL::TBB_support to get the parallel batch.
option(SMVG_WITH_TBB "Link the tool, tests, benchmark and Python module with TBB if it is found" ON)
if(SMVG_WITH_TBB)
  find_package(TBB QUIET)
  include(CGAL_TBB_support)
endif()
if(TARGET CGAL::TBB_support)
  message(STATUS "TBB found: the batches run on every core")
else()
  message(STATUS "TBB not used: the batches run on one thread")
endif()
function(smvg_use_tbb target)
  if(TARGET CGAL::TBB_support)
    target_link_libraries(${target} PRIVATE CGAL::TBB_support)
  endif()
endfunction()

# The package: header-only.  CGAL::CGAL brings Boost and, where CGAL uses
# them, GMP and MPFR.
include(GNUInstallDirs)
add_library(Surface_mesh_vtp_geodesic INTERFACE)
add_library(CGAL::Surface_mesh_vtp_geodesic ALIAS Surface_mesh_vtp_geodesic)
target_include_directories(Surface_mesh_vtp_geodesic INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(Surface_mesh_vtp_geodesic INTERFACE cxx_std_17)
target_link_libraries(Surface_mesh_vtp_geodesic INTERFACE CGAL::CGAL)

# Installation: the headers and a CMake package configuration, so that
#   find_package(Surface_mesh_vtp_geodesic REQUIRED)
#   target_link_libraries(app PRIVATE CGAL::Surface_mesh_vtp_geodesic)
# works against CMAKE_PREFIX_PATH=<prefix>.  Header-only: the files are
# architecture-independent and go to share/.
include(CMakePackageConfigHelpers)
set(SMVG_INSTALL_CMAKEDIR "${CMAKE_INSTALL_DATADIR}/cmake/Surface_mesh_vtp_geodesic" CACHE STRING
    "Where the CMake package configuration is installed, relative to the prefix")
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Surface_mesh_vtp_geodesic EXPORT Surface_mesh_vtp_geodesic_targets)
install(EXPORT Surface_mesh_vtp_geodesic_targets
  FILE Surface_mesh_vtp_geodesicTargets.cmake
  NAMESPACE CGAL::
  DESTINATION ${SMVG_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/Surface_mesh_vtp_geodesicConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/Surface_mesh_vtp_geodesicConfig.cmake
  INSTALL_DESTINATION ${SMVG_INSTALL_CMAKEDIR})
write_basic_package_version_file(
  ${CMAKE_CURRENT_BINARY_DIR}/Surface_mesh_vtp_geodesicConfigVersion.cmake
  COMPATIBILITY SameMinorVersion   # 0.x: a minor version may break the interface
  ARCH_INDEPENDENT)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/Surface_mesh_vtp_geodesicConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/Surface_mesh_vtp_geodesicConfigVersion.cmake
  DESTINATION ${SMVG_INSTALL_CMAKEDIR})
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/Surface_mesh_vtp_geodesic)

if(NOT (SMVG_BUILD_TESTS OR SMVG_BUILD_EXAMPLES OR SMVG_BUILD_BENCHMARK OR SMVG_BUILD_PYTHON))
  return()
endif()

# Eigen only for what needs it: the benchmark (Heat_method_3) and the tests.
if(SMVG_BUILD_TESTS OR SMVG_BUILD_BENCHMARK)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  include(CGAL_Eigen3_support)
endif()

# CGAL's data set (Debian package libcgal-demo), extracted once into the
# build tree for the tests and the benchmark.
set(SMVG_CGAL_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz" CACHE FILEPATH
    "CGAL's data set archive (Debian package libcgal-demo)")
set(SMVG_CGAL_MESHES_DIR "${PROJECT_BINARY_DIR}/cgal-data/data/meshes")
if(EXISTS "${SMVG_CGAL_DATA_ARCHIVE}" AND NOT EXISTS "${SMVG_CGAL_MESHES_DIR}")
  message(STATUS "Extracting CGAL's data set from ${SMVG_CGAL_DATA_ARCHIVE}")
  file(ARCHIVE_EXTRACT INPUT "${SMVG_CGAL_DATA_ARCHIVE}" DESTINATION "${PROJECT_BINARY_DIR}/cgal-data"
       PATTERNS "data/meshes/*")
endif()

if(SMVG_BUILD_TESTS)
  enable_testing()
endif()

if(SMVG_BUILD_EXAMPLES OR SMVG_BUILD_BENCHMARK)
  add_subdirectory(examples/Surface_mesh_vtp_geodesic)
endif()

if(SMVG_BUILD_TESTS)
  add_subdirectory(test/Surface_mesh_vtp_geodesic)
endif()

if(SMVG_BUILD_PYTHON)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/python/CMakeLists.txt")
    add_subdirectory(python)
  else()
    message(STATUS "SMVG_BUILD_PYTHON: there is no Python module yet (python/ is missing)")
  endif()
endif()

cmake_minimum_required(VERSION 3.14)
project(Surface_mesh_vtp_geodesic VERSION 0.1 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(CGAL REQUIRED)
find_package(Boost REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)

# The package: header-only.
add_library(Surface_mesh_vtp_geodesic INTERFACE)
add_library(CGAL::Surface_mesh_vtp_geodesic ALIAS Surface_mesh_vtp_geodesic)
target_include_directories(Surface_mesh_vtp_geodesic INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(Surface_mesh_vtp_geodesic INTERFACE CGAL::CGAL)

# CGAL's data set (Debian package libcgal-demo), extracted once into the
# build tree for the tests, the benchmark and the default mesh of the tool.
set(SMVG_CGAL_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz" CACHE FILEPATH
    "CGAL's data set archive (Debian package libcgal-demo)")
set(SMVG_CGAL_MESHES_DIR "${CMAKE_BINARY_DIR}/cgal-data/data/meshes")
if(EXISTS "${SMVG_CGAL_DATA_ARCHIVE}" AND NOT EXISTS "${SMVG_CGAL_MESHES_DIR}")
  message(STATUS "Extracting CGAL's data set from ${SMVG_CGAL_DATA_ARCHIVE}")
  file(ARCHIVE_EXTRACT INPUT "${SMVG_CGAL_DATA_ARCHIVE}" DESTINATION "${CMAKE_BINARY_DIR}/cgal-data"
       PATTERNS "data/meshes/*")
endif()

add_subdirectory(examples/Surface_mesh_vtp_geodesic)

option(SMVG_BUILD_TESTS "Build the tests" ON)
if(SMVG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test/Surface_mesh_vtp_geodesic)
endif()

# libFuzzer targets of Surface_mesh_vtp_geodesic, a project of their own (not
# part of the default build): configure with clang, e.g. scripts/ci/fuzz.sh.
#   fuzz_read_mesh     arbitrary bytes -> the tool's mesh reading (OFF, OBJ, PLY, STL)
#                      -> a propagation from vertex 0 and one shortest path
#   fuzz_random_mesh   small random meshes on an integer grid -> distances checked
#                      against bounds, components and Surface_mesh_shortest_path
#   fuzz_flat_slivers  flat unit squares with slivers, needles, flaps and zero-length
#                      edges -> every distance checked against the straight line
#   fuzz_cone_slivers  squares in coordinate planes round a cone or saddle point, with
#                      the same slivers -> every distance checked against the unfolding
cmake_minimum_required(VERSION 3.14)
project(Surface_mesh_vtp_geodesic_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "libFuzzer needs clang (cmake -DCMAKE_CXX_COMPILER=clang++-14 ...)")
endif()
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)   # the flags are set below
find_package(CGAL REQUIRED)

set(SMVG_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/..")
foreach(target fuzz_read_mesh fuzz_random_mesh fuzz_flat_slivers fuzz_cone_slivers)
  add_executable(${target} ${target}.cpp)
  target_include_directories(${target} PRIVATE "${SMVG_ROOT}/include" "${SMVG_ROOT}/examples/Surface_mesh_vtp_geodesic")
  target_link_libraries(${target} PRIVATE CGAL::CGAL)
  target_compile_options(${target} PRIVATE -g -O1 -fno-omit-frame-pointer
                         -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
# CGAL 5.5's Surface_mesh_shortest_path asserts on some degenerate faces that it
# otherwise handles: its assertions are off in the target that uses it.
target_compile_definitions(fuzz_random_mesh PRIVATE CGAL_NDEBUG)

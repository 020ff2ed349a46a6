# A project that uses the package, as a user's would (scripts/ci/check-install.sh
# builds it against an installed copy, and from a parent project that
# add_subdirectory()s the repository).
cmake_minimum_required(VERSION 3.14)
project(Smvg_consumer LANGUAGES CXX)

# What a user writes (the find_package is skipped when a parent project has
# already added the package with add_subdirectory):
if(NOT TARGET CGAL::Surface_mesh_vtp_geodesic)
  find_package(Surface_mesh_vtp_geodesic REQUIRED)
endif()
add_executable(smvg_consumer main.cpp)
target_link_libraries(smvg_consumer PRIVATE CGAL::Surface_mesh_vtp_geodesic)

# The checks of check-install.sh: a consumer needs neither Eigen nor GoogleTest.
if(TARGET Eigen3::Eigen OR TARGET GTest::gtest OR TARGET GTest::GTest)
  message(FATAL_ERROR "Surface_mesh_vtp_geodesic made its consumer look for Eigen or GoogleTest")
endif()

# The command-line tool, the benchmark and the manual's examples.

# Default mesh of the tool: CGAL's elephant, shipped in data/.
set(SMVG_DEFAULT_MESH "${CMAKE_CURRENT_SOURCE_DIR}/data/elephant.off")

foreach(program vtp_geodesic_distances vtp_benchmark)
  add_executable(${program} ${program}.cpp)
  target_link_libraries(${program} PRIVATE CGAL::Surface_mesh_vtp_geodesic)
  target_compile_definitions(${program} PRIVATE SMVG_DEFAULT_MESH="${SMVG_DEFAULT_MESH}")
endforeach()
target_link_libraries(vtp_benchmark PRIVATE CGAL::Eigen3_support)

foreach(example vtp_single_source vtp_surface_queries vtp_kernel_comparison)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE CGAL::Surface_mesh_vtp_geodesic)
  target_compile_definitions(${example} PRIVATE SMVG_DEFAULT_MESH="${SMVG_DEFAULT_MESH}")
endforeach()

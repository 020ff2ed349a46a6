# The command-line tool, the benchmark and the manual's examples.

if(SMVG_BUILD_EXAMPLES)
  # The tool's default mesh: CGAL's elephant, shipped in data/.
  add_executable(vtp_geodesic_distances vtp_geodesic_distances.cpp)
  target_link_libraries(vtp_geodesic_distances PRIVATE CGAL::Surface_mesh_vtp_geodesic)
  smvg_use_tbb(vtp_geodesic_distances)   # --batch-sources on every core
  target_compile_definitions(vtp_geodesic_distances PRIVATE
    SMVG_DEFAULT_MESH="${CMAKE_CURRENT_SOURCE_DIR}/data/elephant.off")
  if(NOT SMVG_TOOL_VARIANTS)
    target_compile_definitions(vtp_geodesic_distances PRIVATE SMVG_TOOL_WITHOUT_VARIANTS)
  endif()

  # The examples need no compile definition: each finds its default mesh
  # itself (see default_mesh.h), and runs under ctest with it.
  foreach(example vtp_single_source vtp_surface_queries vtp_kernel_comparison vtp_migrating_from_smsp)
    add_executable(${example} ${example}.cpp)
    target_link_libraries(${example} PRIVATE CGAL::Surface_mesh_vtp_geodesic)
    if(SMVG_BUILD_TESTS)
      set(work_dir ${CMAKE_CURRENT_BINARY_DIR}/run_${example})   # vtp_surface_queries and vtp_migrating_from_smsp write files
      file(MAKE_DIRECTORY ${work_dir})
      add_test(NAME example_${example} COMMAND ${example} WORKING_DIRECTORY ${work_dir})
      # In the build tree the shipped elephant must be found, not the fallback cube.
      set_tests_properties(example_${example} PROPERTIES LABELS unit TIMEOUT 60
        FAIL_REGULAR_EXPRESSION "embedded unit cube;reachability differs")
    endif()
  endforeach()
endif()

if(SMVG_BUILD_BENCHMARK)
  add_executable(vtp_benchmark vtp_benchmark.cpp)
  target_link_libraries(vtp_benchmark PRIVATE CGAL::Surface_mesh_vtp_geodesic CGAL::Eigen3_support)
  smvg_use_tbb(vtp_benchmark)
endif()

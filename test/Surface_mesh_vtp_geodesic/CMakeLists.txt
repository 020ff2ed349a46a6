# GoogleTest suite of Surface_mesh_vtp_geodesic.
#   ctest -L unit       fast tests (SMSP comparison, analytic/metamorphic, CLI)
#   ctest -L extended   the whole CGAL data set against SMSP (slow)

find_package(GTest REQUIRED)
include(GoogleTest)

set(SMVG_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

# Surface_mesh_shortest_path, the oracle, is slow to compile: built once.
add_library(smvg_test_oracle STATIC smsp_oracle.cpp)
target_include_directories(smvg_test_oracle PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(smvg_test_oracle PUBLIC CGAL::Surface_mesh_vtp_geodesic GTest::gtest)
target_compile_definitions(smvg_test_oracle PUBLIC
  SMVG_CGAL_MESHES_DIR="${SMVG_CGAL_MESHES_DIR}"
  SMVG_TEST_DATA_DIR="${SMVG_TEST_DATA_DIR}")

function(smvg_add_gtest name label)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE smvg_test_oracle CGAL::Surface_mesh_vtp_geodesic GTest::gtest_main)
  gtest_discover_tests(${name}
    PROPERTIES LABELS ${label}
    DISCOVERY_TIMEOUT 60)
endfunction()

smvg_add_gtest(test_against_smsp unit)
smvg_add_gtest(test_analytic_metamorphic unit)
smvg_add_gtest(test_surface_queries unit)
smvg_add_gtest(test_rule_sets unit)
smvg_add_gtest(test_pruning_cases unit)
smvg_add_gtest(test_kernels unit)
smvg_add_gtest(test_high_precision unit)
smvg_add_gtest(test_degenerate_input unit)
smvg_add_gtest(test_input_handling unit)
smvg_add_gtest(test_batch unit)
smvg_use_tbb(test_batch)
if(TARGET vtp_geodesic_distances)
  # Its PLY, path and isoline files are read back with CGAL's readers.
  target_compile_definitions(test_surface_queries PRIVATE SMVG_CLI_TOOL="$<TARGET_FILE:vtp_geodesic_distances>")
  add_dependencies(test_surface_queries vtp_geodesic_distances)
endif()
smvg_add_gtest(test_graph_models unit)
smvg_add_gtest(test_approximation unit)
smvg_add_gtest(test_point_to_point unit)
if(TARGET vtp_migrating_from_smsp)
  # It runs the example rewritten from SMSP's and compares its files with SMSP.
  set(migrating_work_dir ${CMAKE_CURRENT_BINARY_DIR}/migrating_from_smsp)
  file(MAKE_DIRECTORY ${migrating_work_dir})
  target_compile_definitions(test_graph_models PRIVATE
    SMVG_MIGRATING_EXAMPLE="$<TARGET_FILE:vtp_migrating_from_smsp>"
    SMVG_EXAMPLE_MESH="${PROJECT_SOURCE_DIR}/examples/Surface_mesh_vtp_geodesic/data/elephant.off"
    SMVG_TEST_WORK_DIR="${migrating_work_dir}")
  add_dependencies(test_graph_models vtp_migrating_from_smsp)
endif()
smvg_add_gtest(test_extended_sweep extended)

# An exact kernel is refused at compile time, with the reason.
add_executable(exact_kernel_refused EXCLUDE_FROM_ALL exact_kernel_refused.cpp)
target_link_libraries(exact_kernel_refused PRIVATE CGAL::Surface_mesh_vtp_geodesic)
add_test(NAME exact_kernel_is_refused
  COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target exact_kernel_refused)
set_tests_properties(exact_kernel_is_refused PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "the traits' FT must be a floating-point type with a square root")

# An isolines() output iterator of the wrong value type is refused at compile
# time, by each overload, with what it writes.
add_executable(isolines_wrong_output EXCLUDE_FROM_ALL isolines_wrong_output.cpp)
target_link_libraries(isolines_wrong_output PRIVATE CGAL::Surface_mesh_vtp_geodesic)
add_test(NAME isolines_wrong_output_is_refused
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DTARGET=isolines_wrong_output
    "-DEXPECTED_1=isolines\\(levels, out\\) writes std::pair<FT, std::vector<Point_3> >"
    "-DEXPECTED_2=isolines\\(level, out\\) writes each polyline as std::vector<Point_3>"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_compile_error.cmake)
set_tests_properties(isolines_wrong_output_is_refused PROPERTIES LABELS unit)

# The command-line tool: bad input must give one line on stderr, a non-zero
# exit and no output at all; hostile files a quick refusal; a good run one
# distance per vertex.  compare_distances compares distance files numerically.
if(TARGET vtp_geodesic_distances)
  add_executable(compare_distances compare_distances.cpp)
  set(SMVG_REFUSED_INPUTS moebius degenerate_face off_faces_2e9 off_faces_2e8 off_vertices_1e19 off_vertices_1e23
      off_hex_coordinate off_vertices_on_one_line off_index_overflow
      off_index_fraction off_index_negative off_index_out_of_range off_nan off_inf off_coordinate_overflow off_binary
      off_truncated off_trailing off_counts_fraction off_no_header ply_faces_2e9 ply_binary_vertices_4e9 ply_binary_nan
      ply_binary_list_huge ply_binary_index_out_of_range ply_binary_index_negative ply_index_fraction ply_index_overflow
      ply_binary_trailing ply_nul_element_name stl_binary_count_2e9 stl_binary_nan stl_ascii_inf obj_index_overflow obj_index_fraction
      obj_index_zero obj_index_out_of_range obj_nan obj_vertex_junk obj_vertex_too_many
      edge_too_short_to_square needles_across_their_long_edge)
  set(SMVG_CLI_CASES missing_file non_triangle non_manifold source_out_of_range source_negative
                     face_out_of_range barycentric_negative barycentric_sum edge_out_of_range
                     edge_parameter source_syntax target_out_of_range path_without_output isolines_without_output
                     option_values max_distance_inf output_is_input output_twice all_or_nothing standard_output
                     stats_json answer_non_manifold_vertices answer_flipped_face answer_formats answer_components
                     good_run good_run_stdout good_run_cgal_mesh good_run_face_source_at_vertex good_run_targets point_to_point approximate
                     rules_unknown good_run_rule_sets kernel_unknown good_run_kernels
                     batch_options good_run_batch batch_progress)
  if(NOT SMVG_TOOL_VARIANTS)
    # The tool has no variants: it must say so (see SMVG_TOOL_VARIANTS).
    list(REMOVE_ITEM SMVG_CLI_CASES good_run_rule_sets)
    list(APPEND SMVG_CLI_CASES variants_not_built)
  endif()
  foreach(input ${SMVG_REFUSED_INPUTS})
    list(APPEND SMVG_CLI_CASES refuse_${input})
  endforeach()
  foreach(case ${SMVG_CLI_CASES})
    add_test(NAME cli_${case}
      COMMAND ${CMAKE_COMMAND}
        -DTOOL=$<TARGET_FILE:vtp_geodesic_distances>
        -DCOMPARE=$<TARGET_FILE:compare_distances>
        -DCASE=${case}
        -DDATA_DIR=${SMVG_TEST_DATA_DIR}
        -DMESHES_DIR=${SMVG_CGAL_MESHES_DIR}
        -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli_${case}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cmake)
    set_tests_properties(cli_${case} PROPERTIES LABELS unit)
  endforeach()
else()
  message(STATUS "vtp_geodesic_distances not defined: the command-line tests are skipped")
endif()

# The programs of the unit label that scripts/ci/sanitizers.sh builds and
# runs, as one target: the top-level Makefile builds several --target
# arguments one after the other, the dependencies of one target in parallel.
# Not test_high_precision: numerics the Release job checks (the sanitizer
# job ran none of its tests), a minute of compiling there.
add_custom_target(smvg_sanitized_programs)
add_dependencies(smvg_sanitized_programs test_against_smsp test_analytic_metamorphic test_surface_queries test_rule_sets
  test_pruning_cases test_kernels test_input_handling test_degenerate_input test_graph_models test_batch test_approximation test_point_to_point)
if(TARGET vtp_geodesic_distances)
  add_dependencies(smvg_sanitized_programs vtp_geodesic_distances compare_distances)
endif()

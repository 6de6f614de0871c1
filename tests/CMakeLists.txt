# tests/: GoogleTest suites through CTest.
#   label "basic"  : needs nothing outside the repository
#   label "shared" : needs ../shared/data/models; skipped when absent, unless
#                    HEXGAP_REQUIRE_SHARED=1 (CI), where absence is a failure.
find_package(GTest REQUIRED)
include(GoogleTest)

set(HEXGAP_SHARED_MODELS "${PROJECT_SOURCE_DIR}/../shared/data/models" CACHE PATH "Shared test models")

add_library(hexgap_test_util STATIC test_util.cpp)
target_link_libraries(hexgap_test_util PUBLIC hexgap_kernel GTest::gtest)
target_compile_definitions(hexgap_test_util PUBLIC
  HEXGAP_SHARED_MODELS="${HEXGAP_SHARED_MODELS}"
  HEXGAP_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

function(hexgap_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hexgap_test_util hexgap_algorithms hexgap_robust hexgap_io hexgap_kernel
    GTest::gtest_main hexgap_reference hexgap_warnings)
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

hexgap_test(kernel_test basic kernel_test.cpp)
hexgap_test(progress_test basic progress_test.cpp)
hexgap_test(surface_topology_test basic surface_topology_test.cpp)
hexgap_test(io_test basic io_test.cpp io_malformed_test.cpp)
hexgap_test(abaqus_test basic abaqus_test.cpp)
hexgap_test(checks_test basic checks_test.cpp)
hexgap_test(contact_test basic contact_test.cpp)
hexgap_test(void_conflicts_test basic void_conflicts_test.cpp)
hexgap_test(self_intersection_test basic self_intersection_test.cpp)
hexgap_test(versioned_intersections_test basic versioned_intersections_test.cpp)
hexgap_test(mesh_store_test basic mesh_store_test.cpp)
hexgap_test(void_optimise_test basic void_optimise_test.cpp)
hexgap_test(hausdorff_test basic hausdorff_test.cpp)
hexgap_test(param_predicates_test basic param_predicates_test.cpp)
hexgap_test(hex_pipeline_test basic hex_pipeline_test.cpp)
hexgap_test(transitions_test basic transitions_test.cpp)
hexgap_test(cli_options_test basic cli_options_test.cpp)
target_link_libraries(cli_options_test PRIVATE hexgap_cli_options)
hexgap_test(restrict_test basic restrict_test.cpp)
hexgap_test(imprint_test basic imprint_test.cpp)
hexgap_test(quad_boundary_test basic quad_boundary_test.cpp)
hexgap_test(hausdorff_screen_test basic hausdorff_screen_test.cpp)
hexgap_test(frame_field_test basic frame_field_test.cpp)
hexgap_test(frame_optimise_test basic frame_optimise_test.cpp)
hexgap_test(untangle_test basic untangle_test.cpp)
hexgap_test(solvers_test basic solvers_test.cpp)
target_link_libraries(solvers_test PRIVATE Eigen3::Eigen)
target_link_libraries(frame_field_test PRIVATE Eigen3::Eigen)  # the CG test builds its system
hexgap_test(pgp_test basic pgp_test.cpp)
hexgap_test(tetgen_test basic tetgen_test.cpp)
hexgap_test(bridge_split_test basic bridge_split_test.cpp)
hexgap_test(shape_repair_test basic shape_repair_test.cpp)
hexgap_test(recombine_test basic recombine_test.cpp)
hexgap_test(pyramid_pairs_test basic pyramid_pairs_test.cpp)
hexgap_test(hex_shape_test basic hex_shape_test.cpp)
target_link_libraries(hex_shape_test PRIVATE Eigen3::Eigen)  # the singular values the condition number is checked against
hexgap_test(push_to_boundary_test basic push_to_boundary_test.cpp)
hexgap_test(shared_models_test shared shared_models_test.cpp)

add_test(NAME cli_bad_inputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_inputs.sh $<TARGET_FILE:hexgap>)
set_tests_properties(cli_bad_inputs PROPERTIES LABELS basic)
add_test(NAME cli_demo_roundtrip COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_roundtrip.sh $<TARGET_FILE:hexgap> builtin)
set_tests_properties(cli_demo_roundtrip PROPERTIES LABELS basic)
add_test(NAME shared_independent_readers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_roundtrip.sh $<TARGET_FILE:hexgap> shared ${HEXGAP_SHARED_MODELS})
set_tests_properties(shared_independent_readers PROPERTIES LABELS shared SKIP_RETURN_CODE 77)
add_test(NAME validate_broken_corpus COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/validate_corpus.sh $<TARGET_FILE:hexgap> ${CMAKE_CURRENT_SOURCE_DIR}/data $<TARGET_FILE:hexgap-validate>)
set_tests_properties(validate_broken_corpus PROPERTIES LABELS basic)
add_test(NAME shared_gmsh_outputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gmsh_outputs.sh $<TARGET_FILE:hexgap> ${HEXGAP_SHARED_MODELS})
set_tests_properties(shared_gmsh_outputs PROPERTIES LABELS shared SKIP_RETURN_CODE 77)
# Every shared model end to end (tests/every_model.sh: coarse, one
# parameterization, validated; the defect model refused with its message).
foreach(model bone.obj bunny.off cube_twist.obj decimated_knight.off defect_hexme_s11c_cube_cyl_gmsh484hxt.vtk
        double_torus.obj ellipsoid.obj fandisk.off fertility.off hand_tet.mesh hexme_i01c_m1.vtk hexme_i10c_simp.vtk
        hexme_i10u_simp.vtk hexme_i14c_s7.vtk hexme_n10c_qtorus_cyl.vtk hexme_s01c_cube.vtk hexme_s07c_notch.vtk
        hexme_s07u_notch.mesh hexme_s09c_bridge.vtk hexme_s11c_cube_cyl.vtk hexme_s12c_cube_rounded_1.vtk
        hexme_s15c_cylinder.vtk hexme_s16c_torus.vtk joint.obj octopus_low_tet.mesh rockerarm.obj rod.obj screwdriver.off)
  add_test(NAME shared_end_to_end_${model} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/every_model.sh $<TARGET_FILE:hexgap> ${HEXGAP_SHARED_MODELS} ${model})
  set_tests_properties(shared_end_to_end_${model} PROPERTIES LABELS shared SKIP_RETURN_CODE 77)
endforeach()
# The paper's models with every default (the hex edge too), judged by both
# shares: the volume in hexes at least the paper's (fandisk 75.5%, bone
# 70.0%, fertility 79.9%; the bunny 87%, the paper's 89.8% less the 3 points
# a boundary in quads may cost, decision 017), and the boundary's area in
# quads at least a floor a few points below today's figures.
# docs/results.md has the current figures.
foreach(case "fandisk.off 0.755 0.75" "bone.obj 0.70 0.50" "fertility.off 0.799 0.46" "bunny.off 0.87 0.33")
  separate_arguments(case)
  list(GET case 0 model)
  list(GET case 1 share)
  list(GET case 2 quad_share)
  add_test(NAME shared_default_${model} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/default_figures.sh $<TARGET_FILE:hexgap> ${HEXGAP_SHARED_MODELS} ${model} ${share} ${quad_share})
  set_tests_properties(shared_default_${model} PROPERTIES LABELS shared SKIP_RETURN_CODE 77)
endforeach()
# A CalculiX solve on hexgap's output against tets and a finer quadratic
# reference (scripts/fem_check.py): a coarse built-in part (basic), and a
# coarse shared CAD part and organic model (shared), each with the stated
# limits on the largest displacement's error (hex-dominant, tets). Fandisk
# at 6% of the diagonal measured 10-18% with 1,566 nodes against the tets'
# 19% with 9,280 (at 8% it holds 41 hexes and 37% against 19%); the bunny
# at 8% 32-38% against the tets' 23%: coarse curved parts favour tets
# (docs/results/fem.md has the default sizes).
add_test(NAME fem_check_builtin COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fem_check.sh $<TARGET_FILE:hexgap> ${PROJECT_SOURCE_DIR}/scripts builtin 12% 0.10 0.20)
set_tests_properties(fem_check_builtin PROPERTIES LABELS basic SKIP_RETURN_CODE 77)
foreach(case "fandisk.off 6% 0.25 0.25" "bunny.off 8% 0.45 0.30")
  separate_arguments(case)
  list(GET case 0 model)
  list(GET case 1 size)
  list(GET case 2 hd_limit)
  list(GET case 3 tet_limit)
  add_test(NAME shared_fem_check_${model} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fem_check.sh $<TARGET_FILE:hexgap> ${PROJECT_SOURCE_DIR}/scripts ${model} ${size} ${hd_limit} ${tet_limit} ${HEXGAP_SHARED_MODELS})
  set_tests_properties(shared_fem_check_${model} PROPERTIES LABELS shared SKIP_RETURN_CODE 77)
endforeach()
# The CMake package: install, then an outside project with find_package(hexgap).
add_test(NAME cmake_package_consumer COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer_install.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(cmake_package_consumer PROPERTIES LABELS basic)
# Binary VTU (inline base64, zlib or not; appended raw and base64; UInt32 and
# UInt64 headers; big-endian) read back equal to the ASCII original.
add_test(NAME html_report COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/html_report.sh $<TARGET_FILE:hexgap>)
set_tests_properties(html_report PROPERTIES LABELS basic SKIP_RETURN_CODE 77)
add_test(NAME vtu_binary_inputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/vtu_binary.sh $<TARGET_FILE:hexgap>)
set_tests_properties(vtu_binary_inputs PROPERTIES LABELS basic)
add_test(NAME progress_lines COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/progress_lines.sh $<TARGET_FILE:hexgap>)
set_tests_properties(progress_lines PROPERTIES LABELS basic SKIP_RETURN_CODE 77)

# The Python module's tests (pytest from Debian, the system interpreter).
if(HEXGAP_PYTHON_PATH)
  add_test(NAME python_module COMMAND ${HEXGAP_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
           ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_module PROPERTIES LABELS basic ENVIRONMENT "PYTHONPATH=${HEXGAP_PYTHON_PATH}")
endif()

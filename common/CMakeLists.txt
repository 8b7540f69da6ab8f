# Shared by both solvers: result files, geometry and meshes, the case catalogue.
add_library(psm_io io/atomic_file.cpp io/build_info.cpp io/curve.cpp io/summary.cpp io/run_folder.cpp)
psm_export_headers(psm_io PUBLIC common/io)
# Build identity in every summary of both solvers: the commit, refreshed at build time, and the
# flags.
add_custom_target(psm_build_info
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/psm_build_info.h
          -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/psm_build_info.h)
add_dependencies(psm_io psm_build_info)
target_include_directories(psm_io PRIVATE ${CMAKE_BINARY_DIR}/generated)
string(TOUPPER "${CMAKE_BUILD_TYPE}" _psm_bt)
set_source_files_properties(io/build_info.cpp PROPERTIES COMPILE_DEFINITIONS
  "PSM_CXX_FLAGS=\"${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_psm_bt}}\";PSM_COMPILER=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}\"")

# The model both solvers and the case code share: materials, the boundary data of a scene, the
# model's choices with their name tables, event ordering (no input parsing, no mesh generation).
add_library(psm_model model/events.cpp model/material.cpp)
psm_export_headers(psm_model PUBLIC common/model)

add_library(psm_mesh mesh/geometry.cpp mesh/geometry_check.cpp mesh/mesh.cpp mesh/mesh_check.cpp mesh/distributions.cpp
                     mesh/distributions_lattice.cpp mesh/distributions_random.cpp mesh/cdt.cpp
                     mesh/io.cpp mesh/gmsh.cpp)
psm_export_headers(psm_mesh PUBLIC common/mesh)
target_link_libraries(psm_mesh PUBLIC psm_io PRIVATE CGAL::CGAL)

# Expressions of x, y in case files (muparser, the Debian package libmuparser-dev).
find_library(MUPARSER_LIBRARY muparser REQUIRED)
find_path(MUPARSER_INCLUDE_DIR muParser.h REQUIRED)
add_library(psm_expr expr/expression.cpp)
psm_export_headers(psm_expr PUBLIC common/expr)
target_include_directories(psm_expr PRIVATE ${MUPARSER_INCLUDE_DIR})
target_link_libraries(psm_expr PRIVATE ${MUPARSER_LIBRARY})

# Quadrature rules and the error norms against a closed form, for both solvers.
add_library(psm_norms norms/quadrature.cpp norms/error_norms.cpp)
psm_export_headers(psm_norms PUBLIC common/norms)
target_link_libraries(psm_norms PUBLIC psm_mesh Eigen3::Eigen)

add_library(psm_cases cases/case_spec.cpp cases/case_text.cpp cases/case_overrides.cpp
                     cases/case_cross_checks.cpp cases/case_readers.cpp cases/case_variants.cpp cases/schema.cpp cases/schema_check.cpp cases/schema_scene.cpp
                     cases/scene_select.cpp cases/scene_loads.cpp cases/scene_memory.cpp
                     cases/scene.cpp cases/case_expressions.cpp cases/scene_norms.cpp
                     cases/scene_load_samples.cpp cases/results.cpp cases/results_vtu.cpp cases/sweep.cpp
                     cases/scene_summary.cpp)
psm_export_headers(psm_cases PUBLIC common/cases)
target_link_libraries(psm_cases PUBLIC psm_mesh psm_expr psm_norms psm_model PRIVATE yaml-cpp Eigen3::Eigen)

# The command-line protocol of the programs (psm, psm_fem, psm_lammps): arguments, exit codes,
# the run folder.
add_library(psm_cli cli/cli.cpp)
psm_export_headers(psm_cli PUBLIC common/cli)
target_link_libraries(psm_cli PUBLIC psm_cases psm_io)

# Quantities both solvers measure on a displacement field the same way (the apparent moduli).
add_library(psm_measure measure/apparent_moduli.cpp)
psm_export_headers(psm_measure PUBLIC common/measure)
target_link_libraries(psm_measure PUBLIC psm_cases)

if(NOT BUILD_TESTING)
  return()
endif()

add_executable(psm_mesh_tests tests/test_geometry.cpp tests/test_distributions.cpp tests/test_domains.cpp
                              tests/test_mesh_io.cpp)
target_link_libraries(psm_mesh_tests PRIVATE psm_mesh GTest::gtest_main)
target_compile_definitions(psm_mesh_tests PRIVATE PSM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/tests/data")
gtest_discover_tests(psm_mesh_tests PROPERTIES LABELS "unit")

add_executable(psm_norms_tests tests/test_expression.cpp tests/test_quadrature.cpp tests/test_error_norms.cpp)
target_link_libraries(psm_norms_tests PRIVATE psm_norms psm_expr GTest::gtest_main)
gtest_discover_tests(psm_norms_tests PROPERTIES LABELS "unit")

add_executable(psm_model_tests tests/test_events.cpp)
target_link_libraries(psm_model_tests PRIVATE psm_model GTest::gtest_main)
gtest_discover_tests(psm_model_tests PROPERTIES LABELS "unit")

add_executable(psm_cases_tests tests/test_case_loader.cpp tests/test_case_files.cpp tests/test_case_names.cpp tests/test_case_expressions.cpp tests/test_scene.cpp
                              tests/test_scene_geometry.cpp tests/test_scene_gmsh.cpp tests/test_results.cpp)
target_link_libraries(psm_cases_tests PRIVATE psm_cases psm_measure GTest::gtest_main)
psm_export_headers(psm_cases_tests PRIVATE common/tests)
target_compile_definitions(psm_cases_tests PRIVATE PSM_CASES_DIR="${PROJECT_SOURCE_DIR}/cases"
                                                  PSM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/tests/data")
gtest_discover_tests(psm_cases_tests PROPERTIES LABELS "unit")

# The particle-spring solver. Depends on common (case + mesh), never on deal.II.
add_library(psm_solver
  model/elasticity.cpp
  model/calibration.cpp
  model/calibration_fit8.cpp
  model/triangle_springs.cpp
  model/spring_model.cpp
  model/scatter_schedule.cpp
  integrators/static_solver.cpp
  integrators/time_step.cpp
  integrators/explicit_solver.cpp
  drivers/measures.cpp
  drivers/run_case.cpp
  drivers/run_case_failure.cpp
  failure/failure_criteria.cpp
  failure/edge_topology.cpp
  failure/breakage_state.cpp
  failure/coulomb_pairs.cpp
  failure/failure_check.cpp
  failure/failure_output.cpp
  failure/failure_model.cpp
  failure/particle_stress.cpp
  failure/contact.cpp
  drivers/rate_control.cpp
  drivers/elastic_start.cpp
  drivers/quasi_static.cpp
  drivers/event_driven.cpp
  integrators/updatable_cholesky.cpp
  drivers/sweep.cpp)
psm_export_headers(psm_solver PUBLIC solver/model solver/integrators solver/failure solver/drivers)
# The force kernels' loops start on a cache line: their speed moved by 5-9 % with a 16-byte shift
# of the code when a function moved between files (docs/spring-model.md, "Code layout").
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-falign-loops=64 PSM_HAS_ALIGN_LOOPS)
if(PSM_HAS_ALIGN_LOOPS)
  set_source_files_properties(model/spring_model.cpp model/scatter_schedule.cpp
                              PROPERTIES COMPILE_OPTIONS -falign-loops=64)
endif()
# METIS (the triangles' partition of the colour schedule) and CHOLMOD (SuiteSparse: the
# event-driven driver's factorization with rank updates) as imported targets: the Debian packages
# ship no CMake config for them.
find_library(METIS_LIBRARY metis REQUIRED)
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
add_library(METIS::METIS UNKNOWN IMPORTED)
set_target_properties(METIS::METIS PROPERTIES IMPORTED_LOCATION ${METIS_LIBRARY}
                                              INTERFACE_INCLUDE_DIRECTORIES ${METIS_INCLUDE_DIR})
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_path(CHOLMOD_INCLUDE_DIR suitesparse/cholmod.h REQUIRED)
add_library(SuiteSparse::CHOLMOD UNKNOWN IMPORTED)
set_target_properties(SuiteSparse::CHOLMOD PROPERTIES IMPORTED_LOCATION ${CHOLMOD_LIBRARY}
                                                      INTERFACE_INCLUDE_DIRECTORIES ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(psm_solver PUBLIC psm_cases psm_cli psm_measure psm_mesh psm_model Eigen3::Eigen OpenMP::OpenMP_CXX
                      PRIVATE METIS::METIS SuiteSparse::CHOLMOD)

# sqrt without the errno branch (the same bits): the failure screen's loops vectorize.
target_compile_options(psm_solver PRIVATE -fno-math-errno)

add_executable(psm app/psm.cpp)
target_link_libraries(psm PRIVATE psm_solver)

if(PSM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(psm_bench bench/bench_forces.cpp bench/bench_failure.cpp bench/roofline.cpp)
  target_link_libraries(psm_bench PRIVATE psm_solver benchmark::benchmark)
  psm_export_headers(psm_bench PRIVATE solver/bench)
endif()

if(NOT BUILD_TESTING)
  return()
endif()

add_executable(psm_solver_tests
  tests/test_triangle.cpp
  tests/test_patch.cpp
  tests/test_static.cpp
  tests/test_explicit.cpp
  tests/test_acceptance.cpp
  tests/test_failure_criteria.cpp
  tests/test_failure_model.cpp
  tests/test_failure_step.cpp
  tests/test_force_window.cpp
  tests/test_rate_control.cpp
  tests/test_elastic_start.cpp
  tests/test_cascade.cpp
  tests/test_event_driven.cpp)
target_link_libraries(psm_solver_tests PRIVATE psm_solver GTest::gtest_main)
psm_export_headers(psm_solver_tests PRIVATE common/tests)
target_compile_definitions(psm_solver_tests PRIVATE PSM_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
gtest_discover_tests(psm_solver_tests PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)

# The psm program as a user runs it: exit codes, messages, output folders.
add_executable(psm_cli_tests tests/test_cli.cpp)
target_link_libraries(psm_cli_tests PRIVATE psm_io GTest::gtest_main)
psm_export_headers(psm_cli_tests PRIVATE common/tests)
add_dependencies(psm_cli_tests psm)
target_compile_definitions(psm_cli_tests PRIVATE PSM_CASES_DIR="${PROJECT_SOURCE_DIR}/cases"
                                                 PSM_BINARY="$<TARGET_FILE:psm>")
gtest_discover_tests(psm_cli_tests PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)

# The verification harness: declared checks over the registry's solvers (solvers.yaml), regression
# baselines. It runs the solver executables as processes (docs/solver-contract.md); it links no
# solver library, only the case loader (the features a case asks of a solver).
add_library(psm_verify_lib src/checks.cpp src/runner.cpp src/baseline.cpp src/studies.cpp
            src/study_lines.cpp src/study_tables.cpp src/study_derived.cpp src/study_facts.cpp src/solvers.cpp src/summary_schema.cpp)
psm_export_headers(psm_verify_lib PUBLIC verification/src)
target_link_libraries(psm_verify_lib PUBLIC psm_io PRIVATE psm_cases yaml-cpp)
target_compile_definitions(psm_verify_lib PRIVATE PSM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(psm_verify app/psm_verify.cpp)
target_link_libraries(psm_verify PRIVATE psm_verify_lib)
target_compile_definitions(psm_verify PRIVATE
  PSM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PSM_BUILD_DIR="${CMAKE_BINARY_DIR}"
  PSM_HAVE_FEM=$<BOOL:${PSM_BUILD_FEM}>
  PSM_VERIFY_EXE="$<TARGET_FILE:psm_verify>")
add_dependencies(psm_verify psm psm_lammps) # the registry's solvers the checks run
# The MPI launcher of psm_fem runs on several ranks (`ranks:` in a check, psm_verify --ranks);
# without it such checks are skipped (scripts/setup.sh installs openmpi-bin).
find_program(PSM_MPIEXEC NAMES mpirun mpiexec)
if(PSM_MPIEXEC)
  target_compile_definitions(psm_verify PRIVATE PSM_MPIEXEC="${PSM_MPIEXEC}")
endif()

# The case loader's fuzz target (clang, libFuzzer): scripts/fuzz.sh builds and runs it.
if(PSM_FUZZ)
  add_executable(fuzz_case_loader fuzz/fuzz_case_loader.cpp)
  target_link_libraries(fuzz_case_loader PRIVATE psm_cases)
  target_link_options(fuzz_case_loader PRIVATE -fsanitize=fuzzer)
endif()

if(NOT BUILD_TESTING)
  return()
endif()

# One CTest test per declared check (labels: check + quick|full), regenerated when checks.yaml
# changes. The README's test command runs the quick ones. All checks and baseline comparisons of
# one CTest invocation share one run store (a run two of them need is done once); the fixture
# empties it first, so every invocation runs the current build.
set(_runs ${CMAKE_BINARY_DIR}/verify/runs)
set(_checks_tests ${CMAKE_CURRENT_BINARY_DIR}/checks_tests.cmake)
add_custom_command(OUTPUT ${_checks_tests}
  COMMAND psm_verify ctest-file ${_checks_tests} --out ${CMAKE_BINARY_DIR}/verify --runs ${_runs}
  DEPENDS psm_verify ${CMAKE_CURRENT_SOURCE_DIR}/checks.yaml
          ${CMAKE_CURRENT_SOURCE_DIR}/solvers.yaml
  COMMENT "Declaring the acceptance checks to CTest")
add_custom_target(psm_checks ALL DEPENDS ${_checks_tests})
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${_checks_tests})
add_test(NAME verify.runs.clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${_runs})
set_tests_properties(verify.runs.clean PROPERTIES FIXTURES_SETUP psm_runs LABELS "check;quick")

# The committed baselines: a change of the method shows up as a regression. One test per
# baseline and solver, so that a build without the FEM skips the FEM's runs, visibly.
foreach(_baseline elastic failure)
  foreach(_solver psm psm_fem)
    add_test(NAME baseline.${_baseline}.${_solver}
             COMMAND psm_verify baseline compare ${_baseline} --solver ${_solver}
                     --out ${CMAKE_BINARY_DIR}/verify/baseline.${_baseline}.${_solver}
                     --runs ${_runs} --reuse)
    set_tests_properties(baseline.${_baseline}.${_solver} PROPERTIES LABELS "check;quick"
                         TIMEOUT 900 SKIP_RETURN_CODE 77 FIXTURES_REQUIRED psm_runs)
  endforeach()
endforeach()

add_executable(psm_verify_tests tests/test_checks.cpp tests/test_integrity.cpp tests/test_studies.cpp
               tests/test_contract.cpp tests/test_study_lines.cpp tests/test_study_tables.cpp tests/test_study_derived.cpp)
# The tests alone also link the case loader: the report's studies must name valid cases.
target_link_libraries(psm_verify_tests PRIVATE psm_verify_lib psm_cases GTest::gtest_main)
psm_export_headers(psm_verify_tests PRIVATE verification/tests common/tests)
target_compile_definitions(psm_verify_tests PRIVATE
  PSM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PSM_VERIFY_EXE="$<TARGET_FILE:psm_verify>"
  PSM_BIN_DIR="${CMAKE_BINARY_DIR}/solver" PSM_HAVE_FEM=$<BOOL:${PSM_BUILD_FEM}>)
if(PSM_MPIEXEC)
  target_compile_definitions(psm_verify_tests PRIVATE PSM_MPIEXEC="${PSM_MPIEXEC}")
endif()
add_dependencies(psm_verify_tests psm_verify psm)
gtest_discover_tests(psm_verify_tests PROPERTIES LABELS "unit")


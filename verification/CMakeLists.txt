# The verification harness: declared checks over both solvers, regression baselines.
# It runs the solver executables (psm, psm_fem) as processes; it links neither solver library.
add_library(psm_verify_lib src/checks.cpp src/runner.cpp src/baseline.cpp)
target_include_directories(psm_verify_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(psm_verify_lib PUBLIC psm_io PRIVATE yaml-cpp)

add_executable(psm_verify app/psm_verify.cpp)
target_link_libraries(psm_verify PRIVATE psm_verify_lib)
set(PSM_FEM_BIN_DIR "${CMAKE_BINARY_DIR}/reference_fem")
target_compile_definitions(psm_verify PRIVATE
  PSM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PSM_BIN_DIR="${CMAKE_BINARY_DIR}/solver"
  PSM_FEM_BIN_DIR="${PSM_FEM_BIN_DIR}"
  PSM_VERIFY_EXE="$<TARGET_FILE:psm_verify>")
add_dependencies(psm_verify psm)

# One CTest test per declared check (labels: check + quick|full), regenerated when checks.yaml
# changes. The README's test command runs the quick ones.
set(_checks_tests ${CMAKE_CURRENT_BINARY_DIR}/checks_tests.cmake)
add_custom_command(OUTPUT ${_checks_tests}
  COMMAND psm_verify ctest-file ${_checks_tests} --out ${CMAKE_BINARY_DIR}/verify
  DEPENDS psm_verify ${CMAKE_CURRENT_SOURCE_DIR}/checks.yaml
  COMMENT "Declaring the acceptance checks to CTest")
add_custom_target(psm_checks ALL DEPENDS ${_checks_tests})
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${_checks_tests})

# The committed baseline of the elastic studies: a change of the method shows up as a regression.
add_test(NAME baseline.elastic
         COMMAND psm_verify baseline compare elastic --out ${CMAKE_BINARY_DIR}/verify/baseline.elastic)
set_tests_properties(baseline.elastic PROPERTIES LABELS "check;quick" TIMEOUT 600)
# ... and of the failure studies at the quick sizes (dog-bone at h = 2 mm, the snap-back bar).
add_test(NAME baseline.failure
         COMMAND psm_verify baseline compare failure --out ${CMAKE_BINARY_DIR}/verify/baseline.failure)
set_tests_properties(baseline.failure PROPERTIES LABELS "check;quick" TIMEOUT 600)

add_executable(psm_verify_tests tests/test_checks.cpp)
target_link_libraries(psm_verify_tests PRIVATE psm_verify_lib GTest::gtest_main)
target_compile_definitions(psm_verify_tests PRIVATE
  PSM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PSM_VERIFY_EXE="$<TARGET_FILE:psm_verify>")
add_dependencies(psm_verify_tests psm_verify psm)
gtest_discover_tests(psm_verify_tests PROPERTIES LABELS "unit")

# The case loader's fuzz target (clang, libFuzzer): scripts/fuzz.sh builds and runs it.
if(PSM_FUZZ)
  add_executable(fuzz_case_loader fuzz/fuzz_case_loader.cpp)
  target_link_libraries(fuzz_case_loader PRIVATE psm_case)
  target_link_options(fuzz_case_loader PRIVATE -fsanitize=fuzzer)
endif()

# The LAMMPS adapter (docs/solver-contract.md): a case as a LAMMPS bonded network, run by the
# Debian package's `lmp` (found at run time; scripts/setup.sh installs it). It meshes through
# common/ like psm and takes its springs from psm's dem-normal calibration; no deal.II.
add_library(psm_lammps_lib src/network.cpp src/run_lammps.cpp)
psm_export_headers(psm_lammps_lib PUBLIC adapters/lammps/src)
target_link_libraries(psm_lammps_lib PUBLIC psm_solver psm_cases psm_mesh psm_io)

add_executable(psm_lammps app/psm_lammps.cpp)
target_link_libraries(psm_lammps PRIVATE psm_lammps_lib)

if(NOT BUILD_TESTING)
  return()
endif()

add_executable(psm_lammps_tests tests/test_network.cpp)
target_link_libraries(psm_lammps_tests PRIVATE psm_lammps_lib GTest::gtest_main)
target_compile_definitions(psm_lammps_tests PRIVATE PSM_CASES_DIR="${PROJECT_SOURCE_DIR}/cases"
                                                    PSM_LAMMPS_BINARY="$<TARGET_FILE:psm_lammps>")
add_dependencies(psm_lammps_tests psm_lammps)
gtest_discover_tests(psm_lammps_tests PROPERTIES LABELS "unit;lammps" DISCOVERY_TIMEOUT 60)

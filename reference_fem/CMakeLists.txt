# The deal.II FEM reference. Depends on common (case + mesh) and deal.II only; the particle
# solver never depends on it. Only this directory links deal.II.

# deal.II's headers and definitions, without its compiler flags: the project keeps C++20, its
# Release flags and its warnings (deal.II's own headers are included as system headers).
if(NOT TARGET ${DEAL_II_TARGET_RELEASE})
  include(${DEAL_II_TARGET_CONFIG})  # the imported deal.ii target with its link interface
endif()
add_library(psm_dealii INTERFACE)
target_include_directories(psm_dealii SYSTEM INTERFACE ${DEAL_II_INCLUDE_DIRS})
target_compile_definitions(psm_dealii INTERFACE ${DEAL_II_USER_DEFINITIONS}
                                                $<$<CONFIG:Debug>:${DEAL_II_USER_DEFINITIONS_DEBUG}>
                                                $<$<NOT:$<CONFIG:Debug>>:${DEAL_II_USER_DEFINITIONS_RELEASE}>)
target_link_libraries(psm_dealii INTERFACE ${DEAL_II_TARGET_RELEASE})

# The constitutive model has no deal.II: it compiles fast and is tested on its own.
add_library(psm_fem_material src/mohr_coulomb.cpp)
psm_export_headers(psm_fem_material PUBLIC FILES reference_fem/src/mohr_coulomb.h)

add_library(psm_reference_fem src/fem_problem.cpp src/fem_setup.cpp src/fem_elastic.cpp src/fem_elastic_high.cpp
                    src/fem_elastic_lagrange.cpp
                    src/fem_plasticity.cpp src/fem_sla.cpp src/fem_output.cpp src/fem_distributed.cpp
                    src/fem_mpi.cpp)
psm_export_headers(psm_reference_fem PUBLIC reference_fem/src EXCLUDE reference_fem/src/mohr_coulomb.h reference_fem/src/lagrange_triangle.h)
target_link_libraries(psm_reference_fem PUBLIC psm_fem_material psm_fem_lagrange psm_cases psm_cli psm_measure psm_mesh psm_io psm_model PRIVATE psm_dealii)

# The program psm_fem (the library above is psm_reference_fem, named after its folder).
add_executable(psm_fem app/psm_fem.cpp)
target_link_libraries(psm_fem PRIVATE psm_reference_fem psm_dealii)

if(NOT BUILD_TESTING)
  return()
endif()

add_executable(psm_fem_material_tests tests/test_mohr_coulomb.cpp)
target_link_libraries(psm_fem_material_tests PRIVATE psm_fem_material GTest::gtest_main)
gtest_discover_tests(psm_fem_material_tests PROPERTIES LABELS "unit")

# Our own Lagrange triangle (fem.degree 3; checked against deal.II's P2): no deal.II either.
add_library(psm_fem_lagrange src/lagrange_triangle.cpp)
psm_export_headers(psm_fem_lagrange PUBLIC FILES reference_fem/src/lagrange_triangle.h)
target_link_libraries(psm_fem_lagrange PUBLIC psm_mesh)

add_executable(psm_fem_lagrange_tests tests/test_lagrange_triangle.cpp)
target_link_libraries(psm_fem_lagrange_tests PRIVATE psm_fem_lagrange GTest::gtest_main)
gtest_discover_tests(psm_fem_lagrange_tests PROPERTIES LABELS "unit")

# FEM tests (quick ones "unit", long ones "full"); MPI where Trilinos needs it (fem_mpi.h).
add_executable(psm_fem_tests tests/fem_test_main.cpp tests/test_elasticity.cpp tests/test_high_order.cpp
                             tests/test_failure.cpp)
target_link_libraries(psm_fem_tests PRIVATE psm_reference_fem psm_dealii GTest::gtest)
target_compile_definitions(psm_fem_tests PRIVATE PSM_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
gtest_discover_tests(psm_fem_tests TEST_FILTER "-*Full*" PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)
gtest_discover_tests(psm_fem_tests TEST_FILTER "*Full*" TEST_SUFFIX ".full" PROPERTIES LABELS "full" DISCOVERY_TIMEOUT 60)

# psm_fem on 1, 2 and 4 MPI ranks (oversubscribed on a small machine), as a user runs it.
find_program(PSM_MPIEXEC NAMES mpirun mpiexec)
if(PSM_MPIEXEC)
  add_executable(psm_fem_mpi_tests tests/test_mpi.cpp)
  target_link_libraries(psm_fem_mpi_tests PRIVATE GTest::gtest_main)
  psm_export_headers(psm_fem_mpi_tests PRIVATE reference_fem/tests common/tests)
  add_dependencies(psm_fem_mpi_tests psm_fem)
  target_compile_definitions(psm_fem_mpi_tests PRIVATE
    PSM_CASES_DIR="${PROJECT_SOURCE_DIR}/cases" PSM_FEM_BINARY="$<TARGET_FILE:psm_fem>"
    PSM_MPIEXEC="${PSM_MPIEXEC}" PSM_MPIEXEC_FLAGS="--allow-run-as-root --oversubscribe"
    PSM_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/mpi")
  # Open MPI's ob1 messaging: no probing for network transports at each start (0.2 s a rank).
  gtest_discover_tests(psm_fem_mpi_tests PROPERTIES LABELS "unit" TIMEOUT 120
                       ENVIRONMENT "OMPI_MCA_pml=ob1")
else()
  message(WARNING "mpirun not found: the MPI tests of psm_fem are left out (scripts/setup.sh)")
endif()

# The cross-check: both executables on the same case files, field.csv compared.
if(TARGET psm)
  add_executable(psm_fem_crosscheck_tests tests/fem_test_main.cpp tests/test_crosscheck.cpp
                                          tests/test_results_both.cpp)
  target_link_libraries(psm_fem_crosscheck_tests PRIVATE psm_reference_fem psm_dealii GTest::gtest)
  psm_export_headers(psm_fem_crosscheck_tests PRIVATE reference_fem/tests common/tests)
  add_dependencies(psm_fem_crosscheck_tests psm psm_fem)
  target_compile_definitions(psm_fem_crosscheck_tests PRIVATE
    PSM_CASES_DIR="${PROJECT_SOURCE_DIR}/cases" PSM_BINARY="$<TARGET_FILE:psm>"
    PSM_FEM_BINARY="$<TARGET_FILE:psm_fem>" PSM_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/crosscheck")
  gtest_discover_tests(psm_fem_crosscheck_tests PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)
endif()

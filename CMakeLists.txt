cmake_minimum_required(VERSION 3.20)
# A build folder configured before BUILD_TESTING meant anything here holds CGAL's OFF for it:
# turned on once (docs/architecture.md), so that its tests do not vanish. A new folder keeps
# whatever -DBUILD_TESTING says.
if(DEFINED CACHE{psmbench_BINARY_DIR} AND NOT DEFINED CACHE{PSM_BUILD_TESTING_MIGRATED})
  set(BUILD_TESTING ON CACHE BOOL "Build the testing tree." FORCE)
endif()
set(PSM_BUILD_TESTING_MIGRATED ON CACHE INTERNAL "BUILD_TESTING is the project's option")
project(psmbench VERSION 0.1.0 LANGUAGES CXX)

# psmbench: a verification-first benchmark suite for the particle-spring method of
# Feng, Liu, Lin and Li (2022). Dependency direction (one way):
#   common (case + mesh)  <-  solver (particle-spring)  <-  verification
#   common                <-  reference_fem (deal.II)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PSM_NATIVE "Compile for the build machine's CPU (-march=native); off keeps results portable" OFF)
option(PSM_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(PSM_BUILD_BENCHMARKS "Build the Google Benchmark targets (psm_bench; not needed by the tests)" OFF)
option(PSM_BUILD_FEM "Build the deal.II FEM reference (reference_fem/)" ON)
option(PSM_FUZZ "Build the libFuzzer targets (needs clang; implies ASan + UBSan)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# Round-off must not depend on the compiler's choice of fused multiply-adds: the same seed
# gives the same particles and the same curves on every machine.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
if(PSM_NATIVE)
  add_compile_options(-march=native)
endif()
if(PSM_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(PSM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# The tests (and GoogleTest) only with BUILD_TESTING (CTest's option, on by default): each
# directory declares its libraries and programs first and returns before its tests without it.
# Before find_package(CGAL), whose CGAL_add_test.cmake declares the same option with OFF.
include(CTest)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
include(GNUInstallDirs)

include(cmake/psm_headers.cmake)
add_subdirectory(common)
add_subdirectory(solver)
# Outside solvers through adapters of the project (docs/solver-contract.md): LAMMPS.
add_subdirectory(adapters/lammps)
add_subdirectory(verification)
# The FEM reference: the only part that links deal.II (the Debian package, 9.4). Required unless
# PSM_BUILD_FEM=OFF (scripts/setup.sh installs it), so that its tests never vanish silently.
if(PSM_BUILD_FEM)
  find_package(deal.II 9.4 QUIET HINTS /usr/share/cmake/deal.II)
  if(NOT deal.II_FOUND)
    message(FATAL_ERROR "deal.II 9.4 not found: run scripts/setup.sh (libdeal.ii-dev), or "
                        "configure with -DPSM_BUILD_FEM=OFF to build without reference_fem/")
  endif()
  add_subdirectory(reference_fem)
  add_dependencies(psm_verify psm_fem)  # the checks run it
endif()

# `cmake --install build --prefix P`: the three solver programs in P/bin, the case catalogue and
# the docs in P/share/psmbench. psm_verify is not installed: it is the harness of a checkout (its
# registry runs the build tree's solvers, its checks and baselines are the source tree's).
install(TARGETS psm psm_lammps RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(PSM_BUILD_FEM)
  install(TARGETS psm_fem RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(DIRECTORY cases docs DESTINATION ${CMAKE_INSTALL_DATADIR}/psmbench)
if(BUILD_TESTING)
  # The installed programs run an installed case (a prefix in the build tree).
  add_test(NAME install.runs
           COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DPREFIX=${CMAKE_BINARY_DIR}/install-test
                   -DFEM=${PSM_BUILD_FEM} -P ${PROJECT_SOURCE_DIR}/cmake/install_test.cmake)
  set_tests_properties(install.runs PROPERTIES LABELS "unit")
  # The dependency direction of docs/architecture.md: every include of the tree, and the check
  # itself failing on a tree that breaks it.
  add_test(NAME layering.includes COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_layering.sh)
  add_test(NAME layering.catches COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_layering_test.sh)
  set_tests_properties(layering.includes layering.catches PROPERTIES LABELS "unit")
  # Every source formatted by the committed .clang-format (clang-format 14).
  add_test(NAME format.clang-format COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_format.sh)
  set_tests_properties(format.clang-format PROPERTIES LABELS "unit")
endif()

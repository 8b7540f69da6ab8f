// main() of the FEM tests: one process; MPI initialised where Trilinos needs it (fem_mpi.h).
#include "reference_fem/src/fem_mpi.h"

#include <gtest/gtest.h>

int main(int argc, char** argv) {
  const psm::reference_fem::mpi::Session mpi(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

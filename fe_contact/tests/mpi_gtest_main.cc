// main() of the fe_contact tests: MPI and PETSc initialised as in fe_contact itself (the
// default linear solver, MUMPS through PETSc, needs it).
#include <deal.II/base/mpi.h>
#include <gtest/gtest.h>

int main(int argc, char** argv) {
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

#include "madem_fe/linear_solver.h"

#include <deal.II/lac/sparse_direct.h>
#include <petscksp.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "madem/error.hpp"

namespace madem::fe {

namespace {

class UmfpackSolver final : public LinearSolver {
 public:
  void factorize(const dealii::SparseMatrix<double>& m) override { solver_.factorize(m); }
  void solve(dealii::Vector<double>& x) override { solver_.solve(x); }

 private:
  dealii::SparseDirectUMFPACK solver_;
};

void check(PetscErrorCode code, const char* what) {
  if (code != 0) throw Error(std::string("fe_contact: PETSc error ") + std::to_string(static_cast<int>(code)) + " in " + what);
}

// The matrix is copied into a sequential AIJ matrix (same pattern every time) and factorised by
// MUMPS at the first solve after each copy.
class PetscMumpsSolver final : public LinearSolver {
 public:
  PetscMumpsSolver() {
    PetscBool initialised = PETSC_FALSE;
    check(PetscInitialized(&initialised), "PetscInitialized");
    if (!initialised) throw Error("fe_contact: linear solver petsc_mumps needs PETSc initialised (run through fe_contact)");
  }
  ~PetscMumpsSolver() override {
    if (ksp_) KSPDestroy(&ksp_);
    if (matrix_) MatDestroy(&matrix_);
  }
  void factorize(const dealii::SparseMatrix<double>& m) override {
    const auto n = static_cast<PetscInt>(m.m());
    if (!matrix_) {
      std::vector<PetscInt> nnz(n);
      for (PetscInt i = 0; i < n; ++i) nnz[i] = static_cast<PetscInt>(m.get_row_length(i));
      check(MatCreateSeqAIJ(PETSC_COMM_SELF, n, n, 0, nnz.data(), &matrix_), "MatCreateSeqAIJ");
      check(KSPCreate(PETSC_COMM_SELF, &ksp_), "KSPCreate");
      check(KSPSetType(ksp_, KSPPREONLY), "KSPSetType");
      PC pc;
      check(KSPGetPC(ksp_, &pc), "KSPGetPC");
      check(PCSetType(pc, PCLU), "PCSetType");
      check(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS), "PCFactorSetMatSolverType");
      n_ = n;
    } else {
      check(MatZeroEntries(matrix_), "MatZeroEntries");
    }
    std::vector<PetscInt> cols;
    std::vector<PetscScalar> values;
    for (PetscInt i = 0; i < n; ++i) {
      cols.clear();
      values.clear();
      for (auto e = m.begin(i); e != m.end(i); ++e) {
        cols.push_back(static_cast<PetscInt>(e->column()));
        values.push_back(e->value());
      }
      check(MatSetValues(matrix_, 1, &i, static_cast<PetscInt>(cols.size()), cols.data(), values.data(), INSERT_VALUES),
            "MatSetValues");
    }
    check(MatAssemblyBegin(matrix_, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
    check(MatAssemblyEnd(matrix_, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
    check(KSPSetOperators(ksp_, matrix_, matrix_), "KSPSetOperators");
    check(KSPSetUp(ksp_), "KSPSetUp (MUMPS factorisation)");
  }
  void solve(dealii::Vector<double>& x) override {
    AssertThrow(static_cast<PetscInt>(x.size()) == n_, dealii::ExcMessage("petsc_mumps: vector size differs from the matrix"));
    Vec b, y;
    std::vector<PetscScalar> out(x.size());
    check(VecCreateSeqWithArray(PETSC_COMM_SELF, 1, n_, x.begin(), &b), "VecCreateSeqWithArray");
    check(VecCreateSeqWithArray(PETSC_COMM_SELF, 1, n_, out.data(), &y), "VecCreateSeqWithArray");
    const PetscErrorCode code = KSPSolve(ksp_, b, y);
    VecDestroy(&b);
    VecDestroy(&y);
    check(code, "KSPSolve");
    KSPConvergedReason reason;
    check(KSPGetConvergedReason(ksp_, &reason), "KSPGetConvergedReason");
    if (reason < 0)  // e.g. a zero pivot: end the run with a message, as a singular UMFPACK factorisation does
      throw Error("fe_contact: MUMPS solve failed (KSP reason " + std::to_string(static_cast<int>(reason)) + ")");
    std::copy(out.begin(), out.end(), x.begin());
  }

 private:
  Mat matrix_ = nullptr;
  KSP ksp_ = nullptr;
  PetscInt n_ = 0;
};

using Factory = std::unique_ptr<LinearSolver> (*)();
const std::vector<std::pair<std::string, Factory>>& registry() {
  static const std::vector<std::pair<std::string, Factory>> r{
      {"umfpack", [] { return std::unique_ptr<LinearSolver>(std::make_unique<UmfpackSolver>()); }},
      {"petsc_mumps", [] { return std::unique_ptr<LinearSolver>(std::make_unique<PetscMumpsSolver>()); }}};
  return r;
}

}  // namespace

const std::vector<std::string>& linear_solver_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& [name, make] : registry()) n.push_back(name);
    return n;
  }();
  return names;
}

std::unique_ptr<LinearSolver> make_linear_solver(const std::string& name) {
  for (const auto& [n, make] : registry())
    if (n == name) return make();
  throw Error("fe_contact: unknown linear solver '" + name + "'");
}

}  // namespace madem::fe

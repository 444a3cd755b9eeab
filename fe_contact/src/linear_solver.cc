#include "madem_fe/linear_solver.h"

#include <deal.II/lac/sparse_direct.h>
#include <petscksp.h>

#include <link.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "madem/error.hpp"
#include "madem/named_registry.hpp"

namespace madem::fe {

namespace {

class UmfpackSolver final : public LinearSolver {
 public:
  void factorize(const dealii::SparseMatrix<double>& m, const RowPartition&) override { solver_.factorize(m); }
  void solve(dealii::Vector<double>& x) override { solver_.solve(x); }

 private:
  dealii::SparseDirectUMFPACK solver_;
};

void check(PetscErrorCode code, const char* what) {
  if (code != 0) throw Error(std::string("fe_contact: PETSc error ") + std::to_string(static_cast<int>(code)) + " in " + what);
}

int comm_size(MPI_Comm comm) {
  int n = 1;
  MPI_Comm_size(comm, &n);
  return n;
}

// Each process adds its contributed rows of its partial matrix into one AIJ matrix (sequential
// on one process, MPIAIJ with the partition's row ownership on several; every entry of the
// sparsity pattern is added, zeros included, so the pattern is the same every time), which
// MUMPS factorises at KSPSetUp (on several processes each factorises all of it, see create())
// as L D Lᵀ (PCCHOLESKY on a matrix flagged symmetric: MUMPS
// SYM = 2, general symmetric with 2×2 pivots, so the indefinite tangent of the unstable
// branches is fine). The tangent is symmetric by construction (hyperelastic material and a
// conservative body force); the first factorisation checks it to 1e-12 of the largest entry.
// Against LU: 14 % less wall time per radius, paths equal to 5e-12.
class PetscMumpsSolver final : public LinearSolver {
 public:
  explicit PetscMumpsSolver(MPI_Comm comm) : comm_(comm) {
    PetscBool initialised = PETSC_FALSE;
    check(PetscInitialized(&initialised), "PetscInitialized");
    if (!initialised) throw Error("fe_contact: linear solver petsc_mumps needs PETSc initialised (run through fe_contact)");
  }
  ~PetscMumpsSolver() override {
    if (ksp_) KSPDestroy(&ksp_);
    if (matrix_) MatDestroy(&matrix_);
  }
  void factorize(const dealii::SparseMatrix<double>& m, const RowPartition& rows) override {
    if (!matrix_) create(m, rows);
    if (!value_slot_.empty()) copy_values(m);
    else add_rows(m, rows);
    check(KSPSetOperators(ksp_, matrix_, matrix_), "KSPSetOperators");
    check(KSPSetUp(ksp_), "KSPSetUp (MUMPS factorisation)");
  }
  void solve(dealii::Vector<double>& x) override {
    AssertThrow(static_cast<PetscInt>(x.size()) == n_, dealii::ExcMessage("petsc_mumps: vector size differs from the matrix"));
    Vec b, y;
    std::vector<PetscScalar> out(static_cast<std::size_t>(n_local_));
    PetscScalar* mine = x.begin() + first_;
    if (serial_) {
      check(VecCreateSeqWithArray(PETSC_COMM_SELF, 1, n_, mine, &b), "VecCreateSeqWithArray");
      check(VecCreateSeqWithArray(PETSC_COMM_SELF, 1, n_, out.data(), &y), "VecCreateSeqWithArray");
    } else {
      check(VecCreateMPIWithArray(comm_, 1, n_local_, n_, mine, &b), "VecCreateMPIWithArray");
      check(VecCreateMPIWithArray(comm_, 1, n_local_, n_, out.data(), &y), "VecCreateMPIWithArray");
    }
    const PetscErrorCode code = KSPSolve(ksp_, b, y);
    VecDestroy(&b);
    VecDestroy(&y);
    check(code, "KSPSolve");
    KSPConvergedReason reason;
    check(KSPGetConvergedReason(ksp_, &reason), "KSPGetConvergedReason");
    if (reason < 0)  // e.g. a zero pivot: end the run with a message, as a singular UMFPACK factorisation does
      throw Error("fe_contact: MUMPS solve failed (KSP reason " + std::to_string(static_cast<int>(reason)) + ")");
    if (serial_) {
      std::copy(out.begin(), out.end(), x.begin());
      return;
    }
    // every process gets the whole solution (the same bits everywhere)
    MPI_Allgatherv(out.data(), static_cast<int>(n_local_), MPI_DOUBLE, x.begin(), counts_.data(), offsets_.data(),
                   MPI_DOUBLE, comm_);
  }

 private:
  // Each process adds its contributed rows; the first time also checks the symmetry and, on one
  // process, makes the slot map for the later copies.
  void add_rows(const dealii::SparseMatrix<double>& m, const RowPartition& rows) {
    if (symmetry_checked_) check(MatZeroEntries(matrix_), "MatZeroEntries");  // assembled before
    std::vector<PetscInt> cols;
    std::vector<PetscScalar> values;
    for (const auto row : rows.contributed) {
      cols.clear();
      values.clear();
      for (auto e = m.begin(row); e != m.end(row); ++e) {
        cols.push_back(static_cast<PetscInt>(e->column()));
        values.push_back(e->value());
      }
      const auto i = static_cast<PetscInt>(row);
      check(MatSetValues(matrix_, 1, &i, static_cast<PetscInt>(cols.size()), cols.data(), values.data(), ADD_VALUES),
            "MatSetValues");
    }
    check(MatAssemblyBegin(matrix_, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
    check(MatAssemblyEnd(matrix_, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
    if (symmetry_checked_) return;
    // the assembly is symmetric up to the round-off of the hanging-node condensation
    PetscBool symmetric = PETSC_FALSE;
    PetscReal largest = 0.0;
    check(MatNorm(matrix_, NORM_MAX, &largest), "MatNorm");
    check(MatIsSymmetric(matrix_, 1e-12 * largest, &symmetric), "MatIsSymmetric");
    if (!symmetric) throw Error("petsc_mumps: the tangent is not symmetric (LDL^T factorisation needs it)");
    check(MatSetOption(matrix_, MAT_SYMMETRIC, PETSC_TRUE), "MatSetOption");
    check(MatSetOption(matrix_, MAT_SYMMETRY_ETERNAL, PETSC_TRUE), "MatSetOption");
    symmetry_checked_ = true;
    if (serial_) map_value_slots(m);
  }

  // One process, from the second factorisation on: the AIJ matrix has exactly the entries of
  // deal.II's pattern (the first factorisation inserted all of them), so its values are written
  // straight into PETSc's value array through a slot map made once (deal.II keeps the diagonal
  // first in a row, PETSc sorts by column) instead of MatSetValues' per-row column search.
  // 0.0 + v is what ADD_VALUES onto a zeroed entry stores (a −0 becomes +0): the same bits.
  void map_value_slots(const dealii::SparseMatrix<double>& m) {
    const PetscInt* ia = nullptr;
    const PetscInt* ja = nullptr;
    PetscInt n = 0;
    PetscBool done = PETSC_FALSE;
    check(MatGetRowIJ(matrix_, 0, PETSC_FALSE, PETSC_FALSE, &n, &ia, &ja, &done), "MatGetRowIJ");
    if (!done || n != n_) throw Error("petsc_mumps: cannot read the AIJ structure");
    std::vector<PetscInt> slots;
    slots.reserve(m.n_nonzero_elements());
    for (PetscInt row = 0; row < n_; ++row)
      for (auto e = m.begin(row); e != m.end(row); ++e) {
        const auto col = static_cast<PetscInt>(e->column());
        const PetscInt* at = std::lower_bound(ja + ia[row], ja + ia[row + 1], col);
        if (at == ja + ia[row + 1] || *at != col) throw Error("petsc_mumps: AIJ structure differs from the pattern");
        slots.push_back(static_cast<PetscInt>(at - ja));
      }
    const PetscInt stored = ia[n_];
    check(MatRestoreRowIJ(matrix_, 0, PETSC_FALSE, PETSC_FALSE, &n, &ia, &ja, &done), "MatRestoreRowIJ");
    // every AIJ entry must come from the pattern (else a stale value would survive)
    if (static_cast<PetscInt>(slots.size()) != stored) throw Error("petsc_mumps: AIJ structure differs from the pattern");
    value_slot_ = std::move(slots);
  }
  void copy_values(const dealii::SparseMatrix<double>& m) {
    if (m.n_nonzero_elements() != value_slot_.size()) throw Error("petsc_mumps: the tangent's pattern changed");
    PetscScalar* values = nullptr;
    check(MatSeqAIJGetArray(matrix_, &values), "MatSeqAIJGetArray");
    const PetscInt* slot = value_slot_.data();
    for (auto e = m.begin(); e != m.end(); ++e) values[*slot++] = 0.0 + e->value();  // storage order, as mapped
    check(MatSeqAIJRestoreArray(matrix_, &values), "MatSeqAIJRestoreArray");  // marks the matrix changed
  }

  void create(const dealii::SparseMatrix<double>& m, const RowPartition& rows) {
    n_ = static_cast<PetscInt>(m.m());
    first_ = static_cast<PetscInt>(rows.first_owned);
    n_local_ = static_cast<PetscInt>(rows.n_owned);
    serial_ = comm_size(comm_) == 1;
    if (serial_ && n_local_ != n_) throw Error("petsc_mumps: one process must own every row");
    const PetscInt last = first_ + n_local_;
    std::vector<PetscInt> diagonal_block(static_cast<std::size_t>(n_local_), 0), off_block(diagonal_block);
    for (PetscInt i = first_; i < last; ++i)
      for (auto e = m.begin(i); e != m.end(i); ++e) {
        const auto j = static_cast<PetscInt>(e->column());
        ++(j >= first_ && j < last ? diagonal_block : off_block)[static_cast<std::size_t>(i - first_)];
      }
    check(MatCreateAIJ(comm_, n_local_, n_local_, n_, n_, 0, diagonal_block.data(), 0, off_block.data(), &matrix_),
          "MatCreateAIJ");
    check(KSPCreate(comm_, &ksp_), "KSPCreate");
    check(KSPSetType(ksp_, KSPPREONLY), "KSPSetType");
    PC pc;
    check(KSPGetPC(ksp_, &pc), "KSPGetPC");
    if (!serial_) {
      // Several processes: the matrix is assembled in parallel (each adds its cells' rows),
      // then every process factorises the whole of it with sequential MUMPS (PCREDUNDANT with
      // one process per sub-communicator) — distributed MUMPS gave results that differed from
      // run to run by ~1e-12 (its parallel factorisation schedules work dynamically), and it
      // did not factorise these 8–21 k dof systems faster than one process does.
      check(PCSetType(pc, PCREDUNDANT), "PCSetType");
      check(PCRedundantSetNumber(pc, static_cast<PetscInt>(comm_size(comm_))), "PCRedundantSetNumber");
      KSP inner;
      check(PCRedundantGetKSP(pc, &inner), "PCRedundantGetKSP");
      check(KSPSetType(inner, KSPPREONLY), "KSPSetType");
      check(KSPGetPC(inner, &pc), "KSPGetPC");
    }
    check(PCSetType(pc, PCCHOLESKY), "PCSetType");
    check(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS), "PCFactorSetMatSolverType");
    if (!serial_) {
      const int n_proc = comm_size(comm_);
      counts_.resize(static_cast<std::size_t>(n_proc));
      offsets_.resize(static_cast<std::size_t>(n_proc));
      const int mine[2] = {static_cast<int>(n_local_), static_cast<int>(first_)};
      std::vector<int> all(2 * static_cast<std::size_t>(n_proc));
      MPI_Allgather(mine, 2, MPI_INT, all.data(), 2, MPI_INT, comm_);
      for (int p = 0; p < n_proc; ++p) {
        counts_[static_cast<std::size_t>(p)] = all[2 * static_cast<std::size_t>(p)];
        offsets_[static_cast<std::size_t>(p)] = all[2 * static_cast<std::size_t>(p) + 1];
      }
    }
  }

  MPI_Comm comm_;
  Mat matrix_ = nullptr;
  KSP ksp_ = nullptr;
  PetscInt n_ = 0, first_ = 0, n_local_ = 0;
  bool serial_ = true, symmetry_checked_ = false;
  std::vector<int> counts_, offsets_;  // of every process's owned rows (several processes)
  std::vector<PetscInt> value_slot_;    // one process: AIJ value index of each pattern entry
};

using Factory = std::unique_ptr<LinearSolver> (*)(MPI_Comm);
const NamedRegistry<Factory>& registry() {
  static const NamedRegistry<Factory> r{"linear solver", {
      {"umfpack",
       [](MPI_Comm comm) {
         if (comm_size(comm) > 1)
           throw Error("fe_contact: linear solver umfpack is serial; one radius on several MPI processes needs petsc_mumps");
         return std::unique_ptr<LinearSolver>(std::make_unique<UmfpackSolver>());
       }},
      {"petsc_mumps", [](MPI_Comm comm) { return std::unique_ptr<LinearSolver>(std::make_unique<PetscMumpsSolver>(comm)); }}}};
  return r;
}

}  // namespace

const std::vector<std::string>& linear_solver_names() {
  static const std::vector<std::string> names = registry().names();
  return names;
}

RowPartition RowPartition::serial(const dealii::types::global_dof_index n) {
  RowPartition p;
  p.n_owned = n;
  p.contributed.resize(n);
  for (dealii::types::global_dof_index i = 0; i < n; ++i) p.contributed[i] = i;
  return p;
}

std::string loaded_blas_library() {
  std::string found;
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void* out) {
        const std::string path = info->dlpi_name ? info->dlpi_name : "";
        const std::string base = path.substr(path.find_last_of('/') + 1);
        if (base.rfind("libblas.so", 0) != 0 && base.rfind("libopenblas", 0) != 0) return 0;
        char* real = realpath(path.c_str(), nullptr);
        *static_cast<std::string*>(out) = real ? real : path;
        std::free(real);
        return 1;
      },
      &found);
  return found.empty() ? "unknown" : found;
}

std::unique_ptr<LinearSolver> make_linear_solver(const std::string& name, MPI_Comm comm) {
  if (const Factory* make = registry().find(name)) return (*make)(comm);
  throw Error("fe_contact: unknown linear solver '" + name + "' (known: " + registry().known() + ")");
}

}  // namespace madem::fe

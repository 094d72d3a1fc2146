// The SLEPc backend: a sparse Hermitian matrix as a row-distributed PETSc matrix, its lowest pairs
// by Krylov-Schur with shift-and-invert and MUMPS LU, the vectors gathered on every rank.
#include "cubemono/numeric/slepc_backend.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include <dmumps_c.h>
#include <slepceps.h>

#include "cubemono/numeric/shift_invert.h"

namespace cubemono {

namespace {

// PETSc reports through error codes; its own handler would print a trace. The library throws.
void check(PetscErrorCode code, const char* call) {
  if (code != 0) {
    const char* text = nullptr;
    PetscErrorMessage(code, &text, nullptr);
    throw std::runtime_error(std::string("SLEPc backend: ") + call + " failed (PETSc error " + std::to_string(code) +
                             (text ? ": " + std::string(text) : std::string()) + ")");
  }
}
#define CUBEMONO_PETSC(call) check((call), #call)

std::mutex session_mutex;
std::weak_ptr<const SlepcBackend> current;
bool finalized = false;

// A matrix, its eigensolver and a scatter of the whole vector to every rank.
class SlepcShiftInvert : public ExternalShiftInvert {
 public:
  SlepcShiftInvert(const SparseHermitian& h, double shift) : h_(h) {
    const PetscInt n = static_cast<PetscInt>(h.rows());
    PetscInt local = PETSC_DECIDE, total = n;
    CUBEMONO_PETSC(PetscSplitOwnership(PETSC_COMM_WORLD, &local, &total));
    PetscInt end = 0;
    CUBEMONO_PETSC(MPI_Scan(&local, &end, 1, MPIU_INT, MPI_SUM, PETSC_COMM_WORLD) == MPI_SUCCESS ? 0 : 1);
    const PetscInt begin = end - local;
    begin_ = begin;
    end_ = end;
    // h is stored whole (both triangles): its row j is the conjugate of its column j.
    std::vector<PetscInt> diagonal(static_cast<std::size_t>(local), 0), off(static_cast<std::size_t>(local), 0);
    for (PetscInt j = begin; j < end; ++j)
      for (SparseHermitian::InnerIterator it(h, j); it; ++it)
        ++(it.row() >= begin && it.row() < end ? diagonal : off)[static_cast<std::size_t>(j - begin)];
    CUBEMONO_PETSC(MatCreate(PETSC_COMM_WORLD, &a_));
    CUBEMONO_PETSC(MatSetSizes(a_, local, local, n, n));
    CUBEMONO_PETSC(MatSetType(a_, MATAIJ));
    CUBEMONO_PETSC(MatSeqAIJSetPreallocation(a_, 0, diagonal.data()));
    CUBEMONO_PETSC(MatMPIAIJSetPreallocation(a_, 0, diagonal.data(), 0, off.data()));
    std::vector<PetscInt> columns;
    std::vector<PetscScalar> values;
    for (PetscInt j = begin; j < end; ++j) {
      columns.clear();
      values.clear();
      for (SparseHermitian::InnerIterator it(h, j); it; ++it) {
        columns.push_back(static_cast<PetscInt>(it.row()));
        const std::complex<double> v = std::conj(it.value());
        values.emplace_back(v.real(), v.imag());
      }
      CUBEMONO_PETSC(MatSetValues(a_, 1, &j, static_cast<PetscInt>(columns.size()), columns.data(), values.data(), INSERT_VALUES));
    }
    CUBEMONO_PETSC(MatAssemblyBegin(a_, MAT_FINAL_ASSEMBLY));
    CUBEMONO_PETSC(MatAssemblyEnd(a_, MAT_FINAL_ASSEMBLY));
    CUBEMONO_PETSC(MatSetOption(a_, MAT_HERMITIAN, PETSC_TRUE));
    CUBEMONO_PETSC(EPSCreate(PETSC_COMM_WORLD, &eps_));
    CUBEMONO_PETSC(EPSSetOperators(eps_, a_, nullptr));
    CUBEMONO_PETSC(EPSSetProblemType(eps_, EPS_HEP));
    CUBEMONO_PETSC(EPSSetType(eps_, EPSKRYLOVSCHUR));
    // The shift lies below the spectrum: the eigenvalues nearest it are the lowest, in ascending order.
    CUBEMONO_PETSC(EPSSetWhichEigenpairs(eps_, EPS_TARGET_MAGNITUDE));
    CUBEMONO_PETSC(EPSSetTarget(eps_, PetscScalar(shift)));
    ST st;
    KSP ksp;
    PC pc;
    CUBEMONO_PETSC(EPSGetST(eps_, &st));
    CUBEMONO_PETSC(STSetType(st, STSINVERT));
    CUBEMONO_PETSC(STGetKSP(st, &ksp));
    CUBEMONO_PETSC(KSPSetType(ksp, KSPPREONLY));
    CUBEMONO_PETSC(KSPGetPC(ksp, &pc));
    CUBEMONO_PETSC(PCSetType(pc, PCLU));
    CUBEMONO_PETSC(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
    CUBEMONO_PETSC(EPSSetFromOptions(eps_));
    CUBEMONO_PETSC(MatCreateVecs(a_, &x_, nullptr));
    CUBEMONO_PETSC(VecScatterCreateToAll(x_, &gather_, &whole_));
  }

  ~SlepcShiftInvert() override {
    // Collective, in the same order on every rank (the solver destroys its sectors in order).
    VecScatterDestroy(&gather_);
    VecDestroy(&whole_);
    VecDestroy(&x_);
    EPSDestroy(&eps_);
    MatDestroy(&a_);
  }

  // Sylvester's count through the real symmetric embedding E = [[Re H, -Im H], [Im H, Re H]] - tau:
  // (x, y) -> (x + i y) maps it onto H - tau, so its eigenvalues are those of H - tau, each twice.
  // MUMPS's real LDL^T (SYM = 2, with 1x1 and 2x2 pivots, the matrix entered distributed as this
  // rank's rows of H) counts its negative pivots in INFOG(12), which by Sylvester's law are E's
  // negative eigenvalues: twice H's below tau. (Complex MUMPS does not count the signs of its
  // pivots, and there is no Hermitian LDL^H in it.) ICNTL(13) = 1 keeps the root front out of
  // ScaLAPACK, whose pivots are not counted.
  long count_below(double tau) override {
    const MUMPS_INT n = static_cast<MUMPS_INT>(h_.rows());
    std::vector<MUMPS_INT> rows, columns;
    std::vector<double> values;
    auto add = [&](MUMPS_INT i, MUMPS_INT j, double v) {  // 0-based, upper triangle
      rows.push_back(i + 1);
      columns.push_back(j + 1);
      values.push_back(v);
    };
    for (PetscInt j = begin_; j < end_; ++j) {
      bool diagonal = false;
      for (SparseHermitian::InnerIterator it(h_, j); it; ++it) {
        const MUMPS_INT i = static_cast<MUMPS_INT>(it.row()), r = static_cast<MUMPS_INT>(j);
        const std::complex<double> v = std::conj(it.value());  // H(j, i)
        const double a = v.real() - (i == r ? tau : 0.0), b = v.imag();
        diagonal = diagonal || i == r;
        if (i >= r) {
          add(r, i, a);          // Re block, row j
          add(r + n, i + n, a);  // Re block, row j + N
        }
        add(r, i + n, -b);  // -Im block, row j (its transpose, Im H(i, j) at (i + N, j), is the lower triangle)
      }
      if (!diagonal) {
        add(static_cast<MUMPS_INT>(j), static_cast<MUMPS_INT>(j), -tau);
        add(static_cast<MUMPS_INT>(j) + n, static_cast<MUMPS_INT>(j) + n, -tau);
      }
    }
    DMUMPS_STRUC_C id{};
    id.job = -1;
    id.par = 1;
    id.sym = 2;
    id.comm_fortran = static_cast<MUMPS_INT>(MPI_Comm_c2f(PETSC_COMM_WORLD));
    dmumps_c(&id);
    if (id.infog[0] < 0) return -1;
    id.icntl[0] = -1;  // no messages
    id.icntl[1] = -1;
    id.icntl[2] = -1;
    id.icntl[3] = 0;
    id.icntl[12] = 1;  // ICNTL(13)
    id.icntl[17] = 3;  // ICNTL(18): distributed entry
    id.n = 2 * n;
    id.nnz_loc = static_cast<MUMPS_INT8>(values.size());
    id.irn_loc = rows.data();
    id.jcn_loc = columns.data();
    id.a_loc = values.data();
    long count = -1;
    for (int attempt = 0; attempt < 3; ++attempt) {
      id.job = 4;  // analysis and factorization
      dmumps_c(&id);
      if (id.infog[0] == -9 || id.infog[0] == -8) {  // workspace too small: more room, again
        id.icntl[13] += 50;                          // ICNTL(14), percent
        continue;
      }
      if (id.infog[0] >= 0 && id.infog[11] % 2 == 0) count = id.infog[11] / 2;
      break;
    }
    id.job = -2;
    dmumps_c(&id);
    return count;
  }

  EigenResult lowest(std::size_t k, EigenResult r) override {
    const std::size_t n = static_cast<std::size_t>(h_.rows());
    // One more than asked: the first value past the returned ones, converged, ends their cluster.
    std::size_t nev = std::min(n, k + 1);
    double tolerance = 1e-13;  // relative to |lambda|; the residuals are checked again below
    for (int attempt = 0; attempt < 8; ++attempt) {
      CUBEMONO_PETSC(EPSSetDimensions(eps_, static_cast<PetscInt>(nev), PETSC_DEFAULT, PETSC_DEFAULT));
      CUBEMONO_PETSC(EPSSetTolerances(eps_, tolerance, 10000));
      CUBEMONO_PETSC(EPSSolve(eps_));
      PetscInt converged = 0, iterations = 0;
      CUBEMONO_PETSC(EPSGetConverged(eps_, &converged));
      CUBEMONO_PETSC(EPSGetIterationNumber(eps_, &iterations));
      r.iterations += static_cast<std::size_t>(iterations);
      const std::size_t c = std::min<std::size_t>(static_cast<std::size_t>(converged), n);
      if (c < nev) {
        r.status = SolverStatus::NotConverged;
        r.detail = "SLEPc Krylov-Schur converged " + std::to_string(c) + " of the " + std::to_string(nev) + " pairs asked for";
        return r;
      }
      std::vector<double> value(c);
      for (std::size_t i = 0; i < c; ++i) {
        PetscScalar lambda;
        CUBEMONO_PETSC(EPSGetEigenvalue(eps_, static_cast<PetscInt>(i), &lambda, nullptr));
        value[i] = PetscRealPart(lambda);
      }
      std::vector<std::size_t> order(c);
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return value[x] < value[y]; });
      Eigen::VectorXd sorted(static_cast<Eigen::Index>(c));
      for (std::size_t i = 0; i < c; ++i) sorted[static_cast<Eigen::Index>(i)] = value[order[i]];
      const std::size_t kk = detail::extend_cluster(sorted, std::min(k, c), r.cluster_tolerance);
      if (kk == c && c < n) {  // the last cluster may go on past the pairs converged: ask for more
        nev = std::min(n, 2 * nev);
        continue;
      }
      r.values = sorted.head(static_cast<Eigen::Index>(kk));
      r.vectors.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(kk));
      r.residuals.resize(static_cast<Eigen::Index>(kk));
      for (std::size_t i = 0; i < kk; ++i) {
        CUBEMONO_PETSC(EPSGetEigenvector(eps_, static_cast<PetscInt>(order[i]), x_, nullptr));
        CUBEMONO_PETSC(VecScatterBegin(gather_, x_, whole_, INSERT_VALUES, SCATTER_FORWARD));
        CUBEMONO_PETSC(VecScatterEnd(gather_, x_, whole_, INSERT_VALUES, SCATTER_FORWARD));
        const PetscScalar* data = nullptr;
        CUBEMONO_PETSC(VecGetArrayRead(whole_, &data));
        for (std::size_t j = 0; j < n; ++j)
          r.vectors(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(i)) = {PetscRealPart(data[j]), PetscImaginaryPart(data[j])};
        CUBEMONO_PETSC(VecRestoreArrayRead(whole_, &data));
        r.vectors.col(static_cast<Eigen::Index>(i)).normalize();
        const auto v = r.vectors.col(static_cast<Eigen::Index>(i));
        r.residuals[static_cast<Eigen::Index>(i)] = (h_ * v - r.values[static_cast<Eigen::Index>(i)] * v).norm();
      }
      r.next_value = kk < c ? sorted[static_cast<Eigen::Index>(kk)] : std::numeric_limits<double>::infinity();
      const double worst = kk > 0 ? r.residuals.maxCoeff() : 0.0;
      if (worst > r.residual_tolerance && tolerance > 1e-15) {  // tighter once, then report
        tolerance = 1e-15;
        continue;
      }
      r.block_size = 1;
      r.status = worst <= r.residual_tolerance ? SolverStatus::Converged : SolverStatus::NotConverged;
      r.detail = r.status == SolverStatus::Converged
                     ? "SLEPc Krylov-Schur, shift-and-invert"
                     : "SLEPc's pairs miss the residual target: " + detail::scientific(worst) + " > " + detail::scientific(r.residual_tolerance);
      return r;
    }
    r.status = SolverStatus::NotConverged;
    r.detail = "SLEPc: the last cluster did not end within the pairs asked for";
    return r;
  }

 private:
  const SparseHermitian& h_;
  PetscInt begin_ = 0, end_ = 0;  // this rank's rows
  Mat a_ = nullptr;
  EPS eps_ = nullptr;
  Vec x_ = nullptr, whole_ = nullptr;
  VecScatter gather_ = nullptr;
};

}  // namespace

SlepcBackend::SlepcBackend() {
  // No command line: cubemono's own options are not PETSc's (PETSC_OPTIONS still applies).
  CUBEMONO_PETSC(SlepcInitialize(nullptr, nullptr, nullptr, nullptr));
  CUBEMONO_PETSC(PetscPushErrorHandler(PetscReturnErrorHandler, nullptr));
  CUBEMONO_PETSC(MPI_Comm_rank(PETSC_COMM_WORLD, &rank_));
  CUBEMONO_PETSC(MPI_Comm_size(PETSC_COMM_WORLD, &size_));
}

SlepcBackend::~SlepcBackend() {
  SlepcFinalize();
  finalized = true;
}

std::shared_ptr<const SlepcBackend> SlepcBackend::session() {
  const std::lock_guard<std::mutex> lock(session_mutex);
  if (auto s = current.lock()) return s;
  if (finalized) throw std::runtime_error("SLEPc backend: the session was finalized (MPI starts once per process)");
  std::shared_ptr<const SlepcBackend> s(new SlepcBackend());
  current = s;
  return s;
}

std::unique_ptr<ExternalShiftInvert> SlepcBackend::prepare(const SparseHermitian& h, double shift) const {
  return std::make_unique<SlepcShiftInvert>(h, shift);
}

std::string SlepcBackend::count_name() const { return "MUMPS's real LDL^T of the 2N embedding"; }

std::string SlepcBackend::name() const {
  return "SLEPc Krylov-Schur, shift-and-invert, MUMPS LU, on " + std::to_string(size_) + " MPI rank" + (size_ == 1 ? "" : "s");
}

}  // namespace cubemono

// The plug-in's entry point (the command line opens this module with dlopen and looks this name
// up): the session and its rank, or the reason it did not start. C linkage for an unmangled
// name; the arguments are C++ objects of the same build, which made both sides.
extern "C" __attribute__((visibility("default"))) int cubemono_slepc_session(
    std::shared_ptr<const cubemono::ExternalEigensolver>* session, int* rank, std::string* error) noexcept {
  try {
    auto s = cubemono::SlepcBackend::session();
    *rank = s->rank();
    *session = std::move(s);
    return 0;
  } catch (const std::exception& e) {
    *error = e.what();
    return 1;
  }
}

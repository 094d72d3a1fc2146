#pragma once
/// \file slepc_backend.h
/// The SLEPc/PETSc backend of the eigensolver (EigenOptions::external), for problems past one
/// machine's cores or memory: each sparse solve (a symmetry sector's B^* H B, or H itself) is a
/// matrix distributed by rows over the MPI ranks of PETSC_COMM_WORLD, solved by SLEPc's
/// Krylov-Schur with shift-and-invert at the solver's shift sigma (below the spectrum, so the
/// lowest eigenvalues are the largest of (H - sigma)^-1), each solve with MUMPS's distributed LU.
///
/// What is distributed: the factor and the Krylov basis. What is not: every rank builds the
/// whole H, its sectors and their matrices (a few hundred MB at N_d = 640; the factor is most of
/// the memory), and the converged vectors are gathered on every rank, so that everything after the
/// solve (residuals, multiplets, labels) is the same computation, with the same result, on every
/// rank; rank 0 reports.
///
/// Sylvester's count: complex MUMPS neither factors Hermitian matrices as LDL^H nor counts the
/// signs of its pivots, so the count is made on the real symmetric embedding of H - tau (2N rows,
/// each eigenvalue twice) by MUMPS's real LDL^T over the same ranks. It has no backward-error bound
/// (the native solver's a-priori bound is for unpivoted LDL^T): a count that agrees is strong
/// evidence that no eigenvalue was missed, not a proof; a count above the pairs found makes the
/// solver ask SLEPc for more. The residuals are taken again by cubemono from the gathered vectors.
/// PETSc options (PETSC_OPTIONS, e.g.
/// "-mat_mumps_icntl_7 5" or "-st_pc_factor_mat_solver_type superlu_dist") override the set-up.
///
/// Built when CMake finds SLEPc (complex scalars) through pkg-config (option CUBEMONO_SLEPC), as a
/// plug-in (libcubemono_slepc.so) that the command line opens only when asked for it; its entry
/// point is cubemono_slepc_session (below).
#include <memory>
#include <string>

#include "cubemono/numeric/eigensolver.h"

namespace cubemono {

/// The process's SLEPc session: SlepcInitialize (and MPI_Init) when made, SlepcFinalize when the
/// last reference goes. One per process; every PETSc object made through it is gone before then
/// (each solve's matrices live as long as the solve that made them).
class SlepcBackend : public ExternalEigensolver {
 public:
  /// The session, made on the first call. \throws std::runtime_error if SLEPc does not start.
  static std::shared_ptr<const SlepcBackend> session();
  ~SlepcBackend() override;
  SlepcBackend(const SlepcBackend&) = delete;
  SlepcBackend& operator=(const SlepcBackend&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  std::unique_ptr<ExternalShiftInvert> prepare(const SparseHermitian& h, double shift) const override;
  std::string name() const override;
  std::string count_name() const override;

 private:
  SlepcBackend();
  int rank_ = 0, size_ = 1;
};

}  // namespace cubemono

/// The plug-in's entry point: SlepcBackend::session() into *session and its rank into *rank
/// (returns 0), or the reason it failed into *error (returns 1).
extern "C" int cubemono_slepc_session(std::shared_ptr<const cubemono::ExternalEigensolver>* session, int* rank,
                                      std::string* error) noexcept;

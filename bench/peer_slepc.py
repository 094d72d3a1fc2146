#!/usr/bin/env python3
"""The SLEPc peer of the spectrum benchmark: the lowest k eigenpairs of an exported Hamiltonian by
Krylov-Schur with shift-and-invert (sigma = -1, below the spectrum, as cubemono and SciPy), the
shifted matrix factored by a direct solver through PETSc.

  peer_slepc.py DIR K SOLVER [ORDERING]
    DIR/hamiltonian.mtx   the matrix (`cubemono lattice --export DIR`), read before the clock
    SOLVER                mumps | superlu_dist | petsc (PETSc's own sparse LU) | petsc-cholesky
                          (its Cholesky, Hermitian) | cholmod (SuiteSparse's, through PETSc)
    ORDERING              for mumps: its ICNTL(7) (0 AMD, 2 AMF, 3 SCOTCH, 4 PORD, 5 METIS,
                          6 QAMD, 7 automatic); for superlu_dist: MMD_AT_PLUS_A, METIS_AT_PLUS_A,
                          PARMETIS or NATURAL; for petsc: nd, rcm, qmd or amd (MatOrderingType)

MUMPS has no Hermitian (LDL^H) factorization of complex matrices, so MUMPS and SuperLU_dist are LUs.
Timed: EPSSetUp and EPSSolve (the factorization and the iteration). Printed: the eigenvalues,
`time_s`, the process's peak resident memory and what was used. Runs under `mpirun -n P` too
(the matrix is then distributed by rows)."""
import os
import resource
import sys
import time

petsc_dir = os.environ.get("PETSC_DIR", "/usr/lib/petscdir/petsc3.18/x86_64-linux-gnu-complex")
slepc_dir = os.environ.get("SLEPC_DIR", "/usr/lib/slepcdir/slepc3.18/x86_64-linux-gnu-complex")
os.environ["PETSC_DIR"], os.environ["SLEPC_DIR"] = petsc_dir, slepc_dir
sys.path[:0] = [petsc_dir + "/lib/python3/dist-packages", slepc_dir + "/lib/python3/dist-packages"]

import petsc4py  # noqa: E402

petsc4py.init([])
from petsc4py import PETSc  # noqa: E402
import slepc4py  # noqa: E402

slepc4py.init([])
from slepc4py import SLEPc  # noqa: E402
import numpy as np  # noqa: E402
import scipy.io  # noqa: E402


def main():
    root, k, solver = sys.argv[1], int(sys.argv[2]), sys.argv[3]
    ordering = sys.argv[4] if len(sys.argv) > 4 else None
    comm = PETSc.COMM_WORLD
    h = scipy.io.mmread(root + "/hamiltonian.mtx").tocsr().astype(np.complex128)
    n = h.shape[0]
    a = PETSc.Mat().create(comm=comm)
    a.setSizes([n, n])
    a.setType(PETSc.Mat.Type.AIJ)
    a.setUp()
    start, end = a.getOwnershipRange()
    local = h[start:end]
    a.setPreallocationCSR((local.indptr, local.indices, local.data))
    a.assemble()
    a.setOption(PETSc.Mat.Option.HERMITIAN, True)

    opts = PETSc.Options()
    if solver == "mumps" and ordering is not None:
        opts["mat_mumps_icntl_7"] = ordering
    if solver == "superlu_dist" and ordering is not None:
        opts["mat_superlu_dist_colperm"] = ordering
    eps = SLEPc.EPS().create(comm=comm)
    eps.setOperators(a)
    eps.setProblemType(SLEPc.EPS.ProblemType.HEP)
    eps.setDimensions(nev=k)
    eps.setTarget(-1.0)
    eps.setWhichEigenpairs(SLEPc.EPS.Which.TARGET_MAGNITUDE)
    eps.setTolerances(tol=1e-10)
    st = eps.getST()
    st.setType(SLEPc.ST.Type.SINVERT)
    ksp = st.getKSP()
    ksp.setType(PETSc.KSP.Type.PREONLY)
    pc = ksp.getPC()
    # "petsc" and "petsc-cholesky": PETSc's own sparse LU and (Hermitian) Cholesky; "cholmod":
    # SuiteSparse's supernodal Cholesky through PETSc; the others: LU by that package.
    cholesky = solver in ("petsc-cholesky", "cholmod")
    pc.setType(PETSc.PC.Type.CHOLESKY if cholesky else PETSc.PC.Type.LU)
    if solver not in ("petsc", "petsc-cholesky"):
        pc.setFactorSolverType(solver)
    elif ordering is not None:
        pc.setFactorOrdering(ordering)
    eps.setFromOptions()
    comm.barrier()
    t0 = time.perf_counter()
    eps.setUp()
    eps.solve()
    comm.barrier()
    t = time.perf_counter() - t0
    values = sorted(eps.getEigenvalue(i).real for i in range(eps.getConverged()))[:k]
    peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    if comm.getRank() == 0:
        print("peer: SLEPc %s, PETSc %s, %s %s%s, %d rank(s)" % (
            ".".join(map(str, SLEPc.Sys.getVersion())), ".".join(map(str, PETSc.Sys.getVersion())), solver,
            "Cholesky" if cholesky else "LU",
            " (ordering %s)" % ordering if ordering else "", comm.getSize()))
        print("lowest:", " ".join("%.9f" % v for v in values))
        print("slepc %s N = %d: time_s %.3f peak_rss_mb %.0f (rank 0)" % (solver, n, t, peak_mb))


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""The NumPy peer of `cubemono butterfly`: every eigenvalue of the cube's hopping matrix -A_U at
each M = Mmin..Mmax, by numpy.linalg.eigvalsh (LAPACK zheevd on OpenBLAS, all cores) on the whole
dense N x N matrix, as a user without the symmetry sectors would compute it.

  peer_numpy_butterfly.py ND MMIN MMAX

The matrices come from cubemono's Python module (`cubemono.hamiltonian(kind='hofstadter')`) and
are built before each clock starts: only the eigenvalue solves are timed. Prints `time_s`, the
BLAS in use and a checksum of the spectra (their sum of squares, which is tr(A^2) = 2 x links
at every M, a check that the peer solved the same matrices)."""
import sys
import time

import numpy as np

import cubemono


def blas_in_use():
    with open("/proc/self/maps") as maps:
        libs = {line.split()[-1] for line in maps if "blas" in line or "lapack" in line}
    return ", ".join(sorted(libs)) or "unknown"


def main():
    nd, mmin, mmax = int(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3])
    total, squares = 0.0, 0.0
    for m in range(mmin, mmax + 1):
        h = cubemono.hamiltonian(M=m, Nd=nd, kind="hofstadter").toarray()
        t0 = time.perf_counter()
        w = np.linalg.eigvalsh(h)
        total += time.perf_counter() - t0
        squares += float(np.sum(w * w))
    print("peer: NumPy %s; BLAS/LAPACK: %s" % (np.__version__, blas_in_use()))
    print("numpy eigvalsh N_d = %d, M = %d..%d: time_s %.3f (sum of squares %.6e)" % (nd, mmin, mmax, total, squares))


if __name__ == "__main__":
    main()

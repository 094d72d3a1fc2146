#!/usr/bin/env python3
"""The SciPy peer of bench_spectrum: the same work with scipy.sparse.linalg.eigsh in shift-invert
mode (sigma below the spectrum, which='LM'), on the matrices and operators cubemono exports.

  peer_scipy.py table3 DIR k0,k1,...,k9   DIR/M<m>/ holds the export for N_d = 18, M = m; k_m is
                                          the number of states that cover ten manifolds
  peer_scipy.py nd80 DIR                  DIR/hamiltonian.mtx for N_d = 80, M = 4; lowest 10

Timed: reading the matrix and the operators, eigsh, grouping into manifolds and labelling them
from the traces of the gauge-modified rotations (table3); eigsh alone (nd80)."""
import json
import resource
import sys
import time

import numpy as np
import scipy
import scipy.io
import scipy.sparse.linalg as sla


def blas_in_use():
    with open("/proc/self/maps") as maps:
        libs = {line.split()[-1] for line in maps if "blas" in line or "lapack" in line}
    return ", ".join(sorted(libs)) or "unknown"


def label(vals, vecs, ops, table):
    """Group eigenvalues (width 1e-10 ||H||, as cubemono) and decompose each manifold into irreps
    of 2O (for even M the spinorial ones come out zero)."""
    manifolds, start = [], 0
    width = 1e-10 * 8 * 17 * 17
    for i in range(1, len(vals) + 1):
        if i == len(vals) or vals[i] - vals[i - 1] > width:
            w = vecs[:, start:i]
            traces = []
            for cls in table["classes"]:
                op = next(o for o in ops if o["class"] == cls["name"])
                uw = np.empty_like(w)
                uw[op["image"], :] = w * op["phase"][op["image"]][:, None]
                traces.append(np.trace(w.conj().T @ uw))
            sizes = np.array([c["size"] for c in table["classes"]], dtype=float)
            n = [np.real(np.sum(sizes * np.array(ir["characters_float"]) * np.array(traces))) / table["order"]
                 for ir in table["irreps"]]
            manifolds.append((float(np.mean(vals[start:i])), i - start, [round(x) for x in n]))
            start = i
    return manifolds


def load_ops(path):
    """One exported operator per class (all the labelling needs), exact phases p/q evaluated."""
    with open(path) as f:
        data = json.load(f)
    ops, seen = [], set()
    for op in data["operators"]:
        if op["class"] in seen:
            continue
        seen.add(op["class"])
        phase = np.array([eval_fraction(p) for p in op["phase_over_pi"]])
        ops.append({"class": op["class"], "image": np.array(op["image"]), "phase": np.exp(1j * np.pi * phase)})
    return ops


def eval_fraction(text):
    num, _, den = text.partition("/")
    return int(num) / (int(den) if den else 1)


def main():
    work, root = sys.argv[1], sys.argv[2]
    print("peer: SciPy %s, NumPy %s; BLAS/LAPACK: %s" % (scipy.__version__, np.__version__, blas_in_use()))
    if work in ("nd80", "lowest10"):
        H = scipy.io.mmread(root + "/hamiltonian.mtx").tocsc()
        t0 = time.perf_counter()
        vals = sla.eigsh(H, k=10, sigma=-1.0, which="LM", return_eigenvectors=True)[0]
        t = time.perf_counter() - t0
        print("lowest:", " ".join("%.9f" % v for v in np.sort(vals)))
    else:
        ks = [int(x) for x in sys.argv[3].split(",")]
        with open(root + "/chartable_2O.json") as f:
            table = json.load(f)
        t0 = time.perf_counter()
        for m, k in enumerate(ks):
            d = "%s/M%d" % (root, m)
            H = scipy.io.mmread(d + "/hamiltonian.mtx").tocsc()
            ops = load_ops(d + "/symmetry_operators.json")
            vals, vecs = sla.eigsh(H, k=k, sigma=-1.0, which="LM")
            order = np.argsort(vals)
            manifolds = label(vals[order], vecs[:, order], ops, table)
            if m == 4:
                print("M = 4 via SciPy:", ", ".join("%.3f (%d)" % (e, d) for e, d, _ in manifolds[:3]))
        t = time.perf_counter() - t0
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    print("scipy %s: time_s %.3f peak_rss_mb %.0f" % (work, t, peak))


if __name__ == "__main__":
    main()

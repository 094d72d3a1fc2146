#!/usr/bin/env python3
"""Checks the data of `cubemono figures --quick` (folder given as argv[1]), one property per figure
that could fail, each against a value computed another way or taken from the paper:
  link_variables     every plaquette's phase sum, recomputed here from links.csv with exact
                     fractions, is B/(N_d-1)^2; 4 (N_d - 1) links cross the cut z = 0
  low_energy_irreps  each manifold's degeneracy is its label's dimension (Tables I, II of the paper)
  landau_levels      the broadened lowest level holds M + 1 states for every M
  lll_splitting      the labels of the level add up to the paper's Table IV branching
  cube_vs_torus      both spectra are whole (N values per M, |E| <= 4), the cube's symmetric under
                     E -> -E (its grid is bipartite)
  corner_state       |psi|^2 sums to 1, the corner weight is at least twice an even spread's, and
                     E = -3.77 at N_d = 12 (the paper's caption)
  onsite             the corners' onsite 3 breaks the symmetry about E = 4
  gallery            every state is normalized and a C4 eigenvector with lambda^4 = (-1)^M
  butterfly_corners  N states per M, corner weights in [0, 1]
  surface_irreps     each manifold's degeneracy is its content's dimension, spinorial irreps exactly
                     for odd M (the dimensions of the irreps of T, 2T, I, 2I from Bethe's notation,
                     checked here against the groups' orders: sum of squares)
  surface_landau_levels  M + 1 states in each lowest level, the constant state at 0 for M = 0, the
                     site counts F n^2/2 + 2 (F n^2 + 2 for the cube), weights in [0, 1]
  surface_gallery    every state normalized, states of a manifold orthonormal, lambda^k = (-1)^M
and that every figure has a non-empty PNG and PDF, figure.json and caption.txt.
"""
import csv
import json
import os
import sys
from fractions import Fraction

import numpy as np

FOLDER = sys.argv[1]
SOURCE = sys.argv[2]  # the source tree, for the paper's tables in tests/reference
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)


def rows(figure, name):
    with open(os.path.join(FOLDER, figure, name), newline="") as f:
        return list(csv.DictReader(f))


def figure_json(figure):
    return json.load(open(os.path.join(FOLDER, figure, "figure.json")))


def reference(name):
    out = []
    for line in open(os.path.join(SOURCE, "tests", "reference", name)):
        line = line.strip()
        if line and not line.startswith("#"):
            out.append(line.split())
    return out


def sites_count(nd):
    return 6 * nd * nd - 12 * nd + 8


# Irrep dimensions: the first column of the paper's character tables (Tables I and II).
DIM = {}
for table in ("table1_O_character_table.txt", "table2_2O_character_table.txt"):
    for r in reference(table):
        if r[0] not in ("class", "classes") and len(r) > 1:
            try:
                DIM[r[0]] = int(r[1])
            except ValueError:
                pass


def label_dimension(label):
    total = 0
    for part in label.split("+"):
        k = 0
        while k < len(part) and part[k].isdigit():
            k += 1
        total += (int(part[:k]) if k else 1) * DIM[part[k:]]
    return total


def decomposition(label):
    out = {}
    for part in label.split("+"):
        k = 0
        while k < len(part) and part[k].isdigit():
            k += 1
        out[part[k:]] = out.get(part[k:], 0) + (int(part[:k]) if k else 1)
    return out


names = ["link_variables", "low_energy_irreps", "landau_levels", "lll_splitting", "cube_vs_torus", "corner_state",
         "onsite", "gallery", "butterfly_corners", "surface_irreps", "surface_landau_levels", "surface_gallery"]
for name in names:
    for f in (name + ".png", name + ".pdf", "figure.json", "caption.txt"):
        path = os.path.join(FOLDER, name, f)
        check(os.path.isfile(path) and os.path.getsize(path) > 0, f"{name}: {f} missing or empty")
    for f in figure_json(name)["files"]:
        check(os.path.isfile(os.path.join(FOLDER, name, f)), f"{name}: listed file {f} missing")

# link_variables: the plaquette fluxes recomputed from the link phases.
fj = figure_json("link_variables")
nd, M = fj["parameters"]["Nd"], fj["parameters"]["M"]
theta = {}
for l in rows("link_variables", "links.csv"):
    a, b, t = int(l["from"]), int(l["to"]), Fraction(l["theta_over_pi"])
    theta[(a, b)], theta[(b, a)] = t, -t
phi = Fraction(M, 3) / (nd - 1) ** 2  # B / (N_d - 1)^2 over pi
plaq = rows("link_variables", "plaquettes.csv")
check(len(plaq) == 6 * (nd - 1) ** 2, "link_variables: plaquette count")
for p in plaq:
    c = [int(p[k]) for k in "abcd"]
    s = sum(theta[(c[i], c[(i + 1) % 4])] for i in range(4))
    check((s - phi) % 2 == 0, f"link_variables: plaquette {c} carries {s} pi, not {phi} pi mod 2 pi")
check(sum(l["seam"] == "1" for l in rows("link_variables", "links.csv")) == 4 * (nd - 1), "link_variables: seam links")

# low_energy_irreps: degeneracy = dimension of the label; even M in O, odd M in 2O.
spinorial = {"G1", "G2", "H"}
for r in rows("low_energy_irreps", "manifolds.csv"):
    check(r["label"] != "unresolved", f"low_energy_irreps: M = {r['M']} manifold {r['index']} unresolved")
    if r["label"] != "unresolved":
        check(label_dimension(r["label"]) == int(r["degeneracy"]), f"low_energy_irreps: {r}")
        odd = int(r["M"]) % 2 == 1
        check(all((irrep in spinorial) == odd for irrep in decomposition(r["label"])), f"low_energy_irreps: parity {r}")

# landau_levels: M + 1 states in the broadened lowest level.
for c in rows("landau_levels", "counts.csv"):
    check(int(c["lll_states"]) == int(c["M"]) + 1, f"landau_levels: M = {c['M']}: {c['lll_states']} states in the LLL")
# The states drawn as the lowest level and the octet's window are the counted ones.
bands = {}
for r in rows("landau_levels", "spectrum.csv"):
    bands.setdefault(int(r["M"]), []).append(r["band"])
for c in rows("landau_levels", "counts.csv"):
    b = bands.get(int(c["M"]), [])
    check(b.count("lll") == int(c["lll_states"]) and b.count("gap") == int(c["between_n1_n2"]), f"landau_levels: M = {c['M']}: bands")

# lll_splitting: the level's labels add up to Table IV of the paper.
table4 = {int(r[0]): r for r in reference("table4_lll_branching.txt")}
levels = {}
for r in rows("lll_splitting", "lll.csv"):
    d = levels.setdefault(int(r["M"]), {})
    for irrep, n in decomposition(r["label"]).items():
        d[irrep] = d.get(irrep, 0) + n
for m, d in levels.items():
    paper = decomposition(table4[m][2])
    check(d == paper, f"lll_splitting: M = {m}: {d} against Table IV {paper}")
check(len(rows("lll_splitting", "continuum.csv")) > 0, "lll_splitting: no continuum values")

# cube_vs_torus: whole spectra, symmetric under E -> -E.
fj = figure_json("cube_vs_torus")
for f, n in (("cube.csv", sites_count(fj["parameters"]["Nd"])), ("torus.csv", fj["parameters"]["torus"][0] * fj["parameters"]["torus"][1])):
    by_M = {}
    for r in rows("cube_vs_torus", f):
        by_M.setdefault(int(r["M"]), []).append(float(r["energy"]))
    check(len(by_M) == fj["parameters"]["period"] + 1, f"cube_vs_torus: {f}: columns")
    for m, e in by_M.items():
        e = np.sort(e)
        check(len(e) == n, f"cube_vs_torus: {f}: M = {m}: {len(e)} values, not {n}")
        check(np.max(np.abs(e)) <= 4 + 1e-9, f"cube_vs_torus: {f}: M = {m}: |E| > 4 = the largest degree")
        # The cube's grid is bipartite (each link changes X + Y + Z by one), so its hopping spectrum is its
        # own negative, to rounding (1e-9 on |E| <= 4); the torus with an odd side is not.
        if f == "cube.csv":
            check(np.max(np.abs(e + e[::-1])) < 1e-9, f"cube_vs_torus: {f}: M = {m} not symmetric")
check(fj["numbers"]["marked_states"] > 0, "cube_vs_torus: no corner states marked")
# The circled states are corner octets: eight per octet at each M, and the right box's circles are
# the left box's at P - M, where the cube's whole spectrum is the same (phi -> 1 - phi: H(P - M) is
# gauge-equivalent to the conjugate of H(M)), checked here on cube.csv itself.
period = fj["parameters"]["period"]
octets, cube_by_M = {}, {}
for r in rows("cube_vs_torus", "marked.csv"):
    octets.setdefault(int(r["M"]), []).append(float(r["energy"]))
for r in rows("cube_vs_torus", "cube.csv"):
    cube_by_M.setdefault(int(r["M"]), []).append(float(r["energy"]))
for m, e in octets.items():
    check(len(e) % 8 == 0, f"cube_vs_torus: M = {m}: {len(e)} circled states, not octets")
    if 0 < m <= fj["parameters"]["window"]:
        check(sorted(e) == sorted(octets.get(period - m, [])), f"cube_vs_torus: the octets at M = {m} and {period - m} differ")
for m in range(1, period):
    check(np.allclose(np.sort(cube_by_M[m]), np.sort(cube_by_M[period - m]), atol=1e-9), f"cube_vs_torus: M = {m} and {period - m} differ")

# corner_state
for s in figure_json("corner_state")["numbers"]["states"]:
    d = np.array([float(r["density"]) for r in rows("corner_state", s["density"])])
    check(abs(d.sum() - 1) < 1e-9, f"corner_state: density sums to {d.sum()}")
    check(s["corner_weight"] >= 2 * s["even_share"], "corner_state: not corner-localized")
    if s["Nd"] == 12:
        check(abs(s["energy"] + 3.77) < 0.005, f"corner_state: E = {s['energy']} at N_d = 12, the paper says -3.77")
    check(s["group_label"] == "A1+A2+T1+T2", f"corner_state: group {s['group_label']}")

# onsite
check(figure_json("onsite")["numbers"]["asymmetry_about_4"] > 0.1, "onsite: symmetric about E = 4")
# Its difference panel: E_k + E_(N-1-k) - 8, recomputed here from the spectrum, and its largest size.
spectra = {}
for r in rows("onsite", "spectrum.csv"):
    spectra.setdefault(int(r["M"]), []).append(float(r["energy"]))
deviation = {}
for r in rows("onsite", "mirror.csv"):
    deviation.setdefault(int(r["M"]), []).append(float(r["deviation"]))
for m, e in spectra.items():
    e = np.sort(e)
    n = len(e)
    check(np.allclose(deviation[m], (e + e[::-1] - 8)[: n // 2], atol=1e-9), f"onsite: M = {m}: the mirror deviations")
check(abs(max(abs(d) for v in deviation.values() for d in v) - figure_json("onsite")["numbers"]["asymmetry_about_4"]) < 1e-9,
      "onsite: the largest deviation is not the caption's")

# gallery
for spec in figure_json("gallery")["numbers"]["spectra"]:
    index = json.load(open(os.path.join(FOLDER, "gallery", spec["index"])))
    for m in index["manifolds"]:
        V = np.load(os.path.join(FOLDER, "gallery", m["file"]))
        check(np.allclose(V.conj().T @ V, np.eye(V.shape[1]), atol=1e-9), f"gallery: M = {index['M']} {m['label']} not orthonormal")
        for re, im in m["lambda"]:
            lam = complex(re, im)
            check(abs(lam ** 4 - (-1) ** index["M"]) < 1e-9, f"gallery: M = {index['M']}: lambda^4 = {lam ** 4}")

# butterfly_corners
fj = figure_json("butterfly_corners")
counts = {}
for r in rows("butterfly_corners", "butterfly.csv"):
    counts[int(r["M"])] = counts.get(int(r["M"]), 0) + 1
    w = float(r["corner_weight"])
    if not 0 <= w <= 1.0001:
        check(False, f"butterfly_corners: weight {w}")
check(all(c == sites_count(fj["parameters"]["Nd"]) for c in counts.values()), "butterfly_corners: states per M")

# surface_irreps: dimensions and parity. The irreps of T and I (and their binary covers' spinorial
# ones) in the tables' names, with their dimensions; the squares add up to |T| = 12 and |I| = 60.
SURFACE_DIM = {"T": {"A": 1, "1E": 1, "2E": 1, "T": 3}, "2T": {"E1/2": 2, "1F3/2": 2, "2F3/2": 2},
               "I": {"A": 1, "T1": 3, "T2": 3, "G": 4, "H": 5}, "2I": {"E1/2": 2, "E7/2": 2, "G3/2": 4, "I5/2": 6},
               "O": {k: DIM[k] for k in ("A1", "A2", "E", "T1", "T2")}, "2O": {k: DIM[k] for k in ("G1", "G2", "H")}}
for group, order in (("T", 12), ("2T", 12), ("I", 60), ("2I", 60), ("O", 24), ("2O", 24)):
    check(sum(d * d for d in SURFACE_DIM[group].values()) == order, f"surface_irreps: the dimensions of {group}")
fj = figure_json("surface_irreps")
family = {s["surface"]: s["group"] for s in fj["parameters"]["surfaces"]}
check(sorted(family) == ["cube", "icosahedron", "octahedron", "tetrahedron"], "surface_irreps: the four surfaces")
for r in rows("surface_irreps", "manifolds.csv"):
    check(r["content"] != "unresolved", f"surface_irreps: {r['surface']} M = {r['M']} manifold {r['index']} unresolved")
    if r["content"] == "unresolved":
        continue
    group = ("2" if int(r["M"]) % 2 else "") + family[r["surface"]]
    parts = [(p.split(":")[0], int(p.split(":")[1])) for p in r["content"].split()]
    check(all(irrep in SURFACE_DIM[group] for irrep, _ in parts), f"surface_irreps: {r} has irreps outside {group}")
    dim = sum(SURFACE_DIM[group].get(irrep, 0) * n for irrep, n in parts)
    check(dim == int(r["degeneracy"]), f"surface_irreps: {r}: dimension {dim}")

# surface_landau_levels
fj = figure_json("surface_landau_levels")
faces = {"tetrahedron": 4, "cube": 6, "octahedron": 8, "icosahedron": 20}
for s in fj["parameters"]["surfaces"]:
    n = s["Nd"] - 1
    sites = (faces[s["surface"]] * n * n + 4) // 2 if s["surface"] != "cube" else 6 * n * n + 2
    check(s["sites"] == sites, f"surface_landau_levels: {s['surface']}: {s['sites']} sites, not {sites}")
for c in rows("surface_landau_levels", "counts.csv"):
    check(int(c["lll_states"]) == int(c["M"]) + 1, f"surface_landau_levels: {c['surface']} M = {c['M']}: {c['lll_states']} in the LLL")
    check(0 <= int(c["in_gap_at_vertices"]) <= int(c["in_gap"]), f"surface_landau_levels: {c}")
lowest = {}
for r in rows("surface_landau_levels", "spectrum.csv"):
    w = float(r["vertex_weight"])
    check(-1e-12 <= w <= 1 + 1e-12, f"surface_landau_levels: weight {w}")
    if r["M"] == "0":
        lowest[r["surface"]] = min(lowest.get(r["surface"], 1e9), float(r["energy"]))
check(len(lowest) == 4 and all(abs(e) < 1e-9 for e in lowest.values()), f"surface_landau_levels: M = 0 ground states {lowest}")

# surface_gallery
fj = figure_json("surface_gallery")
M = fj["parameters"]["M"]
for page in fj["numbers"]["pages"]:
    V = np.load(os.path.join(FOLDER, "surface_gallery", page["psi"]))
    at = 0
    for m in page["manifolds"]:
        d = len(m["states"])
        W = V[:, at:at + d]
        check(np.allclose(W.conj().T @ W, np.eye(d), atol=1e-9), f"surface_gallery: {page['surface']} {m['label']} not orthonormal")
        for st in m["states"]:
            lam = complex(*st["lambda"])
            check(abs(lam ** page["valence"] - (-1) ** M) < 1e-8, f"surface_gallery: {page['surface']}: lambda^k = {lam ** page['valence']}")
        at += d
    check(at == V.shape[1], f"surface_gallery: {page['surface']}: {V.shape[1]} vectors for {at} states")

for f in failures:
    print("FAIL", f)
print(f"check_figures: {len(failures)} failures")
sys.exit(1 if failures else 0)

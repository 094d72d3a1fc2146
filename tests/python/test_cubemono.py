"""cubemono's Python module as a test oracle: run by the test suite (ctest -> pytest) with
PYTHONPATH=build/python and Debian's python3 (scipy, numpy, pytest from Debian packages)."""
import numpy as np
import pytest
import scipy.sparse
import scipy.sparse.linalg as sla

import cubemono


def small_scipy_solver(h, k):
    """Someone's SciPy script: the k lowest eigenvalues by shift-invert Lanczos."""
    return np.sort(sla.eigsh(h, k=k, sigma=-1.0, return_eigenvectors=False))


def _same_meaning(a, b, rel=1e-9):
    """Equal JSON, floats to rel (two processes' solves round differently: their Lanczos runs
    converge to 1e-8 ||H||, and their values agree far better than rel)."""
    if isinstance(a, dict):
        return isinstance(b, dict) and a.keys() == b.keys() and all(_same_meaning(a[k], b[k], rel) for k in a)
    if isinstance(a, list):
        return isinstance(b, list) and len(a) == len(b) and all(_same_meaning(x, y, rel) for x, y in zip(a, b))
    if isinstance(a, float) and isinstance(b, (float, int)):
        return abs(a - b) <= rel * max(abs(a), abs(b), 1e-300) or abs(a - b) < 1e-12
    return a == b


def test_branching_and_character_tables_match_the_paper():
    # Table IV of the paper (M = 0..5) and the irreps of Tables I and II.
    assert [cubemono.branching(M) for M in range(6)] == [
        {"A1": 1}, {"G1": 1}, {"T1": 1}, {"H": 1}, {"E": 1, "T2": 1}, {"G2": 1, "H": 1}]
    assert cubemono.character_table("O")["irreps"] == ["A1", "A2", "E", "T1", "T2"]
    t = cubemono.character_table("2O")
    assert t["order"] == 48 and sum(t["class_sizes"]) == 48
    assert t["characters"][t["irreps"].index("G1")][t["classes"].index("6C4")] == "sqrt2"


def test_hamiltonian_is_hermitian_csr_and_the_rotations_commute_with_it():
    h = cubemono.hamiltonian(M=3, Nd=6)
    assert isinstance(h, scipy.sparse.csr_matrix)
    assert h.shape == (152, 152)
    assert abs(h - h.getH()).max() < 1e-12  # entries are rounded once from exact phases
    for u in cubemono.gauge_rotations(M=3, Nd=6):
        assert abs(u @ h - h @ u).max() < 1e-9  # ||H|| ~ 200: a few ulps


def test_round_trip_hamiltonian_eigsh_oracle_and_a_dropped_partner():
    h = cubemono.hamiltonian(M=4, Nd=18)
    w = small_scipy_solver(h, 6)
    report = cubemono.oracle(M=4, Nd=18, eigenvalues=list(w[:5]))  # T2 (3) and E (2)
    assert report.consistent
    dropped = cubemono.oracle(M=4, Nd=18, eigenvalues=[w[0], w[2], w[3], w[4]])
    assert not dropped.consistent
    assert dropped.missing == 1


def test_spectrum_labels_and_vectors():
    levels = cubemono.spectrum(M=4, Nd=12, manifolds=3, vectors=True)
    assert [m["label"] for m in levels[:2]] == ["T2", "E"]
    v = levels[0]["vectors"]
    assert v.shape == (728, 3)
    assert np.allclose(v.conj().T @ v, np.eye(3), atol=1e-10)
    h = cubemono.hamiltonian(M=4, Nd=12)
    assert np.linalg.norm(h @ v - v * levels[0]["eigenvalues"]) < 1e-6


def test_claims_a_planted_wrong_label_is_refuted_by_the_vectors_too():
    levels = cubemono.spectrum(M=3, Nd=8, manifolds=2, vectors=True)
    claims = [{"energy": m["energy"], "degeneracy": m["degeneracy"], "label": m["label"], "vectors": m["vectors"]}
              for m in levels]
    assert cubemono.oracle(M=3, Nd=8, claims=claims).consistent
    claims[0]["label"] = "G1+G2"  # same dimension as H, the wrong irreps
    report = cubemono.oracle(M=3, Nd=8, claims=claims)
    assert not report.consistent
    assert report.refuted_labels == [0]
    assert report.findings[0]["vector_label"] == "H"


def test_bad_input_raises_value_error():
    with pytest.raises(ValueError):
        cubemono.hamiltonian(M=4, Nd=1)
    with pytest.raises(ValueError):
        cubemono.hamiltonian(M=4, Nd=6, kind="magnetic")
    with pytest.raises(ValueError):
        cubemono.oracle(M=4, Nd=6, eigenvalues=[1.0], claims=[])
    with pytest.raises(ValueError):
        cubemono.oracle(M=3, Nd=6, claims=[{"energy": 1.0, "degeneracy": 4, "label": "T9"}])
    with pytest.raises(ValueError):
        cubemono.character_table("D4")


def test_a_solve_that_does_not_converge_raises_its_own_error(monkeypatch):
    # The fault hook of lowest_manifolds makes every solve report non-convergence: a status with its
    # reason (cubemono.NotConvergedError, a RuntimeError), never a generic error.
    monkeypatch.setenv("CUBEMONO_FAULT_UNCONVERGED", "1")
    with pytest.raises(cubemono.NotConvergedError, match="not converged"):
        cubemono.spectrum(M=1, Nd=6, manifolds=2)
    assert issubclass(cubemono.NotConvergedError, RuntimeError)
    monkeypatch.delenv("CUBEMONO_FAULT_UNCONVERGED")
    assert len(cubemono.spectrum(M=1, Nd=6, manifolds=2)) == 2


def test_lattice_arguments_are_keyword_only():
    # C++ takes (Nd, M) and a positional (M, Nd) in Python once meant the other order's values:
    # every lattice argument must be named.
    for call in (lambda: cubemono.hamiltonian(4, 6), lambda: cubemono.gauge_rotations(4, 6),
                 lambda: cubemono.spectrum(4, 6, 2), lambda: cubemono.oracle(4, 6, eigenvalues=[1.0])):
        with pytest.raises(TypeError):
            call()
    assert cubemono.hamiltonian(Nd=6, M=4).shape == cubemono.hamiltonian(M=4, Nd=6).shape


def test_vectors_written_by_the_cli_load_in_numpy(tmp_path):
    """spectrum --vectors DIR: numpy reads the .npy files; orthonormal, with the stated residual."""
    import json, os, subprocess
    binary = os.path.join(os.path.dirname(cubemono.__file__), "..", "bin", "cubemono")
    subprocess.run([binary, "spectrum", "--M", "4", "--Nd", "10", "--manifolds", "3", "--vectors", str(tmp_path)],
                   check=True, capture_output=True)
    index = json.loads((tmp_path / "index.json").read_text())
    h = cubemono.hamiltonian(M=4, Nd=10)
    for m in index["manifolds"]:
        v = np.load(tmp_path / m["file"])
        assert v.dtype == np.complex128 and v.shape == (488, m["degeneracy"])
        assert np.allclose(v.conj().T @ v, np.eye(v.shape[1]), atol=1e-12)
        assert np.linalg.norm(h @ v - m["energy"] * v) < 1e-6


def test_version_and_commit_match_the_command_line():
    # The same provenance as `cubemono --version` prints (the executable next to the module's build).
    import os
    import re
    import subprocess
    exe = os.path.join(os.path.dirname(cubemono.__file__), "..", "bin", "cubemono")
    assert re.fullmatch(r"[0-9]+\.[0-9]+\.[0-9]+", cubemono.__version__)
    assert re.fullmatch(r"[0-9a-f]{40}(-dirty)?|unknown", cubemono.__commit__)
    if os.path.exists(exe):
        out = subprocess.run([exe, "--version"], capture_output=True, text=True, check=True).stdout
        assert out == "cubemono %s (commit %s)\n" % (cubemono.__version__, cubemono.__commit__)


def _cli():
    import os
    return os.path.join(os.path.dirname(cubemono.__file__), "..", "bin", "cubemono")


def _cli_error(args):
    """The command line's one-line message for bad input (exit 2), without the 'cubemono: ' and
    ' (see cubemono --help)' around it, and with the option's dashes dropped."""
    import subprocess
    r = subprocess.run([_cli(), *args], capture_output=True, text=True)
    assert r.returncode == 2, r.stderr
    line = r.stderr.strip().splitlines()[-1]
    line = line.removeprefix("cubemono: ").removesuffix(" (see cubemono --help)")
    return line.lstrip("-")


@pytest.mark.parametrize("python_call, cli_args", [
    (lambda: cubemono.spectrum(M=-1, Nd=18, manifolds=4), ["spectrum", "--M", "-1", "--Nd", "18", "--manifolds", "4"]),
    (lambda: cubemono.spectrum(M=1001, Nd=18, manifolds=4), ["spectrum", "--M", "1001", "--Nd", "18", "--manifolds", "4"]),
    (lambda: cubemono.spectrum(M=2, Nd=1, manifolds=4), ["spectrum", "--M", "2", "--Nd", "1", "--manifolds", "4"]),
    (lambda: cubemono.spectrum(M=2, Nd=1025, manifolds=4), ["spectrum", "--M", "2", "--Nd", "1025", "--manifolds", "4"]),
    (lambda: cubemono.spectrum(M=2, Nd=8, manifolds=0), ["spectrum", "--M", "2", "--Nd", "8", "--manifolds", "0"]),
    (lambda: cubemono.hamiltonian(M=10**6, Nd=18), ["lattice", "--M", "1000000", "--Nd", "18", "--export", "/nonexistent"]),
    (lambda: cubemono.oracle(M=2, Nd=8, eigenvalues=[1.0], tolerance=-1),
     ["oracle", "--M", "2", "--Nd", "8", "--eigenvalues", "/dev/null", "--tolerance", "-1"]),
])
def test_bad_values_raise_value_error_with_the_command_lines_message(python_call, cli_args):
    with pytest.raises(ValueError) as e:
        python_call()
    assert str(e.value).replace("'", "") == _cli_error(cli_args).replace("'", "")


@pytest.mark.parametrize("claim, message", [
    ({"energy": 1.0, "degeneracy": 3.0, "label": "T2"}, "claims[0].degeneracy: expected an integer, got 3.0"),
    ({"energy": 1.0, "degeneracy": True, "label": "T2"}, "claims[0].degeneracy: expected an integer, got True"),
    ({"energy": "1", "degeneracy": 3, "label": "T2"}, "claims[0].energy: expected a number, got str"),
    ({"energy": 1.0, "degeneracy": 3, "label": 2}, "claims[0].label: expected a string, got int"),
    ({"energy": 1.0, "degeneracy": 3, "label": "T2", "vectors": "t.npy"}, "claims[0].vectors: expected a NumPy array"),
    ({"energy": 1.0, "degeneracy": 3, "label": "T2", "vector": 1}, "claims[0]: unknown key 'vector'"),
    ({"energy": 1.0, "label": "T2"}, "claims[0]: the key 'degeneracy' is missing"),
    ({"energy": 1.0, "degeneracy": 3, "label": "T3"}, "'T3' is not an irrep of O"),
    ({"energy": 1.0, "degeneracy": 0, "label": "T2"}, "claims[0].degeneracy must be at least 1"),
])
def test_bad_claims_raise_value_error_naming_the_place(claim, message):
    with pytest.raises(ValueError) as e:
        cubemono.oracle(M=4, Nd=6, claims=[claim])
    assert message in str(e.value)


def test_reports_are_the_command_lines_json_with_a_readable_repr(tmp_path):
    """report.json is what `oracle --format json` prints (its keys, 1-based manifold numbers,
    deviations and verdicts), less the "cubemono" provenance entry; repr says the verdict."""
    import json, subprocess
    levels = cubemono.spectrum(M=4, Nd=8, manifolds=3)
    claims = [{"energy": m["energy"], "degeneracy": m["degeneracy"], "label": m["label"]} for m in levels]
    claims[0]["label"] = "T1"  # planted: refuted
    report = cubemono.oracle(M=4, Nd=8, claims=claims)
    path = tmp_path / "claims.json"
    path.write_text(json.dumps({"M": 4, "Nd": 8, "hamiltonian": "continuum", "manifolds": claims}))
    r = subprocess.run([_cli(), "oracle", "--claims", str(path), "--format", "json"], capture_output=True, text=True)
    assert r.returncode == 1
    cli = json.loads(r.stdout)
    assert cli.pop("cubemono")["version"] == cubemono.__version__
    # The command line solves again in its own process: its energies (and so the deviations from
    # the claimed ones, which are this process's) agree to rounding, ~1e-14 here.
    assert _same_meaning(report.json, cli)
    assert report.json["claims"][0]["matched"] == 1 and report.json["claims"][0]["label_check"] == "fails"
    assert repr(report).startswith("<cubemono.ClaimsReport fails: 3 claims")
    values = [m["energy"] for m in levels for _ in range(m["degeneracy"])]
    evs = tmp_path / "values.txt"
    evs.write_text("\n".join(repr(v) for v in values) + "\n")
    r = subprocess.run([_cli(), "oracle", "--M", "4", "--Nd", "8", "--eigenvalues", str(evs), "--format", "json"],
                       capture_output=True, text=True)
    assert r.returncode == 0
    cli = json.loads(r.stdout)
    cli.pop("cubemono")
    report = cubemono.oracle(M=4, Nd=8, eigenvalues=values)
    assert _same_meaning(report.json, cli)
    assert repr(report).startswith("<cubemono.OracleReport holds: %d values, 0 missing" % len(values))


def test_sites_are_the_command_lines_site_table(tmp_path):
    import subprocess
    from fractions import Fraction
    x = cubemono.sites(Nd=5)
    assert x.shape == (6 * 5 * 5 - 12 * 5 + 8, 3)
    out = subprocess.run([_cli(), "lattice", "--Nd", "5", "--sites", "csv"], capture_output=True, text=True, check=True).stdout
    rows = [line.split(",") for line in out.strip().splitlines()[1:]]
    expected = np.array([[float(Fraction(c)) for c in row[2:5]] for row in rows])
    assert np.array_equal(x, expected)  # k/4 - 1/2 is exact in binary
    assert np.all(np.isclose(np.abs(x).max(axis=1), 0.5))  # every site on the surface


def test_group_elements_rotate_the_sites_as_the_gauge_rotations_permute_them():
    # Computed another way: R(q) from the quaternion by the textbook formula, applied to the site
    # positions, must land on the site that the gauge-modified rotation's sparse matrix maps to.
    elements = cubemono.group_elements()
    assert len(elements) == 48
    assert sum(e["class"] == "12C2p" for e in elements) == 12
    x = cubemono.sites(Nd=4)
    ops = cubemono.gauge_rotations(M=2, Nd=4)
    for e, u in zip(elements, ops):
        w, a, b, c = e["quaternion"]
        assert abs(w * w + a * a + b * b + c * c - 1) < 1e-15
        r = np.array([[1 - 2 * (b * b + c * c), 2 * (a * b - w * c), 2 * (a * c + w * b)],
                      [2 * (a * b + w * c), 1 - 2 * (a * a + c * c), 2 * (b * c - w * a)],
                      [2 * (a * c - w * b), 2 * (b * c + w * a), 1 - 2 * (a * a + b * b)]])
        assert np.allclose(r, e["rotation"], atol=1e-15)
        coo = u.tocoo()
        assert np.allclose(x[coo.col] @ r.T, x[coo.row], atol=1e-12)  # U[R i, i] != 0


def _cli_json(args, code=0):
    """The command line's JSON for args, less its "cubemono" provenance entry."""
    import json, subprocess
    r = subprocess.run([_cli(), *args, "--format", "json"], capture_output=True, text=True)
    assert r.returncode == code, r.stderr
    out = json.loads(r.stdout)
    assert out.pop("cubemono")["version"] == cubemono.__version__
    return out


def test_label_gives_a_certified_manifolds_vectors_its_label_and_their_c4_eigenvalues(tmp_path):
    levels = cubemono.spectrum(M=4, Nd=10, manifolds=3, vectors=True)
    for k, level in enumerate(levels):
        r = cubemono.label(M=4, Nd=10, vectors=level["vectors"])
        assert r["label"] == level["label"] and r["manifold"] == k + 1
        assert r["label_bound"] < 1e-6
    # The lambda of the vectors, computed here another way: C4 about +z is the element with
    # quaternion (cos pi/4, 0, 0, sin pi/4); its matrix from gauge_rotations, compressed to the span.
    q4 = next(e["index"] for e in cubemono.group_elements()
              if np.allclose(e["quaternion"], [np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)]))
    u = cubemono.gauge_rotations(M=4, Nd=10)[q4]
    v, _ = np.linalg.qr(levels[0]["vectors"])
    ours = np.linalg.eigvals(v.conj().T @ (u @ v))
    theirs = np.array([complex(a, b) for a, b in cubemono.label(M=4, Nd=10, vectors=levels[0]["vectors"])["rotation_eigenvalues"]])
    assert np.allclose(np.sort_complex(np.round(ours, 9)), np.sort_complex(np.round(theirs, 9)), atol=1e-8)
    assert np.allclose(ours ** 4, 1.0)  # lambda^4 = (-1)^M
    # A span across two manifolds lies in none and has no label.
    mixed = np.hstack([levels[0]["vectors"][:, :1], levels[1]["vectors"][:, :1]])
    r = cubemono.label(M=4, Nd=10, vectors=mixed)
    assert r["manifold"] is None and r["label"] is None
    # The command line's oracle --label-vectors gives the same JSON.
    path = tmp_path / "v.npy"
    np.save(path, levels[1]["vectors"])
    assert _same_meaning(cubemono.label(M=4, Nd=10, vectors=levels[1]["vectors"]), _cli_json(
        ["oracle", "--M", "4", "--Nd", "10", "--label-vectors", str(path)]), rel=1e-6)


def test_label_on_a_surface_and_bad_vectors():
    r = cubemono.label(M=5, Nd=8, surface="icosahedron", vectors=np.eye(cubemono_sites("icosahedron", 8), 6, dtype=complex))
    assert r["surface"] == "icosahedron" and r["dimension"] == 6
    with pytest.raises(ValueError, match="vectors: 10 x 2"):
        cubemono.label(M=4, Nd=10, vectors=np.zeros((10, 2), dtype=complex))
    with pytest.raises(ValueError, match="linearly dependent"):
        cubemono.label(M=4, Nd=4, vectors=np.ones((56, 2), dtype=complex))


def cubemono_sites(surface, nd):
    faces = {"tetrahedron": 4, "octahedron": 8, "icosahedron": 20}[surface]
    return faces * (nd - 1) ** 2 // 2 + 2


def _continuum_meaning(a, b):
    """Two processes' continuum studies: the wall time aside, equal to 1e-4 relative (the error
    bars are differences of fits, which move by 1e-7 relative when the energies move by rounding)."""
    a.pop("seconds"), b.pop("seconds")
    return _same_meaning(a, b, rel=1e-4)


def test_continuum_butterfly_and_corners_are_the_command_lines():
    assert _continuum_meaning(cubemono.continuum(M=2, Nd=[9, 11, 13, 15, 17]), _cli_json(["continuum", "--M", "2", "--Nd", "9,11,13,15,17"]))
    assert _continuum_meaning(cubemono.continuum(M=3, Nd="9,11,13,15,17", surface="octahedron"), _cli_json(
        ["continuum", "--M", "3", "--Nd", "9,11,13,15,17", "--surface", "octahedron"]))
    assert _same_meaning(cubemono.butterfly(Nd=4, Mmax=5), _cli_json(["butterfly", "--Nd", "4", "--Mmax", "5"]))
    assert _same_meaning(cubemono.butterfly(Nd=4, Mmin=2, Mmax=3, surface="tetrahedron"), _cli_json(
        ["butterfly", "--Nd", "4", "--Mmin", "2", "--Mmax", "3", "--surface", "tetrahedron"]))
    assert _same_meaning(cubemono.corners(M=4, Nd=12, manifolds=3), _cli_json(["corners", "--M", "4", "--Nd", "12", "--manifolds", "3"], code=1),
                         rel=1e-6)


def test_the_butterfly_is_the_hopping_matrixs_whole_spectrum():
    """Computed another way: numpy's dense eigvalsh of hamiltonian(kind='hofstadter')."""
    columns = cubemono.butterfly(Nd=5, Mmin=3, Mmax=4)["columns"]
    for c in columns:
        h = cubemono.hamiltonian(M=c["M"], Nd=5, kind="hofstadter").toarray()
        assert np.allclose(np.sort(c["energies"]), np.linalg.eigvalsh(h), atol=1e-10)


@pytest.mark.parametrize("python_call, cli_args", [
    (lambda: cubemono.butterfly(Nd=4, Mmax=55), ["butterfly", "--Nd", "4", "--Mmax", "55"]),
    (lambda: cubemono.butterfly(Nd=4, Mmin=3, Mmax=2), ["butterfly", "--Nd", "4", "--Mmin", "3", "--Mmax", "2"]),
    (lambda: cubemono.butterfly(Nd=30, Mmax=3, surface="icosahedron"), ["butterfly", "--Nd", "30", "--Mmax", "3", "--surface", "icosahedron"]),
    (lambda: cubemono.continuum(M=2, Nd=[9, 11]), ["continuum", "--M", "2", "--Nd", "9,11"]),
    (lambda: cubemono.continuum(M=2, Nd=[9, 11, 10, 13, 15]), ["continuum", "--M", "2", "--Nd", "9,11,10,13,15"]),
    (lambda: cubemono.continuum(M=2, Nd=[2, 11, 13, 15, 17]), ["continuum", "--M", "2", "--Nd", "2,11,13,15,17"]),
    (lambda: cubemono.corners(M=4, Nd=12, manifolds=0), ["corners", "--M", "4", "--Nd", "12", "--manifolds", "0"]),
    (lambda: cubemono.corners(M=-1, Nd=12, manifolds=3), ["corners", "--M", "-1", "--Nd", "12", "--manifolds", "3"]),
    (lambda: cubemono.oracle(M=2, Nd=1025, eigenvalues=[1.0]), ["oracle", "--M", "2", "--Nd", "1025", "--eigenvalues", "/dev/null"]),
    (lambda: cubemono.label(M=-1, Nd=10, vectors=np.eye(488, 1, dtype=complex)),
     ["oracle", "--M", "-1", "--Nd", "10", "--label-vectors", "/dev/null"]),
])
def test_the_studies_refuse_what_the_command_line_refuses(python_call, cli_args):
    with pytest.raises(ValueError) as e:
        python_call()
    assert str(e.value).replace("'", "") == _cli_error(cli_args).replace("'", "")

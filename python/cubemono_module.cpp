// The Python module: cubemono as a test oracle for Python solvers (SciPy, Kwant), a thin layer over
// the library. Matrices go out as scipy.sparse.csr_matrix in the documented site order; bad input
// raises ValueError (std::invalid_argument, mapped by pybind11).
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include <pybind11/numpy.h>

#include "cubemono/core/version.h"
#include "cubemono/analysis/butterfly.h"
#include "cubemono/analysis/claims.h"
#include "cubemono/analysis/continuum.h"
#include "cubemono/analysis/corner_states.h"
#include "cubemono/analysis/surface_figure_studies.h"
#include "cubemono/analysis/oracle.h"
#include "cubemono/group/branching.h"
#include "cubemono/group/character_table.h"
#include "cubemono/lattice/gauge_rotation.h"
#include "cubemono/output/analysis_report.h"
#include "cubemono/output/command_reports.h"
#include "cubemono/output/continuum_report.h"
#include "cubemono/output/surface_report.h"
#include "cubemono/spectrum/spectrum.h"

namespace py = pybind11;
using namespace cubemono;

namespace {

using CsrMatrix = Eigen::SparseMatrix<std::complex<double>, Eigen::RowMajor>;

HamiltonianKind kind_named(const std::string& name) {
  try {
    return parse_hamiltonian_kind(name);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("kind ") + e.what());
  }
}

// The command line's ranges and messages (check_lattice_request): M=-1 is refused as --M -1 is,
// never read as another problem.
GaugeField field(long M, long nd) {
  check_lattice_request(M, nd);
  return gauge_field(Rational(M), static_cast<int>(nd));
}

// The oracle's tolerance: None for the default (1e-8 ||H||), else a positive number, as --tolerance.
double tolerance_of(const std::optional<double>& tolerance) {
  if (!tolerance) return 0;
  if (!(*tolerance > 0) || !std::isfinite(*tolerance)) {
    char got[64];
    std::snprintf(got, sizeof got, "%g", *tolerance);
    throw std::invalid_argument(std::string("tolerance: must be a positive number, got ") + got);
  }
  return *tolerance;
}

// A Python object's type name, for messages.
std::string type_name(const py::handle& o) { return py::str(py::type::handle_of(o).attr("__name__")).cast<std::string>(); }

// The nlohmann JSON the command line prints, as Python dicts and lists (the reports' .json).
py::object to_python(const nlohmann::ordered_json& j) {
  switch (j.type()) {
    case nlohmann::ordered_json::value_t::null: return py::none();
    case nlohmann::ordered_json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::ordered_json::value_t::number_integer: return py::int_(j.get<long long>());
    case nlohmann::ordered_json::value_t::number_unsigned: return py::int_(j.get<unsigned long long>());
    case nlohmann::ordered_json::value_t::number_float: return py::float_(j.get<double>());
    case nlohmann::ordered_json::value_t::string: return py::str(j.get<std::string>());
    case nlohmann::ordered_json::value_t::array: {
      py::list out;
      for (const auto& e : j) out.append(to_python(e));
      return out;
    }
    case nlohmann::ordered_json::value_t::object: {
      py::dict out;
      for (const auto& [k, v] : j.items()) out[py::str(k)] = to_python(v);
      return out;
    }
    default: return py::none();
  }
}

py::dict named(long M, const std::vector<long>& multiplicity) {
  const CharacterTable& t = cached_character_table(group_for_monopole(M));
  py::dict out;
  for (std::size_t i = 0; i < multiplicity.size(); ++i)
    if (multiplicity[i] != 0) out[py::str(t.irrep_names[i])] = multiplicity[i];
  return out;
}

py::object label_or_none(const std::optional<std::string>& label) { return label ? py::object(py::str(*label)) : py::none(); }

py::dict branching_py(long M) { return named(M, branching(M).multiplicity); }

py::dict character_table_py(const std::string& group) {
  const CharacterTable& t = cached_character_table(group_named(group));
  std::vector<std::vector<std::string>> exact;
  std::vector<std::vector<double>> floating;
  for (const auto& row : t.irr) {
    exact.emplace_back();
    floating.emplace_back();
    for (const QSqrt2& v : row) {
      exact.back().push_back(to_string(v));
      floating.back().push_back(v.to_double());
    }
  }
  py::dict out;
  out["group"] = t.group;
  out["order"] = t.order;
  out["classes"] = t.class_names;
  out["class_sizes"] = t.class_sizes;
  out["irreps"] = t.irrep_names;
  out["characters"] = exact;
  out["characters_float"] = floating;
  return out;
}

CsrMatrix hamiltonian_py(long M, long nd, const std::string& kind) { return CsrMatrix(build_hamiltonian(field(M, nd), kind_named(kind))); }

std::vector<CsrMatrix> gauge_rotations_py(long M, long nd) {
  const GaugeField f = field(M, nd);
  std::vector<CsrMatrix> out;
  for (const GaugeRotation& u : gauge_rotations(f)) out.emplace_back(operator_matrix(f, u));
  return out;
}

// The sites' positions (x, y, z) on the cube of unit edge centred at the origin, N x 3, in the
// documented site order (the rows of `cubemono lattice --sites csv`).
Eigen::MatrixXd sites_py(long nd) {
  check_lattice_request(0, nd);
  const CubeLattice l = cube_lattice(static_cast<int>(nd));
  Eigen::MatrixXd out(static_cast<Eigen::Index>(l.sites.size()), 3);
  for (std::size_t i = 0; i < l.sites.size(); ++i)
    for (int c = 0; c < 3; ++c)
      out(static_cast<Eigen::Index>(i), c) = static_cast<double>(l.sites[i][static_cast<std::size_t>(c)]) / l.n - 0.5;
  return out;
}

// The 48 elements of 2O in the order of gauge_rotations: each unit quaternion (w, x, y, z) exactly
// (strings over Q(sqrt2)) and as floats, its conjugacy class (Table II's names) and its rotation
// R(q) in SO(3), v -> q v q*.
py::list group_elements_py() {
  const CubeGroup& g = cached_binary_octahedral();
  py::list out;
  for (std::size_t e = 0; e < g.lifts.size(); ++e) {
    const Quat& q = g.lifts[e];
    py::dict d;
    d["index"] = e;
    d["class"] = g.class_names[static_cast<std::size_t>(g.class_of[e])];
    d["quaternion"] = std::vector<double>{q.w.to_double(), q.x.to_double(), q.y.to_double(), q.z.to_double()};
    d["quaternion_exact"] = std::vector<std::string>{to_string(q.w), to_string(q.x), to_string(q.y), to_string(q.z)};
    Eigen::Matrix3d r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r(i, j) = g.rotations[e](static_cast<std::size_t>(i), static_cast<std::size_t>(j)).get_d();
    d["rotation"] = r;
    out.append(d);
  }
  return out;
}

// A solve that did not converge: a status, not a bug (Python's cubemono.NotConvergedError, a
// RuntimeError, with the solver's status and reason), as the command line's exit 1 is.
struct NotConverged : std::runtime_error {
  using std::runtime_error::runtime_error;
};

py::list spectrum_py(long M, long nd, long manifolds, const std::string& kind, bool vectors) {
  check_lattice_request(M, nd, manifolds);
  SpectrumOptions options;
  options.kind = kind_named(kind);
  options.keep_vectors = vectors;
  const SpectrumResult s = lowest_manifolds(M, static_cast<int>(nd), static_cast<std::size_t>(manifolds), options);
  if (s.solver.status != SolverStatus::Converged) throw NotConverged(solver_status_name(s.solver.status) + ": " + s.solver.detail);
  py::list out;
  Eigen::Index offset = 0;
  for (const Manifold& m : s.manifolds) {
    py::dict d;
    d["energy"] = m.energy;
    d["degeneracy"] = m.degeneracy;
    d["label"] = label_or_none(m.label);
    d["bound"] = m.label_bound;
    d["decomposition"] = named(M, m.multiplicity);
    const auto k = static_cast<Eigen::Index>(m.degeneracy);
    d["eigenvalues"] = Eigen::VectorXd(s.solver.values.segment(offset, k));
    d["residuals"] = Eigen::VectorXd(s.solver.residuals.segment(offset, k));
    if (vectors) d["vectors"] = Eigen::MatrixXcd(s.solver.vectors.middleCols(offset, k));
    offset += k;
    out.append(d);
  }
  return out;
}

// The oracle's answer for a list of eigenvalues, as a Python object with attributes.
struct EigenvalueReport {
  OracleReport r;
  bool consistent() const { return r.consistent(); }
  std::string repr() const {
    char line[256];
    std::snprintf(line, sizeof line, "<cubemono.OracleReport %s: %zu values, %zu missing, %zu extra, %s, %zu unmatched; tolerance %.3g%s%s>",
                  verdict_name(r.verdict()), r.values, r.missing, r.extra, r.cut ? "the top multiplet cut" : "none cut",
                  r.unmatched.size(), r.tolerance, r.undecided.empty() ? "" : "; undecided: ", r.undecided.c_str());
    return line;
  }
};

struct ClaimsAnswer {
  ClaimsReport r;
  bool consistent() const { return r.verdict() == Verdict::Holds; }
  std::string repr() const {
    auto list = [](const std::vector<std::size_t>& v) {
      std::string out = "[";
      for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + std::to_string(v[i] + 1);
      return out + "]";
    };
    return std::string("<cubemono.ClaimsReport ") + verdict_name(r.verdict()) + ": " + std::to_string(r.findings.size()) +
           " claims; missing manifolds " + list(r.unclaimed) + ", claimed twice " + list(r.claimed_twice) +
           "; lowest Landau level " + (r.lowest_landau_level ? std::string(verdict_name(*r.lowest_landau_level)) : std::string("not reached")) +
           (r.undecided.empty() ? "" : "; undecided: " + r.undecided) + ">";
  }
  std::vector<std::size_t> refuted_labels() const {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < r.findings.size(); ++i)
      if (r.findings[i].label == Verdict::Fails || (r.findings[i].vectors && *r.findings[i].vectors == Verdict::Fails)) out.push_back(i);
    return out;
  }
};

// One claim from a dict with the claims file's keys and types (io/claims_file.h): unknown keys, a
// missing key or a value of the wrong type is a ValueError naming the place, as the file's are.
Claim claim_from(const py::handle& item, const std::string& where) {
  if (!py::isinstance<py::dict>(item)) throw std::invalid_argument(where + ": expected a dict, got " + type_name(item));
  const py::dict c = py::reinterpret_borrow<py::dict>(item);
  for (const auto& [key, value] : c) {
    const std::string k = py::isinstance<py::str>(key) ? key.cast<std::string>() : std::string(py::repr(key));
    if (k != "energy" && k != "degeneracy" && k != "label" && k != "vectors") throw std::invalid_argument(where + ": unknown key '" + k + "'");
  }
  for (const char* key : {"energy", "degeneracy", "label"})
    if (!c.contains(key)) throw std::invalid_argument(where + ": the key '" + std::string(key) + "' is missing");
  Claim k;
  const py::handle e = c["energy"], d = c["degeneracy"], l = c["label"];
  if (py::isinstance<py::bool_>(e) || !(py::isinstance<py::float_>(e) || py::isinstance<py::int_>(e)))
    throw std::invalid_argument(where + ".energy: expected a number, got " + type_name(e));
  k.energy = e.cast<double>();
  if (py::isinstance<py::bool_>(d) || !py::isinstance<py::int_>(d))
    throw std::invalid_argument(where + ".degeneracy: expected an integer, got " + std::string(py::repr(d)));
  const long long degeneracy = d.cast<long long>();
  if (degeneracy < 1) throw std::invalid_argument(where + ".degeneracy must be at least 1");
  k.degeneracy = static_cast<std::size_t>(degeneracy);
  if (!py::isinstance<py::str>(l)) throw std::invalid_argument(where + ".label: expected a string, got " + type_name(l));
  k.label = l.cast<std::string>();
  if (c.contains("vectors")) {
    const py::handle v = c["vectors"];
    if (!py::isinstance<py::array>(v))
      throw std::invalid_argument(where + ".vectors: expected a NumPy array (N x degeneracy, complex), got " + type_name(v));
    try {
      k.vectors = v.cast<Eigen::MatrixXcd>();
    } catch (const py::cast_error&) {
      throw std::invalid_argument(where + ".vectors: expected a two-dimensional array of numbers");
    }
  }
  return k;
}

py::object oracle_py(long M, long nd, std::optional<std::vector<double>> eigenvalues, std::optional<py::list> claims,
                     const std::string& kind, std::optional<double> tolerance) {
  if (eigenvalues.has_value() == claims.has_value()) throw std::invalid_argument("give exactly one of eigenvalues= and claims=");
  check_lattice_request(M, nd);
  const double t = tolerance_of(tolerance);
  if (eigenvalues) return py::cast(EigenvalueReport{compare_with_spectrum(*eigenvalues, M, static_cast<int>(nd), kind_named(kind), t)});
  ClaimSet set;
  set.M = M;
  set.nd = static_cast<int>(nd);
  set.kind = kind_named(kind);
  for (std::size_t i = 0; i < claims->size(); ++i) set.claims.push_back(claim_from((*claims)[i], "claims[" + std::to_string(i) + "]"));
  return py::cast(ClaimsAnswer{judge_claims(set, t)});
}

// The lattice of a request: the cube's (check_lattice_request) or a surface's mesh.
ClaimSet lattice_of(long M, long nd, const std::string& kind, const std::string& surface) {
  ClaimSet where;
  where.surface = surface;
  where.M = M;
  where.nd = static_cast<int>(nd);
  where.kind = kind_named(kind);
  if (nd < 2 || nd > std::numeric_limits<int>::max()) check_lattice_request(M, nd);
  check_claim_lattice(where);
  return where;
}

py::object label_py(long M, long nd, const Eigen::MatrixXcd& vectors, const std::string& kind, const std::string& surface,
                    std::optional<double> tolerance) {
  return to_python(json_vector_labels(label_vectors(lattice_of(M, nd, kind, surface), vectors, tolerance_of(tolerance))));
}

// The ladder as the command line's --Nd takes it: a list of integers or the comma-separated text.
std::vector<int> ladder_of(const py::object& nd) {
  if (nd.is_none()) return default_continuum_ladder();
  std::string text;
  if (py::isinstance<py::str>(nd)) {
    text = nd.cast<std::string>();
  } else {
    for (const py::handle& item : nd) {
      if (py::isinstance<py::bool_>(item) || !py::isinstance<py::int_>(item))
        throw std::invalid_argument("Nd: each N_d must be an integer, got " + std::string(py::repr(item)));
      text += (text.empty() ? "" : ",") + std::string(py::str(item));
    }
  }
  try {
    return parse_nd_ladder(text);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("Nd: ") + e.what());
  }
}

py::object continuum_py(long M, const py::object& nd, long manifolds, const std::string& kind, const std::string& surface) {
  if (manifolds < 0 || manifolds > 1000) throw std::invalid_argument("manifolds: " + range_message(0, 1000, std::to_string(manifolds)));
  ContinuumOptions options;
  options.ladder = ladder_of(nd);
  options.manifolds = static_cast<std::size_t>(manifolds);
  options.kind = kind_named(kind);
  options.surface = surface;
  return to_python(json_continuum(continuum_limit(M, options)));
}

py::object butterfly_py(long nd, long mmin, long mmax, const std::string& kind, const std::string& surface) {
  if (nd < 2 || nd > 1024) throw std::invalid_argument("Nd: " + range_message(2, kMaxButterflyNd, std::to_string(nd)));
  check_butterfly_request(surface, static_cast<int>(nd), mmin, mmax);
  if (surface != "cube") {
    if (kind != "hofstadter") throw std::invalid_argument("kind: the " + surface + "'s butterfly is of its hopping matrix -A_U ('hofstadter')");
    return to_python(json_surface_butterfly(surface, static_cast<int>(nd), surface_butterfly(surface, static_cast<int>(nd), mmin, mmax)));
  }
  const HamiltonianKind k = kind_named(kind);
  if (k == HamiltonianKind::Continuum) throw std::invalid_argument("kind: the butterfly is of 'hofstadter' (-A_U) or 'onsite' (D - A_U)");
  return to_python(json_butterfly(static_cast<int>(nd), k, hofstadter_butterfly(static_cast<int>(nd), mmin, mmax, k)));
}

py::object corners_py(long M, long nd, long manifolds, const std::string& kind, const std::string& surface) {
  lattice_of(M, nd, kind, surface);
  if (manifolds < 1 || manifolds > kMaxManifolds) throw std::invalid_argument("manifolds: " + range_message(1, kMaxManifolds, std::to_string(manifolds)));
  if (surface != "cube") {
    const VertexStateStudy v = vertex_state_study(surface, M, static_cast<int>(nd), static_cast<std::size_t>(manifolds));
    if (v.spectrum.solver.status != SolverStatus::Converged)
      throw NotConverged(solver_status_name(v.spectrum.solver.status) + ": " + v.spectrum.solver.detail);
    return to_python(json_vertex_states(v));
  }
  const CornerStudy c = corner_study(M, static_cast<int>(nd), static_cast<std::size_t>(manifolds), kind_named(kind));
  if (!c.report) throw NotConverged(solver_status_name(c.spectrum.solver.status) + ": " + c.spectrum.solver.detail);
  return to_python(json_corner_states(c.spectrum, *c.report));
}

}  // namespace

PYBIND11_MODULE(cubemono, m) {
  m.doc() = "cubemono: the exact group theory and a certified spectrum of Landau levels on the surface of a cube, "
            "as a test oracle for other solvers. Every lattice argument is keyword-only (M=, Nd=), so that no call "
            "depends on an argument order. Units: the cube (or solid) has edge 1; energies are eigenvalues of "
            "-(grad - iA)^2 (hbar^2/2m = 1, charge 1), so the lowest Landau level sits at B = pi M / 3 on the cube "
            "(the flux per face); N_d points per edge, spacing h = 1/(N_d - 1). Hopping matrices (kind='hofstadter') "
            "are in units of the hopping.";
  // What made a result, as the command line's --version and JSON record it (core/version.h).
  m.attr("__version__") = version();
  m.attr("__commit__") = commit();
  m.def("branching", &branching_py, py::arg("M"), "The decomposition of D^(M/2) into irreps of O (M even) or 2O (M odd).");
  m.def("character_table", &character_table_py, py::arg("group"), "The character table of 'O' or '2O', derived exactly.");
  m.def("hamiltonian", &hamiltonian_py, py::kw_only(), py::arg("M"), py::arg("Nd"), py::arg("kind") = "continuum",
        "The lattice Hamiltonian as a scipy.sparse.csr_matrix in the documented site order: kind 'continuum' "
        "(N_d-1)^2 (deg - A_U), the paper's discretization of -(grad - iA)^2 on the unit-edge cube (energies in "
        "1/edge^2), 'hofstadter' -A_U (units of the hopping), 'onsite' D - A_U. Flux M pi / (3 (N_d-1)^2) per plaquette.");
  m.def("gauge_rotations", &gauge_rotations_py, py::kw_only(), py::arg("M"), py::arg("Nd"),
        "The 48 gauge-modified rotations (indexed like 2O) as scipy.sparse.csr_matrix.");
  m.def("sites", &sites_py, py::kw_only(), py::arg("Nd"),
        "The site positions (x, y, z) as an N x 3 float array, on the cube of unit edge centred at the origin (faces "
        "at +-1/2, lattice spacing 1/(Nd-1)), in the documented site order: row i is the site of row/column i of "
        "hamiltonian() and of `cubemono lattice --sites csv`.");
  m.def("group_elements", &group_elements_py,
        "The 48 elements of 2O in the order of gauge_rotations(): index, class (Table II's names), the unit "
        "quaternion (w, x, y, z) as floats and exactly, and its rotation R(q) (3 x 3, v -> q v q*).");
  py::register_exception<NotConverged>(m, "NotConvergedError", PyExc_RuntimeError);
  m.def("spectrum", &spectrum_py, py::kw_only(), py::arg("M"), py::arg("Nd"), py::arg("manifolds"), py::arg("kind") = "continuum",
        py::arg("vectors") = false,
        "The lowest manifolds: energy (1/edge^2 for kind 'continuum', the hopping for the others), degeneracy, "
        "label (None if undecided), bound (on the traces' and multiplicities' errors; a label is given only below 1/2), decomposition, eigenvalues, "
        "residuals (||H v - E v||, energy units), and vectors (N x degeneracy, orthonormal) if asked for; label() gives "
        "their C4 eigenvalues. Raises cubemono.NotConvergedError (a RuntimeError) "
        "with the solver's status and reason if the solver did not converge, ValueError for bad input.");
  py::class_<EigenvalueReport>(m, "OracleReport")
      .def_property_readonly("consistent", &EigenvalueReport::consistent)
      .def_property_readonly("missing", [](const EigenvalueReport& e) { return e.r.missing; })
      .def_property_readonly("extra", [](const EigenvalueReport& e) { return e.r.extra; })
      .def_property_readonly("cut", [](const EigenvalueReport& e) { return e.r.cut; })
      .def_property_readonly("unmatched", [](const EigenvalueReport& e) { return e.r.unmatched; })
      .def_property_readonly("tolerance", [](const EigenvalueReport& e) { return e.r.tolerance; })
      .def_property_readonly("max_deviation", [](const EigenvalueReport& e) { return e.r.max_deviation; })
      .def_property_readonly("manifolds", [](const EigenvalueReport& e) {
        py::list out;
        for (const OracleManifold& om : e.r.manifolds) {
          py::dict d;
          d["energy"] = om.energy;
          d["degeneracy"] = om.degeneracy;
          d["label"] = label_or_none(om.label);
          d["found"] = om.found;
          out.append(d);
        }
        return out;
      })
      .def_property_readonly("json", [](const EigenvalueReport& e) { return to_python(json_oracle_report(e.r)); },
                             "The command line's JSON report (oracle --format json) as dicts, with its keys and numbering.")
      .def("__repr__", &EigenvalueReport::repr)
      .def("__bool__", &EigenvalueReport::consistent);
  py::class_<ClaimsAnswer>(m, "ClaimsReport")
      .def_property_readonly("consistent", &ClaimsAnswer::consistent)
      .def_property_readonly("missing", [](const ClaimsAnswer& a) { return a.r.unclaimed; })
      .def_property_readonly("claimed_twice", [](const ClaimsAnswer& a) { return a.r.claimed_twice; })
      .def_property_readonly("refuted_labels", &ClaimsAnswer::refuted_labels)
      .def_property_readonly("lowest_landau_level", [](const ClaimsAnswer& a) -> py::object {
        if (!a.r.lowest_landau_level) return py::none();
        return py::bool_(*a.r.lowest_landau_level == Verdict::Holds);
      })
      .def_property_readonly("findings", [](const ClaimsAnswer& a) {
        py::list out;
        for (const ClaimFinding& f : a.r.findings) {
          py::dict d;
          d["matched"] = f.manifold ? py::object(py::int_(*f.manifold)) : py::none();
          d["energy"] = verdict_name(f.energy);
          d["degeneracy"] = verdict_name(f.degeneracy);
          d["label"] = verdict_name(f.label);
          d["cubemono_label"] = label_or_none(f.cubemono_label);
          d["vectors"] = f.vectors ? py::object(py::str(verdict_name(*f.vectors))) : py::none();
          d["vector_label"] = label_or_none(f.vector_label);
          out.append(d);
        }
        return out;
      })
      .def_property_readonly("json", [](const ClaimsAnswer& a) { return to_python(json_claims(a.r)); },
                             "The command line's JSON report (oracle --claims --format json) as dicts: its keys, 1-based "
                             "manifold numbers, deviations, bounds, verdicts and reasons.")
      .def("__repr__", &ClaimsAnswer::repr)
      .def("__bool__", &ClaimsAnswer::consistent);
  m.def("label", &label_py, py::kw_only(), py::arg("M"), py::arg("Nd"), py::arg("vectors"), py::arg("kind") = "continuum",
        py::arg("surface") = "cube", py::arg("tolerance") = py::none(),
        "Label your own vectors without claiming a label (oracle --label-vectors): vectors is an N x d complex array "
        "(columns spanning the space to label, in the documented site order). Returns the command line's JSON as a "
        "dict: the span's Ritz values and residuals (energies in units of 1/edge^2: eigenvalues of -(grad - iA)^2 on the "
        "unit-edge surface), the certified manifold it lies in ('manifold', 1-based, None if none), its own 'label' "
        "(None if undecided) with its 'label_bound', its 'decomposition', and 'rotation_eigenvalues' [re, im] of the "
        "rotation named in 'rotation' (the cube: C4 about +z; a surface: C_k about its vertex 0) compressed to the span "
        "-- the lambda of the vectors (on an invariant span, lambda^4 = (-1)^M on the cube). tolerance: energy, None for 1e-8 ||H||.");
  m.def("continuum", &continuum_py, py::kw_only(), py::arg("M"), py::arg("Nd") = py::none(), py::arg("manifolds") = 0,
        py::arg("kind") = "continuum", py::arg("surface") = "cube",
        "The continuum limit (cubemono continuum --M): the lowest levels at a ladder of N_d (a list of integers or "
        "'17,21,...'; None for the default 17,21,25,33,41,49,65,81), each extrapolated to h = 1/(N_d - 1) -> 0 with an "
        "error bar (an estimate, not a bound), and the lowest Landau level's splittings and mean minus B with a "
        "conclusion. Energies in units of 1/edge^2 (B = pi M / 3 on the cube, 2 pi M / area on a surface). "
        "manifolds: levels to follow, 0 for the LLL's and four more. Returns the command line's JSON as a dict.");
  m.def("butterfly", &butterfly_py, py::kw_only(), py::arg("Nd"), py::arg("Mmin") = 0, py::arg("Mmax"), py::arg("kind") = "hofstadter",
        py::arg("surface") = "cube",
        "Every eigenvalue of the hopping matrix for M = Mmin..Mmax (cubemono butterfly): kind 'hofstadter' (-A_U, "
        "energies in units of the hopping) or 'onsite' (D - A_U, the cube only); flux per plaquette 2 pi M / P (P = 6 "
        "(N_d-1)^2 on the cube: one period M = 0..P). Returns the command line's JSON as a dict: columns of M, flux "
        "(over 2 pi) and energies.");
  m.def("corners", &corners_py, py::kw_only(), py::arg("M"), py::arg("Nd"), py::arg("manifolds"), py::arg("kind") = "continuum",
        py::arg("surface") = "cube",
        "The corner (vertex) states against their exact irreps (cubemono corners): the corner representations induced "
        "from the gauge phases at the corners, each manifold's corner weight (probability within a radius of a corner) "
        "and whether the corner-localized ones hold the predicted states. Energies as in spectrum(). Returns the "
        "command line's JSON as a dict; raises NotConvergedError if the solver did not converge.");
  m.def("oracle", &oracle_py, py::kw_only(), py::arg("M"), py::arg("Nd"), py::arg("eigenvalues") = py::none(),
        py::arg("claims") = py::none(), py::arg("kind") = "continuum", py::arg("tolerance") = py::none(),
        "Judge another solver's eigenvalues (a list) or labelled claims (a list of dicts with energy, degeneracy, "
        "label and optionally vectors) against cubemono's certified spectrum; the report's `consistent` says whether "
        "they pass.");
}

#include "cubemono/analysis/claims.h"

#include <cctype>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include <functional>

#include <Eigen/Eigenvalues>

#include "cubemono/analysis/oracle.h"
#include "cubemono/lattice/hamiltonian.h"
#include "cubemono/lattice/gauge_field.h"
#include "cubemono/surface/surface_group.h"
#include "cubemono/lattice/gauge_rotation.h"
#include "cubemono/group/branching.h"
#include "cubemono/group/character_table.h"
#include "cubemono/spectrum/surface_spectrum.h"
#include "cubemono/surface/surface_hamiltonian.h"
#include "cubemono/surface/surface_rotation.h"
#include "cubemono/surface/surface_mesh.h"

namespace cubemono {

namespace {

long dimension_of(const LabelTable& t, const std::vector<long>& multiplicity) {
  long d = 0;
  for (std::size_t i = 0; i < multiplicity.size(); ++i) d += multiplicity[i] * t.dimensions[i];
  return d;
}

// A manifold's label from an orthonormal basis, its Ritz values and residuals, and its gaps: the
// cube's through its class actions, a surface's through the traces of its operators.
using Labeller = std::function<Manifold(const Eigen::MatrixXcd&, const Eigen::VectorXd&, const Eigen::VectorXd&, double, double)>;

// The orthonormalized span of `vectors` in the Ritz basis of h, with its Ritz values and residuals.
struct RitzSpan {
  Eigen::MatrixXcd basis;
  Eigen::VectorXd values, residuals;
};

RitzSpan ritz_span(const Eigen::MatrixXcd& vectors, const SparseComplex& h) {
  Eigen::HouseholderQR<Eigen::MatrixXcd> qr(vectors);
  const Eigen::MatrixXcd q = qr.householderQ() * Eigen::MatrixXcd::Identity(vectors.rows(), vectors.cols());
  const Eigen::MatrixXcd hq = h * q;
  const Eigen::MatrixXcd g = q.adjoint() * hq;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> ritz(g);
  RitzSpan out{q * ritz.eigenvectors(), ritz.eigenvalues(), Eigen::VectorXd(ritz.eigenvalues().size())};
  for (Eigen::Index i = 0; i < out.values.size(); ++i)
    out.residuals[i] = (h * out.basis.col(i) - out.values[i] * out.basis.col(i)).norm();
  return out;
}

// The span's own label, with the gaps of the manifold m it lies near: the rest of the spectrum is
// as far as m's neighbours, less the offset of the Ritz values from m.
Manifold span_label(const RitzSpan& span, const Manifold& m, const Labeller& label) {
  const double offset = std::max(std::abs(span.values.maxCoeff() - m.energy), std::abs(span.values.minCoeff() - m.energy));
  return label(span.basis, span.values, span.residuals, m.gap_below - offset, m.gap_above - offset);
}

// The claimed vectors' own label: their span, orthonormalized, with cubemono's H and gaps.
void label_claimed_vectors(const Claim& k, const std::vector<long>& claimed, const Manifold& m, const SparseComplex& h, const Labeller& label,
                           ClaimFinding& out) {
  const Manifold own = span_label(ritz_span(*k.vectors, h), m, label);
  out.vector_label = own.label;
  out.vector_bound = own.label_bound;
  if (!own.label) out.vectors = Verdict::Inconclusive;
  else out.vectors = own.multiplicity == claimed ? Verdict::Holds : Verdict::Fails;
}

// What labelling claimed vectors needs: H and the labeller (they keep the field and operators).
struct VectorLabelling {
  SparseComplex h;
  Labeller label;
};

VectorLabelling cube_labelling(const ClaimSet& c, double neighbour_error) {
  auto f = std::make_shared<GaugeField>(gauge_field(Rational(c.M), c.nd));
  auto actions = std::make_shared<std::vector<ClassAction>>(class_actions(*f, gauge_rotations(*f), group_for_monopole(c.M)));
  VectorLabelling out{build_hamiltonian(*f, c.kind), {}};
  out.label = [f, actions, neighbour_error](const Eigen::MatrixXcd& basis, const Eigen::VectorXd& values, const Eigen::VectorXd& residuals,
                                            double below, double above) {
    return label_manifold(*f, *actions, basis, values, residuals, below, above, neighbour_error);
  };
  return out;
}

VectorLabelling surface_labelling(const ClaimSet& c, double neighbour_error) {
  const auto solid = cached_platonic_solid(c.surface);
  const auto mesh = std::make_shared<const SurfaceMesh>(surface_mesh(solid, c.nd));
  const SurfaceGaugeField f = surface_gauge_field(mesh, make_rational(c.M));
  const SurfaceGroup g = surface_group(*solid);
  const std::vector<SurfaceRotation> ops = surface_rotations(f, g);
  // The operators of one element per class, as site actions (image, phase at the target).
  auto actions = std::make_shared<std::vector<std::pair<std::vector<int>, std::vector<std::complex<double>>>>>();
  for (int e : surface_class_representatives(c.surface, g, c.M)) {
    const SurfaceRotation& u = ops[static_cast<std::size_t>(e)];
    actions->emplace_back(u.image, unit_phases(u.phase, f.D));
  }
  const LabelTable* table = &surface_label_table(c.surface, c.M);
  const long M = c.M;
  VectorLabelling out{build_surface_hamiltonian(f), {}};
  out.label = [actions, table, M, neighbour_error](const Eigen::MatrixXcd& basis, const Eigen::VectorXd& values,
                                                   const Eigen::VectorXd& residuals, double below, double above) {
    std::vector<std::complex<double>> traces;
    for (const auto& [image, phase] : *actions) traces.push_back(restricted_trace(image, phase, basis));
    return label_from_traces(*table, M, std::move(traces), values, residuals, static_cast<std::size_t>(basis.rows()), below, above,
                             neighbour_error);
  };
  return out;
}

const LabelTable& table_of(const ClaimSet& c) { return c.surface == "cube" ? cube_label_table(c.M) : surface_label_table(c.surface, c.M); }

std::vector<long> parse_claim_label(const ClaimSet& c, const std::string& label) {
  return c.surface == "cube" ? parse_label(c.M, label) : parse_label(c.surface, c.M, label);
}

}  // namespace

std::size_t claim_site_count(const std::string& surface, int nd) {
  return surface == "cube" ? cube_site_count(nd) : surface_mesh_site_count(*cached_platonic_solid(surface), nd);
}

void check_claim_lattice(const ClaimSet& c) {
  if (c.surface == "cube") check_lattice_request(c.M, c.nd);
  if (c.surface != "cube") {
    const auto solid = cached_platonic_solid(c.surface);  // names an unknown solid
    if (solid->face_size() != 3)
      throw std::invalid_argument("claims: surface '" + c.surface + "' is not meshed (the cube, tetrahedron, octahedron or icosahedron)");
    if (c.kind != HamiltonianKind::Continuum)
      throw std::invalid_argument("claims: hamiltonian '" + hamiltonian_kind_name(c.kind) + "' is the cube's only; the " + c.surface +
                                  " has the continuum one");
    if (c.nd < 2 || c.nd > kMaxSurfaceNd)
      throw std::invalid_argument("claims: Nd " + std::to_string(c.nd) + " is outside 2.." + std::to_string(kMaxSurfaceNd) + " on the " +
                                  c.surface);
    if (c.M < 0 || c.M > kMaxLatticeM)
      throw std::invalid_argument("claims: M on the " + c.surface + ": " + range_message(0, kMaxLatticeM, std::to_string(c.M)));
  }
}

void check_claims(const ClaimSet& c) {
  check_claim_lattice(c);
  if (c.claims.empty()) throw std::invalid_argument("claims: no manifolds claimed");
  const std::size_t n = claim_site_count(c.surface, c.nd);
  for (std::size_t i = 0; i < c.claims.size(); ++i) {
    const Claim& k = c.claims[i];
    const std::string where = "claims: manifolds[" + std::to_string(i) + "]";
    if (!std::isfinite(k.energy)) throw std::invalid_argument(where + ".energy is not a finite number");
    if (k.degeneracy == 0) throw std::invalid_argument(where + ".degeneracy must be at least 1");
    try {
      parse_claim_label(c, k.label);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(where + ".label: " + e.what());
    }
    if (k.vectors && (static_cast<std::size_t>(k.vectors->rows()) != n ||
                      static_cast<std::size_t>(k.vectors->cols()) != k.degeneracy))
      throw std::invalid_argument(where + ".vectors: " + std::to_string(k.vectors->rows()) + " x " +
                                  std::to_string(k.vectors->cols()) + ", but the N_d = " + std::to_string(c.nd) +
                                  (c.surface == "cube" ? std::string(" lattice") : " " + c.surface + " mesh") + " has " + std::to_string(n) + " sites and the degeneracy is " +
                                  std::to_string(k.degeneracy));
    if (k.vectors && !k.vectors->allFinite()) throw std::invalid_argument(where + ".vectors: not all entries are finite");
  }
}

std::vector<long> parse_label(long M, const std::string& label) {
  const CharacterTable& t = cached_character_table(group_for_monopole(M));
  std::vector<long> out(t.irrep_names.size(), 0);
  std::size_t start = 0;
  if (label.empty()) throw std::invalid_argument("an empty label");
  while (start <= label.size()) {
    const std::size_t plus = label.find('+', start);
    const std::string part = label.substr(start, plus == std::string::npos ? std::string::npos : plus - start);
    std::size_t digits = 0;
    while (digits < part.size() && std::isdigit(static_cast<unsigned char>(part[digits]))) ++digits;
    const std::string name = part.substr(digits);
    if (digits > 6 || (digits > 0 && part[0] == '0')) throw std::invalid_argument("'" + part + "' has a bad multiplicity");
    std::size_t i = 0;
    while (i < t.irrep_names.size() && t.irrep_names[i] != name) ++i;
    if (i == t.irrep_names.size())
      throw std::invalid_argument("'" + name + "' is not an irrep of " + t.group + " (the group of M = " + std::to_string(M) + ")");
    out[i] += digits ? std::stol(part.substr(0, digits)) : 1;
    if (plus == std::string::npos) break;
    start = plus + 1;
  }
  return out;
}

std::vector<long> parse_label(const std::string& surface, long M, const std::string& label) {
  const LabelTable& t = surface_label_table(surface, M);
  std::vector<long> out(t.irrep_names.size(), 0);
  if (label.empty()) throw std::invalid_argument("an empty label");
  // The group of M: 2G for odd M (all of its irreps), G for even M (the non-spinorial ones; the
  // tables of T and I are those of 2T and 2I, read with the parity rule).
  const std::string group = M % 2 != 0 || t.group.empty() || t.group[0] != '2' ? t.group : t.group.substr(1);
  auto index = [&](const std::string& name) {
    std::size_t i = 0;
    while (i < t.irrep_names.size() && (t.irrep_names[i] != name || (M % 2 == 0 && t.spinorial[i]))) ++i;
    return i;
  };
  std::size_t start = 0;
  while (true) {
    const std::size_t plus = label.find('+', start);
    const std::string part = label.substr(start, plus == std::string::npos ? std::string::npos : plus - start);
    // A name as it stands ("1E", "T"), "k name" ("2 1E"), or k run into a name without a leading digit ("2T").
    std::size_t i = index(part);
    long k = 1;
    if (i == t.irrep_names.size()) {
      std::size_t digits = 0;
      while (digits < part.size() && std::isdigit(static_cast<unsigned char>(part[digits]))) ++digits;
      const bool spaced = digits < part.size() && part[digits] == ' ';
      const std::string name = part.substr(digits + (spaced ? 1 : 0));
      if (digits == 0 || digits > 6 || part[0] == '0') throw std::invalid_argument("'" + part + "' is not an irrep of " + group +
                                                                                  " (the group of M = " + std::to_string(M) + ") or a multiple of one");
      i = index(name);
      if (i == t.irrep_names.size() || (!spaced && std::isdigit(static_cast<unsigned char>(name.empty() ? 'x' : name[0]))))
        throw std::invalid_argument("'" + part + "' is not an irrep of " + group + " (the group of M = " + std::to_string(M) +
                                    ") or a multiple of one");
      k = std::stol(part.substr(0, digits));
    }
    out[i] += k;
    if (plus == std::string::npos) break;
    start = plus + 1;
  }
  return out;
}

Verdict ClaimFinding::verdict() const {
  Verdict v = combine(combine(energy, degeneracy), label);
  return vectors ? combine(v, *vectors) : v;
}

Verdict ClaimsReport::verdict() const {
  if (!undecided.empty()) return Verdict::Inconclusive;
  Verdict v = unclaimed.empty() && claimed_twice.empty() ? Verdict::Holds : Verdict::Fails;
  for (const ClaimFinding& f : findings) v = combine(v, f.verdict());
  return lowest_landau_level ? combine(v, *lowest_landau_level) : v;
}

ClaimsReport judge_claims(const ClaimSet& claims, double tolerance) {
  const bool cube = claims.surface == "cube";
  if (cube) check_spectrum_request(claims.nd, 1);
  check_claims(claims);
  ClaimsReport r;
  r.claims = claims;
  for (Claim& k : r.claims.claims) k.vectors.reset();
  double top = -std::numeric_limits<double>::infinity();
  for (const Claim& k : claims.claims) top = std::max(top, k.energy);
  const SpectrumResult s = cube ? spectrum_through(claims.M, claims.nd, claims.kind, top, claims.claims.size() + 1, tolerance, r.tolerance)
                                : surface_spectrum_through(claims.surface, claims.M, claims.nd, top, claims.claims.size() + 1, tolerance,
                                                           r.tolerance);
  if (s.solver.status != SolverStatus::Converged) {
    r.undecided = "cubemono's solver did not converge: " + s.solver.detail;
    return r;
  }
  std::vector<std::size_t> range;  // cubemono's manifolds at or below the top claim
  for (std::size_t k = 0; k < s.manifolds.size(); ++k)
    if (s.manifolds[k].energy - s.manifolds[k].spread <= top + r.tolerance) range.push_back(k);
  for (std::size_t k : range) r.manifold_energies.push_back(s.manifolds[k].energy);

  bool want_vectors = false;
  for (const Claim& k : claims.claims) want_vectors = want_vectors || k.vectors.has_value();
  VectorLabelling vl;
  if (want_vectors)
    vl = cube ? cube_labelling(claims, s.solver.residual_tolerance) : surface_labelling(claims, s.solver.residual_tolerance);
  const LabelTable& table = table_of(claims);

  std::vector<int> matches(s.manifolds.size(), 0);
  std::vector<std::vector<long>> claimed_all;  // each claim's multiplicities, parsed once
  for (const Claim& k : claims.claims) {
    ClaimFinding out;
    std::size_t best = 0;
    for (std::size_t m = 1; m < s.manifolds.size(); ++m)
      if (std::abs(k.energy - s.manifolds[m].energy) < std::abs(k.energy - s.manifolds[best].energy)) best = m;
    const Manifold& m = s.manifolds[best];
    out.deviation = std::abs(k.energy - m.energy);
    const std::vector<long>& claimed = claimed_all.emplace_back(parse_claim_label(claims, k.label));
    if (out.deviation <= r.tolerance + m.spread) {
      out.manifold = best;
      ++matches[best];
      out.energy = Verdict::Holds;
      out.cubemono_degeneracy = m.degeneracy;
      out.cubemono_label = m.label;
      const bool sums = dimension_of(table, claimed) == static_cast<long>(k.degeneracy);
      out.degeneracy = sums && k.degeneracy == m.degeneracy ? Verdict::Holds : Verdict::Fails;
      out.label = !m.label ? Verdict::Inconclusive : claimed == m.multiplicity ? Verdict::Holds : Verdict::Fails;
      if (k.vectors) label_claimed_vectors(k, claimed, m, vl.h, vl.label, out);
    } else if (k.vectors) {
      out.vectors = Verdict::Inconclusive;  // no certified manifold to compare the span with
    }
    r.findings.push_back(out);
  }
  for (std::size_t k : range) {
    if (matches[k] == 0) r.unclaimed.push_back(k);
    if (matches[k] > 1) r.claimed_twice.push_back(k);
  }

  // The lowest Landau level: cubemono's first manifolds holding M + 1 states, if the claims reach it.
  const auto covering = manifolds_covering(s.manifolds, static_cast<std::size_t>(claims.M + 1));
  if (covering && *covering <= range.size()) {
    const std::size_t level = *covering;
    const std::vector<long> rule = cube ? branching(claims.M).multiplicity : surface_branching(claims.surface, claims.M);
    std::vector<long> content(rule.size(), 0);
    bool complete = true;
    for (std::size_t m = 0; m < level; ++m) complete = complete && matches[m] == 1;
    for (std::size_t i = 0; i < claims.claims.size(); ++i)
      if (r.findings[i].manifold && *r.findings[i].manifold < level)
        for (std::size_t g = 0; g < content.size(); ++g) content[g] += claimed_all[i][g];
    r.lowest_landau_level = complete && content == rule ? Verdict::Holds : Verdict::Fails;
  }
  return r;
}

VectorLabelReport label_vectors(const ClaimSet& where, const Eigen::MatrixXcd& vectors, double tolerance) {
  check_claim_lattice(where);
  const std::size_t n = claim_site_count(where.surface, where.nd);
  const std::string mesh = where.surface == "cube" ? std::string("lattice") : where.surface + " mesh";
  if (vectors.cols() < 1 || static_cast<std::size_t>(vectors.rows()) != n || static_cast<std::size_t>(vectors.cols()) > n)
    throw std::invalid_argument("vectors: " + std::to_string(vectors.rows()) + " x " + std::to_string(vectors.cols()) + ", but the N_d = " +
                                std::to_string(where.nd) + " " + mesh + " has " + std::to_string(n) + " sites (N x d, d >= 1 columns)");
  if (!vectors.allFinite()) throw std::invalid_argument("vectors: not all entries are finite");
  if (Eigen::HouseholderQR<Eigen::MatrixXcd>(vectors).matrixQR().diagonal().cwiseAbs().minCoeff() <= 1e-12 * vectors.norm())
    throw std::invalid_argument("vectors: the columns are linearly dependent (their span has a smaller dimension)");
  const bool cube = where.surface == "cube";
  VectorLabelReport r;
  r.where = where;
  r.where.claims.clear();
  r.dimension = static_cast<std::size_t>(vectors.cols());

  // cubemono's spectrum through the span's top Ritz value, for the manifold it lies near and its gaps.
  const SparseComplex h = cube ? build_hamiltonian(gauge_field(Rational(where.M), where.nd), where.kind)
                               : build_surface_hamiltonian(surface_gauge_field(std::make_shared<const SurfaceMesh>(surface_mesh(
                                                                                   cached_platonic_solid(where.surface), where.nd)),
                                                                               make_rational(where.M)));
  const RitzSpan span = ritz_span(vectors, h);
  r.ritz_values = span.values;
  r.residuals = span.residuals;
  const double top = span.values.maxCoeff();
  const SpectrumResult s = cube ? spectrum_through(where.M, where.nd, where.kind, top, 2, tolerance, r.tolerance)
                                : surface_spectrum_through(where.surface, where.M, where.nd, top, 2, tolerance, r.tolerance);
  if (s.solver.status != SolverStatus::Converged) {
    r.undecided = "cubemono's solver did not converge: " + s.solver.detail;
    return r;
  }
  const double mean = span.values.mean();
  std::size_t best = 0;
  for (std::size_t m = 1; m < s.manifolds.size(); ++m)
    if (std::abs(mean - s.manifolds[m].energy) < std::abs(mean - s.manifolds[best].energy)) best = m;
  const Manifold& m = s.manifolds[best];
  r.nearest = m;
  const double offset = std::max(std::abs(span.values.maxCoeff() - m.energy), std::abs(span.values.minCoeff() - m.energy));
  if (offset <= r.tolerance + m.spread) r.manifold = best;
  const VectorLabelling vl = cube ? cube_labelling(r.where, s.solver.residual_tolerance) : surface_labelling(r.where, s.solver.residual_tolerance);
  r.own = span_label(span, m, vl.label);

  // The rotation about the labels' first axis, compressed to the span: Q^H U Q.
  SparseComplex u;
  if (cube) {
    const GaugeField f = gauge_field(Rational(where.M), where.nd);
    u = operator_matrix(f, gauge_generators(f).first);
    r.rotation = "C4 about +z (q4)";
  } else {
    const auto solid = cached_platonic_solid(where.surface);
    const SurfaceGaugeField f = surface_gauge_field(std::make_shared<const SurfaceMesh>(surface_mesh(solid, where.nd)), make_rational(where.M));
    const SurfaceGroup g = surface_group(*solid);
    const std::vector<SurfaceRotation> ops = surface_rotations(f, g);
    const SurfaceRotation& v = ops[static_cast<std::size_t>(vertex_generator(*solid, g, 0))];
    u = phased_permutation_matrix(v.image, v.phase, f.D);
    r.rotation = "C" + std::to_string(solid->vertex_valence()) + " about solid vertex 0";
  }
  const Eigen::MatrixXcd compressed = span.basis.adjoint() * (u * span.basis);
  const Eigen::VectorXcd lambda = Eigen::ComplexEigenSolver<Eigen::MatrixXcd>(compressed, false).eigenvalues();
  r.rotation_eigenvalues.assign(lambda.data(), lambda.data() + lambda.size());
  std::sort(r.rotation_eigenvalues.begin(), r.rotation_eigenvalues.end(),
            [](const std::complex<double>& a, const std::complex<double>& b) { return std::arg(a) < std::arg(b); });
  r.rotation_invariance = (Eigen::MatrixXcd(u * span.basis) - span.basis * compressed).norm();
  return r;
}

}  // namespace cubemono

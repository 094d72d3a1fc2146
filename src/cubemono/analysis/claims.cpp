#include "cubemono/analysis/claims.h"

#include <cctype>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "cubemono/analysis/oracle.h"
#include "cubemono/group/branching.h"
#include "cubemono/group/character_table.h"

namespace cubemono {

namespace {

long dimension_of(long M, const std::vector<long>& multiplicity) {
  const CharacterTable& t = cached_character_table(group_for_monopole(M));
  long d = 0;
  for (std::size_t i = 0; i < multiplicity.size(); ++i) d += multiplicity[i] * t.dimension(i);
  return d;
}

// The claimed vectors' own label: their span, orthonormalized, with cubemono's H and gaps.
void label_vectors(const Claim& k, const std::vector<long>& claimed, const Manifold& m, const GaugeField& f,
                   const std::vector<ClassAction>& actions, const SparseComplex& h, double neighbour_error, ClaimFinding& out) {
  Eigen::HouseholderQR<Eigen::MatrixXcd> qr(*k.vectors);
  const Eigen::MatrixXcd q = qr.householderQ() * Eigen::MatrixXcd::Identity(k.vectors->rows(), k.vectors->cols());
  const Eigen::MatrixXcd hq = h * q;
  const Eigen::MatrixXcd g = q.adjoint() * hq;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> ritz(g);
  const Eigen::MatrixXcd basis = q * ritz.eigenvectors();
  const Eigen::VectorXd values = ritz.eigenvalues();
  Eigen::VectorXd residuals(values.size());
  for (Eigen::Index i = 0; i < values.size(); ++i)
    residuals[i] = (h * basis.col(i) - values[i] * basis.col(i)).norm();
  // The Ritz values lie near m; the rest of the spectrum is as far as m's neighbours, less the offset.
  const double offset = std::max(std::abs(values.maxCoeff() - m.energy), std::abs(values.minCoeff() - m.energy));
  const Manifold own = label_manifold(f, actions, basis, values, residuals, m.gap_below - offset, m.gap_above - offset,
                                      neighbour_error);
  out.vector_label = own.label;
  out.vector_bound = own.label_bound;
  if (!own.label) out.vectors = Verdict::Inconclusive;
  else out.vectors = own.multiplicity == claimed ? Verdict::Holds : Verdict::Fails;
}

}  // namespace

void check_claims(const ClaimSet& c) {
  if (c.claims.empty()) throw std::invalid_argument("claims: no manifolds claimed");
  const std::size_t n = cube_site_count(c.nd);
  for (std::size_t i = 0; i < c.claims.size(); ++i) {
    const Claim& k = c.claims[i];
    const std::string where = "claims: manifolds[" + std::to_string(i) + "]";
    if (!std::isfinite(k.energy)) throw std::invalid_argument(where + ".energy is not a finite number");
    if (k.degeneracy == 0) throw std::invalid_argument(where + ".degeneracy must be at least 1");
    try {
      parse_label(c.M, k.label);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(where + ".label: " + e.what());
    }
    if (k.vectors && (static_cast<std::size_t>(k.vectors->rows()) != n ||
                      static_cast<std::size_t>(k.vectors->cols()) != k.degeneracy))
      throw std::invalid_argument(where + ".vectors: " + std::to_string(k.vectors->rows()) + " x " +
                                  std::to_string(k.vectors->cols()) + ", but the N_d = " + std::to_string(c.nd) +
                                  " lattice has " + std::to_string(n) + " sites and the degeneracy is " +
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
  check_spectrum_request(claims.nd, 1);
  check_claims(claims);
  ClaimsReport r;
  r.claims = claims;
  for (Claim& k : r.claims.claims) k.vectors.reset();
  double top = -std::numeric_limits<double>::infinity();
  for (const Claim& k : claims.claims) top = std::max(top, k.energy);
  const SpectrumResult s = spectrum_through(claims.nd, claims.M, claims.kind, top, claims.claims.size() + 1, tolerance, r.tolerance);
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
  std::unique_ptr<GaugeField> f;
  std::vector<ClassAction> actions;
  SparseComplex h;
  if (want_vectors) {
    f = std::make_unique<GaugeField>(gauge_field(claims.nd, Rational(claims.M)));
    actions = class_actions(*f, gauge_rotations(*f), group_for_monopole(claims.M));
    h = build_hamiltonian(*f, claims.kind);
  }

  std::vector<int> matches(s.manifolds.size(), 0);
  std::vector<std::vector<long>> claimed_all;  // each claim's multiplicities, parsed once
  for (const Claim& k : claims.claims) {
    ClaimFinding out;
    std::size_t best = 0;
    for (std::size_t m = 1; m < s.manifolds.size(); ++m)
      if (std::abs(k.energy - s.manifolds[m].energy) < std::abs(k.energy - s.manifolds[best].energy)) best = m;
    const Manifold& m = s.manifolds[best];
    out.deviation = std::abs(k.energy - m.energy);
    const std::vector<long>& claimed = claimed_all.emplace_back(parse_label(claims.M, k.label));
    if (out.deviation <= r.tolerance + m.spread) {
      out.manifold = best;
      ++matches[best];
      out.energy = Verdict::Holds;
      out.cubemono_degeneracy = m.degeneracy;
      out.cubemono_label = m.label;
      const bool sums = dimension_of(claims.M, claimed) == static_cast<long>(k.degeneracy);
      out.degeneracy = sums && k.degeneracy == m.degeneracy ? Verdict::Holds : Verdict::Fails;
      out.label = !m.label ? Verdict::Inconclusive : claimed == m.multiplicity ? Verdict::Holds : Verdict::Fails;
      if (k.vectors) label_vectors(k, claimed, m, *f, actions, h, s.solver.residual_tolerance, out);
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
    std::vector<long> content(branching(claims.M).multiplicity.size(), 0);
    bool complete = true;
    for (std::size_t m = 0; m < level; ++m) complete = complete && matches[m] == 1;
    for (std::size_t i = 0; i < claims.claims.size(); ++i)
      if (r.findings[i].manifold && *r.findings[i].manifold < level)
        for (std::size_t g = 0; g < content.size(); ++g) content[g] += claimed_all[i][g];
    r.lowest_landau_level = complete && content == branching(claims.M).multiplicity ? Verdict::Holds : Verdict::Fails;
  }
  return r;
}

}  // namespace cubemono

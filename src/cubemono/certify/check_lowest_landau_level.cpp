// The lowest-Landau-level certificate, re-proved from nothing but its claims: the checker builds
// the lattice, the gauge field, H and the rotations on its own path (independent_lattice.h), finds
// its own approximate eigenvectors (independent_eigenvectors.h) and proves the level in ball
// arithmetic (ball/level_proof.h). The stored numbers are claims to be confirmed, not inputs: every
// stored interval must hold the checker's own enclosure and be no looser than its evidence allows.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "cubemono/ball/level_proof.h"
#include "cubemono/certify/checker_support.h"
#include "cubemono/certify/independent_eigenvectors.h"
#include "cubemono/core/lll_rule.h"

namespace cubemono::checker {

namespace {

std::vector<long> counts_of(const StoredTable& t, const Json& named) {
  std::vector<long> out(t.irrep_names.size(), 0);
  for (const auto& kv : named.items()) {
    std::size_t i = 0;
    while (i < t.irrep_names.size() && t.irrep_names[i] != kv.key()) ++i;
    out.at(i) = kv.value().get<long>();
  }
  return out;
}

std::string text_of(const StoredTable& t, const std::vector<long>& n) {
  std::string s;
  for (std::size_t i = 0; i < n.size(); ++i)
    if (n[i] != 0) s += (s.empty() ? "" : "+") + (n[i] > 1 ? std::to_string(n[i]) : std::string()) + t.irrep_names[i];
  return s.empty() ? "-" : s;
}

// The stored decimal as a double rounded down (lower) or up (upper): what it claims, safely.
double stored_lower(const Json& text) { return ball::lower_bound(ball::parse_decimal(text.get<std::string>())); }
double stored_upper(const Json& text) { return ball::upper_bound(ball::parse_decimal(text.get<std::string>())); }

// One unit of the `digits`-th significant digit of x.
// A stored interval [lo, hi] is confirmed by the checker's own proved [a, b] when it contains it
// (the claim follows from the proof) and each endpoint is within two units of the
// kCertificateDigits-th digit of the checker's (the claim is as tight as the writing rule allows:
// lll_rule.h).
bool confirms(const Json& stored, double a, double b, std::string& why) {
  const double lo = stored_lower(stored.at("lower")), hi = stored_upper(stored.at("upper"));
  std::ostringstream s;
  s.precision(15);
  s << "stored [" << stored.at("lower").get<std::string>() << ", " << stored.at("upper").get<std::string>() << "], proved ["
    << a << ", " << b << "]";
  why = s.str();
  const double u = certificate_unit(std::max(std::abs(a), std::abs(b)), kCertificateDigits);
  return lo <= a && b <= hi && lo >= a - 2 * u && hi <= b + 2 * u;
}

ball::ClassData class_data(const StoredTable& t, long M, const std::vector<IndependentOperator>& ops) {
  ball::ClassData c;
  c.order = t.order;
  c.class_sizes = t.class_sizes;
  c.irrep_names = t.irrep_names;
  c.characters = t.irr;
  c.spinorial = t.spinorial;
  for (const auto& chi : t.irr) {
    if (!chi[0].is_rational() || chi[0].rational_part().get_den() != 1) throw std::invalid_argument("a degree is not an integer");
    c.dimensions.push_back(chi[0].rational_part().get_num().get_si());
  }
  for (std::size_t k = 0; k < t.representatives.size(); ++k) {
    const Q& q = t.representatives[k];
    const IndependentOperator* found = nullptr;
    for (const auto& op : ops)
      if (op.q == q || (M % 2 == 0 && op.q == -q)) found = &op;
    if (!found) throw std::invalid_argument("the representative of class " + t.class_names[k] + " is not an element of 2O");
    c.operators.push_back(found->u);
  }
  return c;
}

}  // namespace

void check_lowest_landau_level(const Json& data, Report& rep) {
  const long M = data.at("M").get<long>();
  const int nd = data.at("Nd").get<int>();
  const int rule = rule_nd(M);
  rep.add(nd >= rule, "N_d = " + std::to_string(nd) + " resolves the magnetic length by the rule (N_d >= " + std::to_string(rule) +
                          ": l_B/h >= " + std::to_string(kMinLengthRatio) + ", N_d >= " + std::to_string(kMinRuleNd) + ")");
  if (nd < rule) return;

  // The exact claims first, cheaply: the tables, the branching, the sums.
  const std::array<StoredTable, 2> tables = checked_tables(data, rep);
  const StoredTable& t = tables[static_cast<std::size_t>(M % 2)];
  std::vector<QSqrt2> chi_j;
  for (const QSqrt2& w : t.w) chi_j.push_back(weight_sum(M, w));
  const bool expected_ok = decomposition_reproduces(t, M, data.at("expected_decomposition"), chi_j);
  rep.add(expected_ok, "the expected content " + text_of(t, counts_of(t, data.at("expected_decomposition"))) + " is the branching of D^(" +
                           std::to_string(M) + "/2) into " + t.group + " (weight sums on the stored classes)");
  const std::vector<long> content = counts_of(t, data.at("decomposition")), expected = counts_of(t, data.at("expected_decomposition"));
  std::vector<long> summed(t.irrep_names.size(), 0);
  long states = 0;
  for (const Json& m : data.at("manifolds")) {
    const std::vector<long> n = counts_of(t, m.at("decomposition"));
    long dim = 0;
    for (std::size_t i = 0; i < n.size(); ++i) {
      summed[i] += n[i];
      dim += n[i] * t.irr[i][0].rational_part().get_num().get_si();
    }
    states += m.at("degeneracy").get<long>();
    if (dim != m.at("degeneracy").get<long>() || text_of(t, n) != m.at("label").get<std::string>()) {
      rep.add(false, "every manifold's label is its decomposition and has its degeneracy", "manifold labelled " + m.at("label").get<std::string>());
      return;
    }
  }
  rep.add(summed == content && content == expected && states == M + 1 && data.at("below_shift").get<long>() == M + 1,
          "the manifolds hold M + 1 = " + std::to_string(M + 1) + " states, exactly the count below the shift, and their decompositions add up to the content, which is the expected one",
          "content " + text_of(t, content) + ", summed " + text_of(t, summed) + ", expected " + text_of(t, expected) + ", " +
              std::to_string(states) + " states, " + std::to_string(data.at("below_shift").get<long>()) + " below the shift");
  if (!rep.holds()) return;

  // The re-proof: the checker's own lattice, operators, vectors; ball arithmetic at the stored shift.
  const IndependentLattice lattice = independent_lattice(M, nd);
  const std::vector<IndependentOperator> ops = independent_operators(lattice);
  rep.add(true, "the checker's own lattice, gauge field (flux B/(N_d-1)^2 on every plaquette) and 48 rotations commuting with H");
  const IndependentSpectrum own = independent_lowest_states(lattice, static_cast<int>(M) + 1);
  std::vector<Eigen::MatrixXcd> level;
  int held = 0;
  for (std::size_t k = 0; k < own.manifolds.size() && held < M + 1; ++k) {
    level.push_back(own.manifolds[k]);
    held += own.degeneracies[k];
  }
  rep.add(own.converged && held == M + 1, "the checker's own solver finds the lowest M + 1 states as whole manifolds",
          own.converged ? "the lowest manifolds hold " + std::to_string(held) + " states" : "its subspace iteration did not converge");
  if (!rep.holds()) return;
  ball::PhaseTable phases(lattice.D, ball::kProofPrecision);
  const ball::HermitianBallMatrix h = independent_hamiltonian(lattice, phases);
  const ball::Arb tau = ball::parse_decimal(data.at("shift").get<std::string>());
  const ball::LevelProof p = ball::prove_level(h, level, tau, class_data(t, M, ops), M, phases);
  rep.add(p.separated, "Sylvester's count (an LDL^H whose error is bounded in ball arithmetic): exactly " + std::to_string(M + 1) + " eigenvalues below the shift " +
                           data.at("shift").get<std::string>() + ", all in the proved enclosures",
          p.detail);
  if (!p.separated) return;
  rep.add(p.labelled && p.content == content, "the content of every manifold proved in ball arithmetic (Davis-Kahan), summing to " + text_of(t, content),
          p.labelled ? "proved " + text_of(t, p.content) : p.detail);

  // The stored claims against the proof.
  const Json& stored = data.at("manifolds");
  bool relabelled = true;
  for (std::size_t k = 0; k < stored.size(); ++k) relabelled = relabelled && data.at("cross_check").at("labels").at(k) == stored[k].at("label");
  rep.add(relabelled, "the MPFR cross-check's labels, as stored, are the proved ones");
  bool same = stored.size() == p.manifolds.size();
  for (std::size_t k = 0; same && k < stored.size(); ++k)
    same = stored[k].at("degeneracy").get<int>() == p.manifolds[k].degeneracy && counts_of(t, stored[k].at("decomposition")) == p.manifolds[k].decomposition;
  rep.add(same, "each stored manifold is a proved one: the same degeneracies and decompositions in ascending energy");
  if (!same) return;
  for (std::size_t k = 0; k < stored.size(); ++k) {
    const ball::ManifoldProof& m = p.manifolds[k];
    std::string why;
    const bool energy = confirms(stored[k].at("energy"), ball::lower_bound(m.energy), ball::upper_bound(m.energy), why);
    const double radius = stored_upper(stored[k].at("label_radius")), own_radius = m.label_radius();
    const bool labelled = radius >= own_radius && radius < 0.5 && radius <= kRadiusSlack * std::max(own_radius, 1e-30);
    rep.add(energy && labelled, "manifold " + std::to_string(k + 1) + " (" + stored[k].at("label").get<std::string>() +
                                    "): its energy interval and label radius are what the proof gives",
            energy ? "label radius stored " + stored[k].at("label_radius").get<std::string>() + ", proved " + ball::decimal_up(own_radius, 3) : why);
  }
  std::string why;
  const Json& level_claims = data.at("level");
  const double gap = stored_lower(level_claims.at("gap_lower")), width = stored_upper(level_claims.at("width_upper"));
  const double gap_unit = certificate_unit(p.gap_lower, kCertificateBoundDigits), width_unit = certificate_unit(p.width_upper, kCertificateBoundDigits);
  rep.add(confirms(level_claims.at("mean"), ball::lower_bound(p.mean), ball::upper_bound(p.mean), why) && gap <= p.gap_lower &&
              gap >= p.gap_lower - 3 * gap_unit && width >= p.width_upper && width <= p.width_upper + 3 * width_unit,
          "the level's mean, width and gap are what the proof gives", why);
  // The rule's physics: mean within 5% of B, width below 5% of B, gap at least B (B_ref for M = 0).
  std::string numbers;
  const bool physical = ball::is_landau_level(p, M, numbers);
  rep.add(physical, "the level is a Landau level by the rule: mean within 5% of B, width below 5% of B, gap above at least B", numbers);
}

}  // namespace cubemono::checker

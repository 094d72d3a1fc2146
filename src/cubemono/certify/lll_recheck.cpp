#include "cubemono/certify/lll_recheck.h"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "cubemono/group/branching.h"
#include "cubemono/group/character_table.h"
#include "cubemono/spectrum/cross_check.h"
#include "cubemono/spectrum/spectrum.h"

namespace cubemono {

namespace {

// The bounds of the work a certificate may ask for.
constexpr long kRecheckMmax = 200;
constexpr int kRecheckNdMax = 40;

std::vector<long> multiplicities(const CertificateJson& named, const std::vector<std::string>& names) {
  std::vector<long> out(names.size(), 0);
  for (const auto& [name, n] : named.items()) {
    std::size_t i = 0;
    while (i < names.size() && names[i] != name) ++i;
    if (i == names.size()) throw std::invalid_argument("unknown irrep '" + name + "'");
    if (!n.is_number_integer() || n.get<long>() <= 0) throw std::invalid_argument("multiplicity of " + name + " is not a positive integer");
    out[i] = n.get<long>();
  }
  return out;
}

void recheck(const CertificateJson& c, CheckList& rep) {
  rep.add(c.at("kind").get<std::string>() == "lowest_landau_level", "the certificate is of a lowest Landau level");
  const CertificateJson& data = c.at("data");
  const long M = data.at("M").get<long>();
  const int nd = data.at("Nd").get<int>();
  if (M < 0 || M > kRecheckMmax) throw std::invalid_argument("M = " + std::to_string(M) + " is outside 0.." + std::to_string(kRecheckMmax));
  if (nd < 2 || nd > kRecheckNdMax) throw std::invalid_argument("N_d = " + std::to_string(nd) + " is outside 2.." + std::to_string(kRecheckNdMax));
  if (data.at("hamiltonian").get<std::string>() != "continuum") throw std::invalid_argument("only the continuum Hamiltonian is certified");
  const CharacterTable& t = cached_character_table(group_for_monopole(M));
  const CertificateJson& stored = data.at("manifolds");
  if (!stored.is_array() || stored.empty()) throw std::invalid_argument("no manifolds");

  // The other path: the full matrix, one factorization, its own Sylvester count.
  SpectrumOptions options;
  options.method = SolverMethod::Full;
  options.keep_vectors = true;
  const SpectrumResult s = lowest_manifolds(nd, M, stored.size() + 1, options);
  rep.add(s.solver.status == SolverStatus::Converged,
          "the full-matrix solver converges, its Sylvester count certified (" + s.solver.message + ")");
  if (s.solver.status != SolverStatus::Converged) return;
  // A lattice with fewer states than the level and one manifold above cannot hold the claim (an
  // edited N_d = 2 once stopped the recheck here with no failing check: a false pass).
  rep.add(s.manifolds.size() >= stored.size() + 1,
          "the N_d = " + std::to_string(nd) + " lattice has the " + std::to_string(stored.size()) + " stored manifolds and one above them",
          "the full-matrix solve gives " + std::to_string(s.manifolds.size()) + " manifolds");
  if (s.manifolds.size() < stored.size() + 1) return;

  bool degeneracies = true, energies = true, labels = true, bounds = true, values_bound = true, traces_bound = true;
  std::vector<long> content(t.irrep_names.size(), 0);
  std::size_t states = 0;
  // Floating-point slack of a comparison of two doubles that each carry a residual bound: the
  // rounding of the stored 17 digits and of the sums of bounds, far below any residual reached.
  auto slack = [](double x) { return 1e-12 * (1.0 + std::abs(x)); };
  const double tolerance = data.at("residual_tolerance").get<double>();
  // The stored tolerance is the method's parameter (the relative tolerance times the Gershgorin
  // norm bound of the same matrix), so the full-matrix path must have used the same one.
  const bool same_tolerance = std::abs(tolerance - s.solver.residual_tolerance) <= slack(s.solver.residual_tolerance) * 1e-3;
  double stored_max_residual = 0;
  for (std::size_t k = 0; k < stored.size(); ++k) {
    const CertificateJson& m = stored[k];
    const Manifold& fresh = s.manifolds[k];
    degeneracies = degeneracies && m.at("degeneracy").get<std::size_t>() == fresh.degeneracy;
    // Each stored eigenvalue within both residuals of the fresh one (Weyl: each is within its
    // residual of an exact eigenvalue), and each stored residual a non-negative value below the
    // method's tolerance.
    const CertificateJson& stored_values = m.at("eigenvalues");
    const CertificateJson& stored_residuals = m.at("residuals");
    for (std::size_t i = 0; i < stored_values.size() && degeneracies; ++i) {
      const auto row = static_cast<Eigen::Index>(states + i);
      const double r = stored_residuals[i].get<double>();
      stored_max_residual = std::max(stored_max_residual, r);
      values_bound = values_bound && r >= 0 && r <= tolerance &&
                     std::abs(stored_values[i].get<double>() - s.solver.values[row]) <= r + s.solver.residuals[row] + slack(s.solver.values[row]);
    }
    // The neighbours' distances, within the residuals of the four values they are made of.
    auto same_gap = [&](const CertificateJson& stored_gap, double fresh_gap) {
      if (!std::isfinite(fresh_gap)) return stored_gap.is_null();
      return stored_gap.is_number() && std::abs(stored_gap.get<double>() - fresh_gap) <= 2 * (stored_max_residual + fresh.max_residual) +
                                                                                         2 * s.solver.residuals.maxCoeff() + slack(fresh_gap);
    };
    values_bound = values_bound && same_gap(m.at("gap_below"), fresh.gap_below) && same_gap(m.at("gap_above"), fresh.gap_above);
    // The stored traces are within the stored bound of the label's characters, the bound that
    // makes the label; the high-precision energy within both residuals of the fresh one.
    const double bound = m.at("bound").get<double>();
    if (fresh.label && *fresh.label == m.at("label").get<std::string>()) {
      for (std::size_t c = 0; c < t.class_names.size(); ++c) {
        double chi = 0;
        for (std::size_t i = 0; i < t.irrep_names.size(); ++i) chi += static_cast<double>(fresh.multiplicity[i]) * t.irr[i][c].to_double();
        const CertificateJson& tr = m.at("traces").contains(t.class_names[c]) ? m.at("traces").at(t.class_names[c]) : CertificateJson();
        traces_bound = traces_bound && tr.is_array() && std::abs(std::complex<double>(tr[0].get<double>(), tr[1].get<double>()) - chi) <= bound + slack(chi);
      }
      traces_bound = traces_bound && m.at("traces").size() == t.class_names.size();
    }
    const double hp_energy = std::stod(m.at("hp_energy").get<std::string>());
    values_bound = values_bound && std::abs(hp_energy - fresh.energy) <= stored_max_residual + fresh.max_residual + fresh.spread + slack(hp_energy);
    bounds = bounds && bound >= 0 && m.at("hp_bound").get<double>() >= 0;
    // Both are within their residuals of exact eigenvalues, and inside a manifold within its spread.
    double stored_residual = 0, stored_spread = 0;
    const CertificateJson& values = m.at("eigenvalues");
    for (const CertificateJson& r : m.at("residuals")) stored_residual = std::max(stored_residual, r.get<double>());
    if (!values.empty()) stored_spread = values.back().get<double>() - values.front().get<double>();
    const double allowed = stored_residual + fresh.max_residual + std::abs(stored_spread) + fresh.spread;
    energies = energies && std::abs(m.at("energy").get<double>() - fresh.energy) <= allowed;
    labels = labels && fresh.label && *fresh.label == m.at("label").get<std::string>() &&
             m.at("hp_label").get<std::string>() == *fresh.label;
    bounds = bounds && fresh.label_error_bound < 0.5 && m.at("bound").get<double>() < 0.5 && m.at("hp_bound").get<double>() < 0.5;
    const std::vector<long> n = multiplicities(m.at("multiplicities"), t.irrep_names);
    labels = labels && n == fresh.multiplicity;
    for (std::size_t i = 0; i < n.size(); ++i) content[i] += n[i];
    states += fresh.degeneracy;
  }
  rep.add(degeneracies && states == static_cast<std::size_t>(M + 1),
          "the lowest " + std::to_string(M + 1) + " states form the stored manifolds, degeneracy by degeneracy");
  rep.add(energies, "every stored energy agrees with the full-matrix one within both residuals and spreads");
  rep.add(labels, "every stored label and its multiplicities are reproduced from the full-matrix basis");
  rep.add(bounds, "every label bound is below 1/2 (stored double and high precision, and recomputed)");
  rep.add(values_bound && same_tolerance,
          "every stored eigenvalue, neighbour gap and high-precision energy agrees with the full-matrix one within the "
          "residuals, and every stored residual is below the method's tolerance (" + std::to_string(s.solver.residual_tolerance) + ")");
  rep.add(traces_bound, "every stored trace lies within its stored bound of the label's character");

  // The level's separation, from the fresh values.
  const auto top = static_cast<Eigen::Index>(M);
  const double width = s.solver.values[top] - s.solver.values[0];
  const double gap = s.solver.values[top + 1] - s.solver.values[top] - s.solver.residuals[top] - s.solver.residuals[top + 1];
  rep.add(gap > width, "the certified gap above the level exceeds its width (recomputed)");
  const double value_error = 2 * (stored_max_residual + s.solver.residuals.head(top + 2).maxCoeff());
  rep.add(std::abs(data.at("width").get<double>() - width) <= value_error + slack(width) &&
              std::abs(data.at("certified_gap").get<double>() - gap) <= 2 * value_error + slack(gap),
          "the stored width and certified gap agree with the recomputed ones within the residuals");

  // The cross-check at another precision, on the full-matrix basis.
  SpectrumResult level = s;
  level.manifolds.resize(stored.size());
  const GaugeField f = gauge_field(std::make_shared<const CubeLattice>(cube_lattice(nd)), Rational(M));
  CrossCheckOptions cc;
  cc.bits = 96;
  bool confirmed = true;
  for (const CrossCheck& x : cross_check_labels(level, f, gauge_rotations(f), HamiltonianKind::Continuum, cc))
    confirmed = confirmed && x.agreement == Verdict::Holds && x.bound < 0.5;
  rep.add(confirmed, "the MPFR cross-check at 96 bits confirms every label");

  const std::vector<long> expected = multiplicities(data.at("expected"), t.irrep_names);
  rep.add(content == multiplicities(data.at("content"), t.irrep_names) && content == expected,
          "the manifolds' multiplicities add up to the stored content, which equals the stored expected one");
  rep.add(expected == branching(M).multiplicity, "the expected content is the branching of D^(M/2)");
}

}  // namespace

CheckList recheck_lll_certificate(const CertificateJson& c) {
  CheckList rep;
  try {
    validate_certificate(c);
  } catch (const MalformedCertificate& e) {
    rep.add(false, "the certificate is well-formed", e.what());
    return rep;
  }
  try {
    recheck(c, rep);
  } catch (const std::exception& e) {
    rep.add(false, "the re-derivation runs to the end", e.what());
  }
  return rep;
}

}  // namespace cubemono

#include "cubemono/proofs/lll_certificates.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "cubemono/ball/arb.h"
#include "cubemono/proofs/certificates.h"
#include "cubemono/core/lll_rule.h"
#include "cubemono/group/branching.h"
#include "cubemono/group/character_table.h"

namespace cubemono {

namespace {

CertificateJson named(const std::vector<std::string>& names, const std::vector<long>& multiplicity) {
  CertificateJson out = CertificateJson::object();
  for (std::size_t i = 0; i < multiplicity.size(); ++i)
    if (multiplicity[i] != 0) out[names[i]] = multiplicity[i];
  return out;
}

std::string file_name(long M) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "M_%02ld.json", M);
  return buffer;
}

// [lower, upper] rounded outward to `digits` digits and one unit further (lll_rule.h).
CertificateJson interval(const ProvedInterval& p, int digits) {
  const double u = certificate_unit(std::max(std::abs(p.lower), std::abs(p.upper)), digits);
  return {{"lower", ball::decimal_down(p.lower - u, digits)}, {"upper", ball::decimal_up(p.upper + u, digits)}};
}

}  // namespace

CertificateJson lll_certificate(const LllVerification& l, int bits) {
  if (l.verdict != Verdict::Holds)
    throw std::invalid_argument("lll_certificate: M = " + std::to_string(l.M) + " is not proved: " + l.detail);
  const CharacterTable& t = cached_character_table(group_for_monopole(l.M));
  CertificateJson manifolds = CertificateJson::array(), hp = CertificateJson::array();
  std::string labels;
  for (const LllManifold& m : l.manifolds) {
    manifolds.push_back({{"degeneracy", m.degeneracy},
                         {"label", *m.proved_label},
                         {"decomposition", named(t.irrep_names, m.multiplicity)},
                         {"energy", interval(m.enclosure, kCertificateDigits)},
                         {"label_radius", ball::decimal_up(std::max(m.label_radius, std::min(kRadiusCap, kRadiusPad * m.label_radius)), 2)}});
    hp.push_back(m.cross_check_label ? *m.cross_check_label : std::string("-"));
    labels += (labels.empty() ? "" : ", ") + *m.proved_label;
  }
  const std::string content = decomposition_text(branching(l.M));
  const std::string B = "B = " + std::to_string(l.M) + " pi/3";
  CertificateJson c = certificate_envelope("lowest_landau_level", "lowest_landau_level/" + file_name(l.M),
      "At N_d = " + std::to_string(l.nd) + " (the rule's: l_B/h >= " + std::to_string(kMinLengthRatio) + ") exactly " +
                    std::to_string(l.M + 1) + " eigenvalues of the continuum lattice Hamiltonian for M = " + std::to_string(l.M) +
                    " lie below the shift, in " + std::to_string(l.manifolds.size()) + " manifolds of the stored energy intervals, "
                    "proved in ball arithmetic to carry the irreps " + labels + " in ascending energy; their content " + content +
                    " is the branching of D^(M/2), and they form a Landau level: mean within 5% of B, width below 5% of B, "
                    "gap above at least B (" + (l.M == 0 ? std::string("B_ref = pi/3 for M = 0") : B) + ").");
  c["data"] = {
      {"format_version", certificate_format::lowest_landau_level_version},
      {"M", l.M},
      {"Nd", l.nd},
      {"hamiltonian", "continuum"},
      {"group", t.group},
      {"rule", {{"length_ratio_min", kMinLengthRatio},
                {"Nd_min", kMinRuleNd},
                {"mean_tolerance", "0.05"},
                {"width_tolerance", "0.05"},
                {"gap_min_over_B", "1"},
                {"statement", "N_d is the smallest with (N_d - 1)^2 >= 3 pi M (l_B/h >= 3, l_B = 1/sqrt(B), h = 1/(N_d - 1)) "
                              "and N_d >= 8; the level counts if its mean is within 5% of B, its width below 5% of B and "
                              "the gap above it at least B (B_ref = pi/3 for M = 0)"}}},
      {"tables", {character_table_json(cached_octahedral()), character_table_json(cached_binary_octahedral())}},
      {"shift", l.shift},
      {"below_shift", l.below_shift},
      {"manifolds", manifolds},
      {"level", {{"mean", interval(l.mean, kCertificateDigits)},
                 {"width_upper", ball::decimal_up(l.width_upper + certificate_unit(l.width_upper, kCertificateBoundDigits), kCertificateBoundDigits)},
                 {"gap_lower", ball::decimal_down(l.gap_lower - certificate_unit(l.gap_lower, kCertificateBoundDigits), kCertificateBoundDigits)}}},
      {"decomposition", named(t.irrep_names, l.content)},
      {"expected_decomposition", named(t.irrep_names, l.expected)},
      {"cross_check", {{"bits", bits}, {"labels", hp}}},
      {"trusted", "Arb (ball arithmetic), FLINT, GMP, MPFR, nlohmann::json, the C++ compiler and standard library, and the "
                  "checker's own code: its lattice, gauge field, rotations and subspace iteration "
                  "(certify/independent_*.cpp) and the ball-arithmetic kernel (ball/) that the generator uses too. "
                  "Nothing of the generator's lattice, solver, labels or cross-check."}};
  return c;
}

std::vector<std::pair<std::string, CertificateJson>> make_lll_certificates(long Mmax, int bits) {
  if (Mmax < 0 || Mmax > kMaxLllProofM) throw std::invalid_argument("make_lll_certificates: Mmax = " + std::to_string(Mmax) + " is outside 0.." + std::to_string(kMaxLllProofM));
  LllOptions o;
  o.bits = bits;
  std::vector<std::pair<std::string, CertificateJson>> out;
  for (const LllVerification& l : verify_lowest_landau_levels(Mmax, o)) out.emplace_back(file_name(l.M), lll_certificate(l, bits));
  return out;
}

}  // namespace cubemono

#include "cubemono/certify/lll_certificates.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "cubemono/group/branching.h"
#include "cubemono/group/character_table.h"

namespace cubemono {

namespace {

CertificateJson finite_or_null(double x) { return std::isfinite(x) ? CertificateJson(x) : CertificateJson(nullptr); }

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

}  // namespace

CertificateJson lll_certificate(const LllVerification& l) {
  if (l.verdict != Verdict::Holds)
    throw std::invalid_argument("lll_certificate: M = " + std::to_string(l.M) + " is not certified: " + l.note);
  const CharacterTable& t = cached_character_table(group_for_monopole(l.M));
  CertificateJson manifolds = CertificateJson::array();
  std::string labels;
  for (const LllManifold& m : l.manifolds) {
    CertificateJson traces = CertificateJson::object();
    for (std::size_t c = 0; c < m.traces.size(); ++c) traces[t.class_names[c]] = {m.traces[c].real(), m.traces[c].imag()};
    manifolds.push_back({{"energy", m.energy},
                         {"degeneracy", m.degeneracy},
                         {"label", *m.label},
                         {"multiplicities", named(t.irrep_names, m.multiplicity)},
                         {"eigenvalues", m.eigenvalues},
                         {"residuals", m.residuals},
                         {"gap_below", finite_or_null(m.gap_below)},
                         {"gap_above", finite_or_null(m.gap_above)},
                         {"traces", traces},
                         {"bound", m.bound},
                         {"hp_label", *m.hp_label},
                         {"hp_bound", m.hp_bound},
                         {"hp_energy", m.hp_energy}});
    labels += (labels.empty() ? "" : ", ") + *m.label;
  }
  const std::string content = decomposition_text(branching(l.M));
  CertificateJson c = {
      {"kind", "lowest_landau_level"},
      {"claim", "At N_d = " + std::to_string(l.nd) + " the lowest " + std::to_string(l.M + 1) +
                    " eigenvalues of the continuum lattice Hamiltonian for M = " + std::to_string(l.M) + " form " +
                    std::to_string(l.manifolds.size()) + " manifolds, labelled " + labels +
                    " in ascending energy, each label's bound below 1/2 in double precision and in the MPFR "
                    "cross-check; their content " + content + " is the branching of D^(M/2), and the certified gap "
                    "above them exceeds their width."},
      {"recheck", "build/bin/cubemono check-certificate proofs/lowest_landau_level/" + file_name(l.M)},
      {"generated_by", "build/bin/cubemono make-proofs --out proofs"}};
  c["data"] = {{"M", l.M},
               {"Nd", l.nd},
               {"hamiltonian", "continuum"},
               {"group", t.group},
               {"rule", "the smallest N_d from " + std::to_string(kLadderNdMin) + " at which the lowest M+1 states close a "
                        "manifold, their certified gap exceeds their width and every manifold is labelled"},
               {"width", l.width},
               {"certified_gap", l.certified_gap},
               {"residual_tolerance", l.residual_tolerance},
               {"sylvester", {{"shift", finite_or_null(l.sylvester_shift)},
                              {"count", l.sylvester_count},
                              {"backward_error", l.sylvester_backward_error},
                              {"clearance", finite_or_null(l.sylvester_clearance)}}},
               {"manifolds", manifolds},
               {"content", named(t.irrep_names, l.content)},
               {"expected", named(t.irrep_names, l.expected)}};
  return c;
}

std::vector<std::pair<std::string, CertificateJson>> make_lll_certificates(long Mmax) {
  if (Mmax < 0 || Mmax > 200) throw std::invalid_argument("make_lll_certificates: Mmax = " + std::to_string(Mmax) + " is outside 0..200");
  std::vector<std::pair<std::string, CertificateJson>> out;
  for (const LllVerification& l : verify_lowest_landau_levels(Mmax)) {
    out.emplace_back(file_name(l.M), lll_certificate(l));
  }
  return out;
}

}  // namespace cubemono

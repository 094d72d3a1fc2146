#include <stdexcept>
#include <string>

#include "cubemono/group/branching.h"
#include "cubemono/proofs/certificates.h"

#include "cubemono/core/version.h"
#include "cubemono/proofs/polyhedral_certificates.h"
#include "cubemono/lattice/gauge_rotation.h"
#include "cubemono/group/representation.h"

namespace cubemono {

namespace {


CertificateJson json_classes(const CubeGroup& g) {
  CertificateJson classes = CertificateJson::array();
  for (std::size_t c = 0; c < g.classes.size(); ++c)
    classes.push_back({{"name", g.class_names[c]}, {"elements", g.classes[c]}});
  return classes;
}

}  // namespace

CertificateJson character_table_json(const CubeGroup& g) {
  const CharacterTable& t = cached_character_table(g);
  CertificateJson classes = CertificateJson::array();
  for (std::size_t c = 0; c < g.classes.size(); ++c)
    classes.push_back({{"name", t.class_names[c]},
                       {"size", t.class_sizes[c]},
                       {"w", to_string(g.lifts[g.classes[c].front()].w)},
                       {"representative", to_string(g.lifts[g.classes[c].front()])}});
  CertificateJson irreps = CertificateJson::array();
  for (std::size_t i = 0; i < t.irr.size(); ++i) {
    CertificateJson values = CertificateJson::array();
    for (const QSqrt2& v : t.irr[i]) values.push_back(to_string(v));
    irreps.push_back({{"name", t.irrep_names[i]}, {"spinorial", t.is_spinorial(i)}, {"characters", values}});
  }
  return {{"group", g.name}, {"order", t.order}, {"classes", classes}, {"irreps", irreps}};
}

namespace {

CertificateJson json_elements(const CubeGroup& g) {
  CertificateJson out = CertificateJson::array();
  if (g.name == "2O") {
    for (const Quat& q : g.lifts) out.push_back(to_string(q));
  } else {
    for (const RotationMatrix& r : g.rotations) {
      std::string s;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) s += (s.empty() ? "" : " ") + to_string(r(i, j));
      out.push_back(s);
    }
  }
  return out;
}

CertificateJson cube_groups_certificate() {
  const CubeGroup& two_o = cached_binary_octahedral();
  const CubeGroup& o = cached_octahedral();
  CertificateJson c = certificate_envelope(
      "cube_groups", "cube_groups.json",
      "The closure of q4 = (1+k)/sqrt2 and q3 = (1+i+j+k)/2 under the quaternion product is a group 2O of 48 unit "
      "quaternions with centre {+1,-1} and eight conjugacy classes E, Ebar, 8C3, 8C3bar, 6C4, 6C4bar, 6C2, 12C2p of "
      "sizes 1, 1, 8, 8, 6, 6, 6, 12; its image under q -> (v -> q v q^*) is a group O of 24 rotations with kernel "
      "{+1,-1} and five classes E, 8C3, 6C4, 3C2, 6C2p of sizes 1, 8, 6, 3, 6.");
  std::vector<int> orders = element_orders(two_o.table);
  c["data"] = {{"quaternion_format", certificate_format::quaternion},
               {"generators", {to_string(generator_q4()), to_string(generator_q3())}},
               {"elements_2O", json_elements(two_o)},
               {"element_orders_2O", orders},
               {"classes_2O", json_classes(two_o)},
               {"class_sizes_O", CertificateJson::array()}};
  for (std::size_t k = 0; k < o.classes.size(); ++k)
    c["data"]["class_sizes_O"].push_back({{"name", o.class_names[k]}, {"size", o.classes[k].size()}});
  return c;
}

CertificateJson character_table_certificate(const CubeGroup& g) {
  const std::string file = "character_table_" + g.name + ".json";
  CertificateJson c = certificate_envelope(
      "character_table", file,
      "The " + std::to_string(g.classes.size()) + " class functions listed are orthonormal, pairwise orthogonal as "
      "columns, as many as the classes of " + g.name + ", with squared degrees summing to |" + g.name + "| = " +
      std::to_string(g.table.order()) + " and values in Z[sqrt2]; with representations_" + g.name +
      ".json (each is the trace of an explicit representation) they are the irreducible characters of " + g.name + ".");
  c["data"] = character_table_json(g);
  return c;
}

CertificateJson representations_certificate(const CubeGroup& g) {
  const std::string file = "representations_" + g.name + ".json";
  const CharacterTable& t = cached_character_table(g);
  std::vector<Representation> reps = explicit_irreps(g, t);
  CertificateJson c = certificate_envelope(
      "representations", file,
      "For every irrep of " + g.name + " the listed matrices over Q(zeta8) satisfy rho(g) rho(h) = rho(gh) for all " +
          std::to_string(g.table.order() * g.table.order()) +
          " pairs, with the product of the listed elements recomputed, and their traces are the listed irreducible "
          "characters (each of norm 1).");
  CertificateJson irreps = CertificateJson::array();
  for (std::size_t i = 0; i < reps.size(); ++i) {
    CertificateJson matrices = CertificateJson::array();
    for (const RepMatrix& m : reps[i].images) {
      CertificateJson rows = CertificateJson::array();
      for (std::size_t r = 0; r < m.rows(); ++r) {
        CertificateJson row = CertificateJson::array();
        for (std::size_t col = 0; col < m.cols(); ++col) row.push_back(to_string(m(r, col)));
        rows.push_back(row);
      }
      matrices.push_back(rows);
    }
    CertificateJson values = CertificateJson::array();
    for (const QSqrt2& v : t.irr[i]) values.push_back(to_string(v));
    irreps.push_back({{"name", t.irrep_names[i]}, {"characters", values}, {"matrices", matrices}});
  }
  c["data"] = {{"group", g.name},
               {"element_format", g.name == "2O" ? certificate_format::element_2O : certificate_format::element_O},
               {"entry_format", certificate_format::entry},
               {"elements", json_elements(g)},
               {"element_class", g.class_of},
               {"irreps", irreps}};
  return c;
}

CertificateJson branching_certificate(long Mmax) {
  CertificateJson c = certificate_envelope(
      "branching", "branching.json",
      "For M = 0.." + std::to_string(Mmax) + " the listed multiplicities n_Gamma are non-negative integers with "
      "sum_Gamma n_Gamma chi_Gamma = chi_{M/2} on every class of O (M even) or 2O (M odd) and dimensions summing to "
      "M+1: they are the branching of D^(M/2) into irreps.");
  CertificateJson rows = CertificateJson::array();
  for (const Branching& b : branching_table(Mmax)) {
    const CharacterTable& t = cached_character_table(group_for_monopole(b.M));
    CertificateJson d = CertificateJson::object();
    for (std::size_t i = 0; i < b.multiplicity.size(); ++i)
      if (b.multiplicity[i] != 0) d[t.irrep_names[i]] = b.multiplicity[i];
    rows.push_back({{"M", b.M}, {"group", b.group}, {"decomposition", d}});
  }
  c["data"] = {{"Mmax", Mmax},
               {"character_formula", "chi_j(C) = U_2j(w), w = cos(theta/2), the scalar part of a lift"},
               {"tables", {character_table_json(cached_octahedral()), character_table_json(cached_binary_octahedral())}},
               {"rows", rows}};
  return c;
}

CertificateJson periodicity_certificate() {
  CertificateJson c = certificate_envelope("periodicity", "periodicity.json", periodicity_law_statement());
  std::vector<Branching> table = branching_table(kCertificatePeriodicityMmax + 24);
  c["data"] = {{"lemma",
                "U_n(w) obeys a second-order recurrence, so U_24(w) = U_0(w) and U_25(w) = U_1(w) imply "
                "U_{n+24}(w) = U_n(w) for all n; this holds on every class but E (w = 1, U_n = n+1) and Ebar "
                "(w = -1, U_n = (-1)^n (n+1))."},
               {"tables", {character_table_json(cached_octahedral()), character_table_json(cached_binary_octahedral())}},
               {"direct_check_Mmax", kCertificatePeriodicityMmax},
               {"direct_check_holds", check_periodicity(table, kCertificatePeriodicityMmax).holds()}};
  return c;
}

CertificateJson lattice_certificate() {
  CertificateJson c = certificate_envelope(
      "lattice", "lattice.json",
      "For N_d = " + std::to_string(kCertificateLatticeNdMin) + ".." + std::to_string(kCertificateLatticeNdMax) +
          " and M = 0.." + std::to_string(kCertificateLatticeMmax) +
          ": the listed cube-surface lattice has 6N_d^2-12N_d+8 sites, 12(N_d-1)^2 links and 6(N_d-1)^2 outward "
          "plaquettes (V-E+F = 2, coordination 4 but 3 at the corners); every plaquette of the listed link phases "
          "carries B/(N_d-1)^2 mod 2pi with B = M pi/3; the listed gauge-modified C4 and C3 commute with "
          "H = (N_d-1)^2 (D - A_U) link by link, satisfy C4^4 = C3^3 = (C4 C3)^2 = (-1)^M with C4 = exp(i pi M/4) "
          "on the top face, and generate a group of order 48 (odd M: 2O with -1 acting as -1) or 24 (even M: O).");
  CertificateJson lattices = CertificateJson::array();
  for (int nd = kCertificateLatticeNdMin; nd <= kCertificateLatticeNdMax; ++nd) {
    CubeLattice l = cube_lattice(nd);
    CertificateJson fields = CertificateJson::array();
    for (long M = 0; M <= kCertificateLatticeMmax; ++M) {
      GaugeField f = gauge_field(l, Rational(M));
      auto [c4, c3] = gauge_generators(f);
      fields.push_back({{"M", M},
                        {"D", f.D},
                        {"theta", f.theta},
                        {"C4", {{"image", c4.image}, {"phase", c4.phase}}},
                        {"C3", {{"image", c3.image}, {"phase", c3.phase}}}});
    }
    lattices.push_back({{"Nd", nd}, {"sites", l.sites}, {"links", l.links}, {"plaquettes", l.plaquettes}, {"fields", fields}});
  }
  c["data"] = {{"format_version", certificate_format::lattice_version},
               {"phase_format", certificate_format::phase},
               {"operator_format", certificate_format::lattice_operator},
               {"hamiltonian", "H_ij = -(N_d-1)^2 exp(-i pi theta_ij / D) for links, H_ii = (N_d-1)^2 deg(i)"},
               {"lattices", lattices}};
  return c;
}

}  // namespace

std::vector<std::pair<std::string, CertificateJson>> make_certificates(long branching_Mmax) {
  if (branching_Mmax < 0 || branching_Mmax > kMaxMonopole)
    throw std::invalid_argument("make_certificates: Mmax = " + std::to_string(branching_Mmax) + " is outside 0.." +
                                std::to_string(kMaxMonopole));
  return {{"cube_groups.json", cube_groups_certificate()},
          {"character_table_O.json", character_table_certificate(cached_octahedral())},
          {"character_table_2O.json", character_table_certificate(cached_binary_octahedral())},
          {"representations_O.json", representations_certificate(cached_octahedral())},
          {"representations_2O.json", representations_certificate(cached_binary_octahedral())},
          {"branching.json", branching_certificate(branching_Mmax)},
          {"periodicity.json", periodicity_certificate()},
          {"lattice.json", lattice_certificate()},
          {"polyhedral_T.json", polyhedral_certificate("T")},
          {"polyhedral_I.json", polyhedral_certificate("I")}};
}

CertificateJson certificate_envelope(const std::string& kind, const std::string& file, const std::string& claim) {
  return {{"kind", kind},
          {"claim", claim},
          {"recheck", "build/bin/cubemono check-certificate proofs/" + file},
          {"generated_by", "build/bin/cubemono make-certificates --out proofs"},
          {"cubemono", provenance()}};
}

std::string serialize_certificate(const CertificateJson& c) {
  // The lattice certificate holds long integer arrays: one line per lattice keeps it compact.
  if (c.value("kind", "") != "lattice") return c.dump(1) + "\n";
  CertificateJson head = c;
  head["data"].erase("lattices");
  std::string out = head.dump(1);
  out.erase(out.rfind('}'));            // reopen the outer object
  out.erase(out.rfind('}'));            // reopen "data"
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  out += ",\n  \"lattices\": [\n";
  const auto& lattices = c["data"]["lattices"];
  for (std::size_t k = 0; k < lattices.size(); ++k) out += "   " + lattices[k].dump() + (k + 1 < lattices.size() ? ",\n" : "\n");
  out += "  ]\n }\n}\n";
  return out;
}

}  // namespace cubemono

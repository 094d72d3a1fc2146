// The polyhedral certificates, from the main code path (group/, polyhedral_verification).
#include "cubemono/proofs/polyhedral_certificates.h"

#include <stdexcept>

#include "cubemono/group/polyhedral_verification.h"
#include "cubemono/proofs/certificates.h"

namespace cubemono {

namespace {

std::string quaternion_text(const GoldenQuat& q) {
  return polyhedral_value_text(q.w) + " " + polyhedral_value_text(q.x) + " " + polyhedral_value_text(q.y) + " " +
         polyhedral_value_text(q.z);
}

template <int N>
CertificateJson table_json(const PolyhedralGroup& g, const PolyhedralCharacterTable<N>& t) {
  CertificateJson classes = CertificateJson::array();
  for (std::size_t c = 0; c < g.classes.size(); ++c) {
    const GoldenQuat& q = g.lifts[static_cast<std::size_t>(g.classes[c].front())];
    classes.push_back({{"name", t.class_names[c]},
                       {"size", t.class_sizes[c]},
                       {"w", polyhedral_value_text(q.w)},
                       {"representative", quaternion_text(q)}});
  }
  CertificateJson irreps = CertificateJson::array();
  for (std::size_t i = 0; i < t.irr.size(); ++i) {
    CertificateJson values = CertificateJson::array();
    for (const auto& v : t.irr[i]) values.push_back(polyhedral_value_text(v));
    irreps.push_back({{"name", t.irrep_names[i]}, {"spinorial", t.irr[i][1] == -t.irr[i][0] && g.name[0] == '2'}, {"characters", values}});
  }
  return {{"group", t.group}, {"order", static_cast<long>(g.table.order())}, {"classes", classes}, {"irreps", irreps}};
}

}  // namespace

CertificateJson polyhedral_certificate(const std::string& family) {
  if (family != "T" && family != "I")
    throw std::invalid_argument("polyhedral_certificate: the family is '" + family + "', not T or I");
  const PolyhedralGroup& binary = polyhedral_group_named("2" + family);
  const PolyhedralGroup& rotations = polyhedral_group_named(family);
  const bool t = family == "T";
  const std::string file = "polyhedral_" + family + ".json";
  const long P = periodicity_period(family);
  CertificateJson c = certificate_envelope("polyhedral", file,
      std::string("The listed ") + (t ? "24 Hurwitz units form the binary tetrahedral group 2T" : "120 icosians form the binary icosahedral group 2I") +
                    "; the listed classes, with their names, and the listed characters are the conjugacy classes and the irreducible "
                    "characters of " + family + " and 2" + family + " (names as the character rules say); each listed row is the "
                    "decomposition of D^(M/2) into irreps of " + family + " (M even) or 2" + family + " (M odd); and " +
                    periodicity_statement(family));
  CertificateJson elements = CertificateJson::array();
  for (const GoldenQuat& q : binary.lifts) elements.push_back(quaternion_text(q));
  const PolyhedralVerification v = verify_polyhedral_branching(family, kCertificatePolyhedralMmax);
  if (v.verdict() != Verdict::Holds) throw std::logic_error("polyhedral_certificate: the verification of " + family + " fails");
  CertificateJson rows = CertificateJson::array();
  for (const PolyhedralBranchingCheck& r : v.rows) {
    CertificateJson decomposition = CertificateJson::object();
    for (std::size_t i = 0; i < r.row.multiplicity.size(); ++i)
      if (r.row.multiplicity[i] != 0) decomposition[r.row.irrep_names[i]] = r.row.multiplicity[i];
    rows.push_back({{"M", r.row.M}, {"group", r.row.group}, {"decomposition", decomposition}});
  }
  CertificateJson tables = CertificateJson::array();
  if (t) {
    tables.push_back(table_json<3>(rotations, tetrahedral_character_table(rotations)));
    tables.push_back(table_json<3>(binary, cached_binary_tetrahedral_table()));
  } else {
    tables.push_back(table_json<5>(rotations, icosahedral_character_table(rotations)));
    tables.push_back(table_json<5>(binary, cached_binary_icosahedral_table()));
  }
  c["data"] = {
      {"format_version", 1},
      {"family", family},
      {"quaternion_format", certificate_format::golden_quaternion},
      {"value_format", t ? certificate_format::value_T : certificate_format::value_I},
      {"generators", t ? "q3 = (1+i+j+k)/2 (2 pi/3 about the vertex axis (1,1,1)) and qi = i (pi about x, through two edge midpoints)"
                       : "q3 = (1+i+j+k)/2 (2 pi/3 about (1,1,1), through two face centres of the icosahedron) and q5 = (phi+i+j/phi)/2 "
                         "(2 pi/5 about the vertex axis (phi,1,0))"},
      {"character_rules",
       t ? "A = 1; 1E: the one-dimensional character with value omega = e^{2 pi i/3} on 4C3, 2E = conj(1E); T = tr R = 4w^2-1; "
           "E1/2 = 2w (the SU(2) representation); 1F3/2 = E1/2 x 1E; 2F3/2 = E1/2 x 2E"
         : "A = 1; T1 = tr R = 4w^2-1; T2 = T1 with sqrt5 -> -sqrt5; H = Sym^2 T1 - A; G = T1 x T2 - H; E1/2 = 2w; "
           "E7/2 = E1/2 with sqrt5 -> -sqrt5; G3/2 = E1/2 x T1 - E1/2; I5/2 = E1/2 x H - G3/2"},
      {"elements", elements},
      {"tables", tables},
      {"Mmax", kCertificatePolyhedralMmax},
      {"period", P},
      {"rows", rows}};
  return c;
}

}  // namespace cubemono

// The independent re-checking path: reads the stored data and recomputes every claim with exact
// arithmetic only. No checker file includes the group, character-table, representation, branching
// or lattice headers, and the checker target does not link them, so an error there cannot hide
// an error here.
#include "cubemono/certify/check_certificate.h"

#include "cubemono/certify/checker_support.h"

namespace cubemono {

using namespace checker;

CheckList check_certificate(const CertificateJson& c) {
  Report rep;
  try {
    validate_certificate(c);
  } catch (const MalformedCertificate& e) {
    rep.add(false, "the certificate is well-formed", e.what());
    return rep;
  }
  try {
    std::string kind = c.at("kind").get<std::string>();
    rep.add(!c.at("claim").get<std::string>().empty() && !c.at("recheck").get<std::string>().empty(),
              "the certificate states its claim and its re-check command");
    const Json& data = c.at("data");
    if (kind == "cube_groups") {
      check_cube_groups(data, rep);
    } else if (kind == "character_table") {
      const StoredTable t = parse_table(data);
      check_table(t, rep);
      check_names(t, rep);
    } else if (kind == "representations") {
      check_representations(data, rep);
    } else if (kind == "branching") {
      check_branching(data, rep);
    } else if (kind == "periodicity") {
      check_periodicity(data, rep);
    } else if (kind == "lattice") {
      check_lattice(data, rep);
    } else if (kind == "lowest_landau_level") {
      check_lowest_landau_level(data, rep);
    } else {
      rep.add(false, "a known kind of certificate", "'" + kind + "'");
    }
  } catch (const std::exception& e) {
    // A well-formed file whose data still stops a check (a rotated site that is not listed, say).
    rep.add(false, "the checks run to the end", e.what());
  }
  return rep;
}

}  // namespace cubemono

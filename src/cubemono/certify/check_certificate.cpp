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
    } else {
      rep.add(false, "unknown certificate kind '" + kind + "'");
    }
  } catch (const std::exception& e) {
    rep.add(false, std::string("malformed certificate: ") + e.what());
  }
  return rep;
}

}  // namespace cubemono

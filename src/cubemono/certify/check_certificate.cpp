// The independent re-checking path: reads the stored data and recomputes every claim with exact
// arithmetic only. No checker file includes the group, character-table, representation, branching
// or lattice headers, and the checker target does not link them, so an error there cannot hide
// an error here.
#include "cubemono/certify/check_certificate.h"

#include <algorithm>

#include "cubemono/certify/checker_support.h"

namespace cubemono {

using namespace checker;

namespace {

// A certificate held whole in memory, seen as a source: its skeleton is a copy without the
// streamed arrays' entries, which are visited in place.
class DocumentSource final : public CertificateSource {
 public:
  explicit DocumentSource(const Json& c) : c_(c) {
    if (!c.is_object()) {
      skeleton_ = c;
      return;
    }
    skeleton_ = Json::object();
    for (const auto& kv : c.items()) {
      if (kv.key() != "data" || !kv.value().is_object()) {
        skeleton_[kv.key()] = kv.value();
        continue;
      }
      Json data = Json::object();
      for (const auto& field : kv.value().items())
        data[field.key()] = is_streamed(field.key(), field.value()) ? Json::array() : field.value();
      skeleton_["data"] = std::move(data);
    }
  }
  const Json& skeleton() const override { return skeleton_; }
  std::size_t streamed_count(const std::string& key) const override { return array(key) ? array(key)->size() : 0; }
  void for_each_streamed(const std::string& key, const EntryVisitor& f) const override {
    if (const Json* a = array(key))
      for (std::size_t i = 0; i < a->size(); ++i) f(i, (*a)[i]);
  }

 private:
  static bool is_streamed(const std::string& key, const Json& v) {
    const auto& keys = certificate_streamed_keys();
    return v.is_array() && std::find(keys.begin(), keys.end(), key) != keys.end();
  }
  const Json* array(const std::string& key) const {
    if (!c_.is_object() || !c_.contains("data") || !c_.at("data").is_object() || !c_.at("data").contains(key)) return nullptr;
    const Json& v = c_.at("data").at(key);
    return is_streamed(key, v) ? &v : nullptr;
  }
  const Json& c_;
  Json skeleton_;
};

}  // namespace

void validate_certificate(const CertificateJson& c) { validate_certificate(DocumentSource(c)); }

CheckList check_certificate(const CertificateJson& c) { return check_certificate(DocumentSource(c)); }

CheckList check_certificate(const CertificateSource& source) {
  Report rep;
  try {
    validate_certificate(source);
  } catch (const MalformedCertificate& e) {
    rep.add(false, "the certificate is well-formed", e.what());
    return rep;
  }
  const Json& c = source.skeleton();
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
      check_branching(data, source.streamed_count("rows"), [&](const auto& f) { for_each_valid_entry(source, f); }, rep);
    } else if (kind == "periodicity") {
      check_periodicity(data, rep);
    } else if (kind == "polyhedral") {
      check_polyhedral(data, source.streamed_count("rows"), [&](const auto& f) { for_each_valid_entry(source, f); }, rep);
    } else if (kind == "lattice") {
      check_lattice([&](const auto& f) { for_each_valid_entry(source, f); }, rep);
    } else if (kind == "lowest_landau_level") {
      check_lowest_landau_level(data, rep);
    } else {
      rep.add(false, "a known kind of certificate", "'" + kind + "'");
    }
  } catch (const MalformedCertificate& e) {
    // The file changed between the validating reading and the checking one.
    rep.add(false, "the certificate is well-formed", e.what());
  } catch (const std::exception& e) {
    // A well-formed file whose data still stops a check (a rotated site that is not listed, say).
    rep.add(false, "the checks run to the end", e.what());
  }
  return rep;
}

}  // namespace cubemono

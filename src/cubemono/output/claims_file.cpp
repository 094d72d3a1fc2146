#include "cubemono/output/claims_file.h"

#include <cmath>
#include <filesystem>
#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "cubemono/core/bounded_file.h"
#include "cubemono/core/json_input.h"
#include "cubemono/lattice/cube_lattice.h"
#include "cubemono/output/npy.h"

namespace cubemono {

namespace {

using Json = nlohmann::json;

[[noreturn]] void bad(const std::string& where, const std::string& what) { throw std::invalid_argument(where + ": " + what); }

void only_keys(const Json& j, const std::set<std::string>& allowed, const std::string& where) {
  for (const auto& [key, value] : j.items())
    if (!allowed.count(key)) bad(where, "unknown key '" + key + "'");
}

const Json& required(const Json& j, const std::string& key, const std::string& where) {
  if (!j.contains(key)) bad(where, "the key '" + key + "' is missing");
  return j.at(key);
}

long integer(const Json& j, const std::string& where, long lo, long hi) {
  // Integers only: 4.0 or "4" or 2^40 are refused rather than narrowed.
  if (!j.is_number_integer()) bad(where, "expected an integer");
  const long long v = j.is_number_unsigned() ? static_cast<long long>(std::min<std::uint64_t>(j.get<std::uint64_t>(), 1ull << 62))
                                             : j.get<long long>();
  if (v < lo || v > hi) bad(where, std::to_string(v) + " is outside " + std::to_string(lo) + ".." + std::to_string(hi));
  return static_cast<long>(v);
}

}  // namespace

ClaimSet read_claims(const std::string& path) {
  const std::string text = read_bounded_file(path, kMaxTextInputBytes, "claims file");
  Json j;
  try {
    j = parse_json_unique_keys<Json>(text);
  } catch (const DuplicateJsonKey& e) {
    bad(path, std::string("not usable JSON: ") + e.what());
  } catch (const Json::exception& e) {
    // parse_error, and out_of_range for a number beyond a double (found by tests/fuzz/fuzz_readers).
    bad(path, std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object()) bad(path, "expected a JSON object");
  only_keys(j, {"M", "Nd", "hamiltonian", "manifolds"}, path);
  ClaimSet c;
  c.M = integer(required(j, "M", path), path + ": M", 0, 10000);
  c.nd = static_cast<int>(integer(required(j, "Nd", path), path + ": Nd", 2, kMaxNd));
  const Json& h = required(j, "hamiltonian", path);
  if (!h.is_string()) bad(path + ": hamiltonian", "expected a string");
  const std::string kind = h.get<std::string>();
  if (kind == "continuum") c.kind = HamiltonianKind::Continuum;
  else if (kind == "hofstadter") c.kind = HamiltonianKind::Hofstadter;
  else if (kind == "onsite") c.kind = HamiltonianKind::Onsite;
  else bad(path + ": hamiltonian", "'" + kind + "' is not continuum, hofstadter or onsite");
  const Json& list = required(j, "manifolds", path);
  if (!list.is_array() || list.empty()) bad(path + ": manifolds", "expected a non-empty array");
  const std::size_t sites = cube_site_count(c.nd);
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string where = path + ": manifolds[" + std::to_string(i) + "]";
    const Json& m = list[i];
    if (!m.is_object()) bad(where, "expected an object");
    only_keys(m, {"energy", "degeneracy", "label", "vectors"}, where);
    Claim k;
    const Json& e = required(m, "energy", where);
    if (!e.is_number()) bad(where + ".energy", "expected a number");
    k.energy = e.get<double>();
    if (!std::isfinite(k.energy)) bad(where + ".energy", "not a finite number");
    k.degeneracy = static_cast<std::size_t>(integer(required(m, "degeneracy", where), where + ".degeneracy", 1, static_cast<long>(sites)));
    const Json& l = required(m, "label", where);
    if (!l.is_string()) bad(where + ".label", "expected a string");
    k.label = l.get<std::string>();
    if (m.contains("vectors")) {
      if (!m.at("vectors").is_string()) bad(where + ".vectors", "expected the path of a .npy file");
      const std::filesystem::path file = std::filesystem::path(path).parent_path() / m.at("vectors").get<std::string>();
      try {
        k.vectors = read_npy_complex(file.string());
      } catch (const std::invalid_argument& err) {
        bad(where + ".vectors", err.what());
      }
    }
    c.claims.push_back(std::move(k));
  }
  // The labels and the vectors' shapes: the same checks as for claims built in code.
  try {
    check_claims(c);
  } catch (const std::invalid_argument& err) {
    bad(path, err.what());
  }
  return c;
}

}  // namespace cubemono

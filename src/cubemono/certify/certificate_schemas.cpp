// The schema of every certificate kind, and the structural rules a schema cannot state (lengths
// that must agree, indices below a count read from the same file). Both run before any arithmetic.
#include <algorithm>
#include <cmath>
#include <map>

#include "cubemono/core/json.h"
#include "cubemono/certify/checker_support.h"
#include "cubemono/certify/json_schema.h"
#include "cubemono/certify/quadratic_field.h"
#include "cubemono/core/lll_rule.h"

namespace cubemono {

namespace certificate_format {
const char* const quaternion = "w x y z for q = w + x i + y j + z k, components in Q(sqrt2)";
const char* const element_2O = "quaternion w x y z";
const char* const element_O = "rotation matrix, 9 rationals row by row";
const char* const entry = "re|im with re, im in Q(sqrt2); a lone value is real";
const char* const phase = "integers k for the exact phase k pi / D; theta per link i -> j as listed";
const char* const golden_quaternion = "w x y z for q = w + x i + y j + z k, components a+b*sqrt5 in Q(sqrt5)";
const char* const value_T = "a+b*i*sqrt3 in Q(sqrt -3) = Q(zeta3)";
const char* const value_I = "a+b*sqrt5 in Q(sqrt5)";
const char* const lattice_operator = "(U psi)(r) = exp(i pi phase[r] / D) psi(R^-1 r); image[i] = index of R(site i)";
}  // namespace certificate_format

namespace {


// --- schema builders: every listed field required, no others allowed --------------------------

Json integer(long long lo, long long hi) { return {{"type", "integer"}, {"minimum", lo}, {"maximum", hi}}; }
Json boolean() { return {{"type", "boolean"}}; }
Json prose() { return {{"type", "string"}, {"maxLength", 10000}, {"description", "prose for the reader; not read by the checker"}}; }
// A number the generating solver reports about its own run; the re-derivation makes its own run
// and does not compare this one.
Json reported(Json type) {
  type["description"] = "reported by the generating solver; not compared by the recheck, which makes its own run";
  return type;
}
Json constant(const std::string& s) { return {{"const", s}}; }
Json one_of(const std::vector<std::string>& values) { return {{"enum", values}}; }
Json ref(const std::string& name) { return {{"$ref", "#/$defs/" + name}}; }
// An exact value as text; the length bound keeps GMP's work per value small.
Json exact(const std::string& format, std::size_t max_length = 400) {
  return {{"type", "string"}, {"minLength", 1}, {"maxLength", max_length}, {"format", format}};
}
Json array(Json items, std::size_t lo, std::size_t hi) {
  return {{"type", "array"}, {"minItems", lo}, {"maxItems", hi}, {"items", std::move(items)}};
}
Json object(std::initializer_list<std::pair<const char*, Json>> fields) {
  Json properties = Json::object(), required = Json::array();
  for (const auto& [name, schema] : fields) {
    properties[name] = schema;
    required.push_back(name);
  }
  return {{"type", "object"}, {"required", required}, {"properties", properties}, {"additionalProperties", false}};
}
// An object whose keys are free (irrep names) and whose values all follow `values`.
Json map_of(Json values) { return {{"type", "object"}, {"additionalProperties", std::move(values)}}; }
Json name() { return {{"type", "string"}, {"minLength", 1}, {"maxLength", 16}}; }

// The work budget of one certificate: what the kinds need today with room to grow, and small
// enough that checking stays within seconds.
constexpr long long kMaxBranchingM = 100000;  // rows cost O(1) each (check_branching.cpp)
constexpr long long kMaxLatticeNd = 16, kMaxLattices = 16, kMaxFields = 16, kMaxLatticeM = 1000, kMaxPhaseD = 1000000000;
constexpr long long kMaxLllM = 200, kMaxLllNd = 40;  // a re-proof at N_d = 40 takes seconds

Json kind_schema(const std::string& kind, Json data, Json defs) {
  Json s = object({{"kind", constant(kind)}, {"claim", prose()}, {"recheck", prose()}, {"generated_by", prose()},
                   {"cubemono", object({{"version", prose()}, {"commit", prose()}})}, {"data", std::move(data)}});
  s["$schema"] = "https://json-schema.org/draft/2020-12/schema";
  s["title"] = "cubemono certificate: " + kind;
  s["$defs"] = std::move(defs);
  s["properties"]["claim"]["minLength"] = 1;
  return s;
}

Json table_defs() {
  return {{"table", object({{"group", one_of({"O", "2O"})},
                            {"order", integer(1, 48)},
                            {"classes", array(object({{"name", name()},
                                                      {"size", integer(1, 48)},
                                                      {"w", exact("qsqrt2")},
                                                      {"representative", exact("quaternion")}}),
                                              1, 8)},
                            {"irreps", array(object({{"name", name()}, {"spinorial", boolean()},
                                                     {"characters", array(exact("qsqrt2"), 1, 8)}}),
                                             1, 8)}})}};
}

std::map<std::string, Json> make_schemas() {
  std::map<std::string, Json> s;
  s["cube_groups"] = kind_schema(
      "cube_groups",
      object({{"quaternion_format", constant(certificate_format::quaternion)},
              {"generators", array(exact("quaternion"), 2, 2)},
              {"elements_2O", array(exact("quaternion"), 1, 48)},
              {"element_orders_2O", array(integer(1, 48), 1, 48)},
              {"classes_2O", array(object({{"name", name()}, {"elements", array(integer(0, 47), 1, 48)}}), 1, 48)},
              {"class_sizes_O", array(object({{"name", name()}, {"size", integer(1, 24)}}), 1, 24)}}),
      Json::object());
  s["character_table"] = kind_schema("character_table", ref("table"), table_defs());
  s["representations"] = kind_schema(
      "representations",
      object({{"group", one_of({"O", "2O"})},
              {"element_format", one_of({certificate_format::element_2O, certificate_format::element_O})},
              {"entry_format", constant(certificate_format::entry)},
              {"elements", array(exact("element"), 1, 48)},
              {"element_class", array(integer(0, 7), 1, 48)},
              {"irreps", array(object({{"name", name()},
                                       {"characters", array(exact("qsqrt2"), 1, 8)},
                                       {"matrices", array(array(array(exact("cyc8"), 1, 4), 1, 4), 1, 48)}}),
                               1, 8)}}),
      Json::object());
  s["branching"] = kind_schema(
      "branching",
      object({{"Mmax", integer(0, kMaxBranchingM)},
              {"character_formula", prose()},
              {"tables", array(ref("table"), 2, 2)},
              {"rows", array(object({{"M", integer(0, kMaxBranchingM)},
                                     {"group", one_of({"O", "2O"})},
                                     {"decomposition", map_of(integer(0, kMaxBranchingM + 1))}}),
                             1, kMaxBranchingM + 1)}}),
      table_defs());
  s["periodicity"] = kind_schema("periodicity",
                                 object({{"lemma", prose()},
                                         {"tables", array(ref("table"), 2, 2)},
                                         {"direct_check_Mmax", integer(0, kMaxBranchingM)},
                                         {"direct_check_holds", boolean()}}),
                                 table_defs());
  const long long max_sites = 6 * kMaxLatticeNd * kMaxLatticeNd, max_index = max_sites - 1;
  const Json op = object({{"image", array(integer(0, max_index), 1, max_sites)},
                          {"phase", array(integer(0, 2 * kMaxPhaseD - 1), 1, max_sites)}});
  const Json polyhedral_table = object({{"group", one_of({"T", "2T", "I", "2I"})},
                                        {"order", integer(1, 120)},
                                        {"classes", array(object({{"name", name()},
                                                                  {"size", integer(1, 120)},
                                                                  {"w", exact("golden")},
                                                                  {"representative", exact("golden_quaternion")}}),
                                                          1, 9)},
                                        {"irreps", array(object({{"name", name()}, {"spinorial", boolean()},
                                                                 {"characters", array(exact("quadratic"), 1, 9)}}),
                                                         1, 9)}});
  s["polyhedral"] = kind_schema(
      "polyhedral",
      object({{"format_version", integer(1, 1)},
              {"family", one_of({"T", "I"})},
              {"quaternion_format", constant(certificate_format::golden_quaternion)},
              {"value_format", one_of({certificate_format::value_T, certificate_format::value_I})},
              {"generators", prose()},
              {"character_rules", prose()},
              {"elements", array(exact("golden_quaternion"), 1, 120)},
              {"tables", array(polyhedral_table, 2, 2)},
              {"Mmax", integer(0, 1000)},
              {"period", integer(1, 1000)},
              {"rows", array(object({{"M", integer(0, 1000)},
                                     {"group", one_of({"T", "2T", "I", "2I"})},
                                     {"decomposition", map_of(integer(0, 1001))}}),
                             1, 1001)}}),
      Json::object());
  s["lattice"] = kind_schema(
      "lattice",
      object({{"format_version", integer(certificate_format::lattice_version, certificate_format::lattice_version)},
              {"phase_format", constant(certificate_format::phase)},
              {"operator_format", constant(certificate_format::lattice_operator)},
              {"hamiltonian", prose()},
              {"lattices", array(object({{"Nd", integer(2, kMaxLatticeNd)},
                                         {"sites", array(array(integer(0, kMaxLatticeNd - 1), 3, 3), 1, max_sites)},
                                         {"links", array(array(integer(0, max_index), 2, 2), 1, 2 * max_sites)},
                                         {"plaquettes", array(array(integer(0, max_index), 4, 4), 1, max_sites)},
                                         {"fields", array(object({{"M", integer(0, kMaxLatticeM)},
                                                                  {"D", integer(1, kMaxPhaseD)},
                                                                  {"theta", array(integer(0, 2 * kMaxPhaseD - 1), 1, 2 * max_sites)},
                                                                  {"C4", op},
                                                                  {"C3", op}}),
                                                          1, kMaxFields)}}),
                                 1, kMaxLattices)}}),
      Json::object());
  const Json counts = map_of(integer(1, kMaxLllM + 1));
  const Json decimal = exact("decimal", 40);
  const Json interval = object({{"lower", decimal}, {"upper", decimal}});
  s["lowest_landau_level"] = kind_schema(
      "lowest_landau_level",
      object({{"format_version", integer(certificate_format::lowest_landau_level_version, certificate_format::lowest_landau_level_version)},
              {"M", integer(0, kMaxLllM)},
              {"Nd", integer(3, kMaxLllNd)},
              {"hamiltonian", constant("continuum")},
              {"group", one_of({"O", "2O"})},
              {"rule", object({{"length_ratio_min", integer(kMinLengthRatio, kMinLengthRatio)},
                               {"Nd_min", integer(kMinRuleNd, kMinRuleNd)},
                               {"mean_tolerance", constant("0.05")},
                               {"width_tolerance", constant("0.05")},
                               {"gap_min_over_B", constant("1")},
                               {"statement", prose()}})},
              {"tables", array(ref("table"), 2, 2)},
              {"shift", decimal},
              {"below_shift", integer(0, 1000000000)},
              {"manifolds", array(object({{"degeneracy", integer(1, kMaxLllM + 1)},
                                          {"label", name()},
                                          {"decomposition", counts},
                                          {"energy", interval},
                                          {"label_radius", decimal}}),
                                  1, kMaxLllM + 1)},
              {"level", object({{"mean", interval}, {"width_upper", decimal}, {"gap_lower", decimal}})},
              {"decomposition", counts},
              {"expected_decomposition", counts},
              {"cross_check", object({{"bits", reported(integer(0, 4096))}, {"labels", array(name(), 1, kMaxLllM + 1)}})},
              {"trusted", prose()}}),
      table_defs());
  return s;
}

const std::map<std::string, Json>& schemas() {
  static const std::map<std::string, Json> s = make_schemas();
  return s;
}

// The exact formats, read by the parsers the checker itself uses.
std::string format_problem(const std::string& format, const std::string& value) {
  static const std::map<std::string, std::string> expected = {
      {"qsqrt2", "a value of Q(sqrt2) such as -3/4+1/2*sqrt2"},
      {"cyc8", "a value of Q(zeta8) as re|im"},
      {"quaternion", "a quaternion 'w x y z' over Q(sqrt2)"},
      {"rotation", "a 3x3 rational matrix, 9 rationals"},
      {"element", "a quaternion (4 values) or a rotation (9 rationals)"},
      {"decimal", "a decimal number"},
      {"golden", "a value of Q(sqrt5) such as 1/4+1/4*sqrt5"},
      {"golden_quaternion", "a quaternion 'w x y z' over Q(sqrt5)"},
      {"quadratic", "a value a+b*sqrt5 or a+b*i*sqrt3"}};
  auto it = expected.find(format);
  if (it == expected.end()) throw std::logic_error("unknown format '" + format + "' in a schema");
  try {
    if (format == "qsqrt2") parse_qsqrt2(value);
    else if (format == "cyc8") parse_cyc8(value);
    else if (format == "quaternion") checker::parse_quaternion(value);
    else if (format == "rotation") checker::parse_rotation(value);
    else if (format == "golden") checker::parse_quadratic<5>(value);
    else if (format == "golden_quaternion") {
      const std::vector<std::string> w = checker::split_words(value);
      if (w.size() != 4) return it->second;
      for (const std::string& c : w) checker::parse_quadratic<5>(c);
    } else if (format == "quadratic") {
      if (value.find("i*sqrt3") != std::string::npos) checker::parse_quadratic<-3>(value);
      else checker::parse_quadratic<5>(value);
    }
    else if (format == "element") {
      if (checker::split_words(value).size() == 4) checker::parse_quaternion(value);
      else checker::parse_rotation(value);
    } else {
      // A plain finite decimal (no "inf", "nan" or hexadecimal, which stod would take).
      std::size_t used = 0;
      const double x = std::stod(value, &used);
      if (used != value.size() || value.find_first_not_of("+-0123456789.eE") != std::string::npos || !std::isfinite(x)) return it->second;
    }
  } catch (const std::exception&) {
    // The parsers' refusals (std::invalid_argument, std::out_of_range from stod) are all "not in
    // this format".
    return it->second;
  }
  return "";
}

// --- the rules beyond the schema --------------------------------------------------------------

[[noreturn]] void malformed(const std::string& at, const std::string& expected) { throw MalformedCertificate(at, expected); }

void table_rules(const Json& t, const std::string& at) {
  const std::size_t classes = t.at("classes").size();
  for (std::size_t i = 0; i < t.at("irreps").size(); ++i)
    if (t.at("irreps")[i].at("characters").size() != classes)
      malformed(pointer_child(pointer_child(pointer_child(at, "irreps"), i), "characters"),
                "one value per class (" + std::to_string(classes) + ")");
}

void two_table_rules(const Json& data, const std::string& at) {
  const Json& tables = data.at("tables");
  for (std::size_t p = 0; p < 2; ++p) {
    const std::string here = pointer_child(pointer_child(at, "tables"), p);
    if (tables[p].at("group") != (p == 0 ? "O" : "2O")) malformed(pointer_child(here, "group"), p == 0 ? "\"O\"" : "\"2O\"");
    table_rules(tables[p], here);
  }
}

// One row of a branching certificate, with the skeleton's tables and Mmax.
void branching_row_rules(const Json& data, std::size_t r, const Json& row) {
  const std::string at = pointer_child("/data/rows", r);
  const long long M = row.at("M").get<long long>();
  if (M > data.at("Mmax").get<long long>()) malformed(pointer_child(at, "M"), "M in 0..Mmax = " + std::to_string(data.at("Mmax").get<long long>()));
  const Json& irreps = data.at("tables")[static_cast<std::size_t>(M % 2)].at("irreps");
  for (const auto& kv : row.at("decomposition").items()) {
    bool known = false;
    for (const Json& i : irreps) known = known || i.at("name") == kv.key();
    if (!known) malformed(pointer_child(pointer_child(at, "decomposition"), kv.key()), "an irrep of the table for M's parity");
  }
}

void representation_rules(const Json& data) {
  const std::string group = data.at("group").get<std::string>();
  if (data.at("element_format") != (group == "2O" ? certificate_format::element_2O : certificate_format::element_O))
    malformed("/data/element_format", "the element format of " + group);
  const std::size_t n = data.at("elements").size(), words = group == "2O" ? 4 : 9;
  for (std::size_t e = 0; e < n; ++e)
    if (checker::split_words(data.at("elements")[e].get<std::string>()).size() != words)
      malformed(pointer_child("/data/elements", e), group == "2O" ? "a quaternion" : "a rotation matrix");
  if (data.at("element_class").size() != n) malformed("/data/element_class", "one class index per element (" + std::to_string(n) + ")");
  const Json& irreps = data.at("irreps");
  const std::size_t classes = irreps[0].at("characters").size();
  for (std::size_t e = 0; e < n; ++e)
    if (data.at("element_class")[e].get<std::size_t>() >= classes)
      malformed(pointer_child("/data/element_class", e), "a class index below " + std::to_string(classes));
  for (std::size_t i = 0; i < irreps.size(); ++i) {
    const std::string at = pointer_child("/data/irreps", i);
    if (irreps[i].at("characters").size() != classes)
      malformed(pointer_child(at, "characters"), "one value per class (" + std::to_string(classes) + ")");
    const Json& matrices = irreps[i].at("matrices");
    if (matrices.size() != n) malformed(pointer_child(at, "matrices"), "one matrix per element (" + std::to_string(n) + ")");
    const std::size_t d = matrices[0].size();
    for (std::size_t e = 0; e < n; ++e) {
      if (matrices[e].size() != d) malformed(pointer_child(pointer_child(at, "matrices"), e), "a " + std::to_string(d) + "x" + std::to_string(d) + " matrix");
      for (std::size_t r = 0; r < d; ++r)
        if (matrices[e][r].size() != d)
          malformed(pointer_child(pointer_child(pointer_child(at, "matrices"), e), r), "a row of " + std::to_string(d) + " entries");
    }
  }
}

void cube_group_rules(const Json& data) {
  const std::size_t n = data.at("elements_2O").size();
  if (data.at("element_orders_2O").size() != n)
    malformed("/data/element_orders_2O", "one order per element (" + std::to_string(n) + ")");
  const Json& classes = data.at("classes_2O");
  for (std::size_t c = 0; c < classes.size(); ++c)
    for (std::size_t k = 0; k < classes[c].at("elements").size(); ++k)
      if (classes[c].at("elements")[k].get<std::size_t>() >= n)
        malformed(pointer_child(pointer_child(pointer_child("/data/classes_2O", c), "elements"), k),
                  "an element index below " + std::to_string(n));
}

// One lattice of a lattice certificate.
void lattice_rules(std::size_t l, const Json& lat) {
  const std::string at = pointer_child("/data/lattices", l);
  const long long nd = lat.at("Nd").get<long long>();
  const std::size_t sites = lat.at("sites").size(), links = lat.at("links").size();
  auto indices_below = [&](const std::string& key, long long bound, const std::string& what) {
    const Json& rows = lat.at(key);
    for (std::size_t r = 0; r < rows.size(); ++r)
      for (std::size_t k = 0; k < rows[r].size(); ++k)
        if (rows[r][k].get<long long>() >= bound)
          malformed(pointer_child(pointer_child(pointer_child(at, key), r), k), what);
  };
  indices_below("sites", nd, "a coordinate in 0..N_d-1 = " + std::to_string(nd - 1));
  indices_below("links", static_cast<long long>(sites), "a site index below " + std::to_string(sites));
  indices_below("plaquettes", static_cast<long long>(sites), "a site index below " + std::to_string(sites));
  const Json& fields = lat.at("fields");
  for (std::size_t f = 0; f < fields.size(); ++f) {
    const std::string fat = pointer_child(pointer_child(at, "fields"), f);
    const long long D = fields[f].at("D").get<long long>();
    auto values_below = [&](const Json& v, long long bound, const std::string& where, const std::string& what) {
      for (std::size_t k = 0; k < v.size(); ++k)
        if (v[k].get<long long>() >= bound) malformed(pointer_child(where, k), what);
    };
    const Json& theta = fields[f].at("theta");
    if (theta.size() != links) malformed(pointer_child(fat, "theta"), "one phase per link (" + std::to_string(links) + ")");
    values_below(theta, 2 * D, pointer_child(fat, "theta"), "a phase in 0..2D-1");
    for (const char* g : {"C4", "C3"}) {
      const std::string gat = pointer_child(fat, g);
      const Json& op = fields[f].at(g);
      for (const char* part : {"image", "phase"})
        if (op.at(part).size() != sites)
          malformed(pointer_child(gat, part), "one entry per site (" + std::to_string(sites) + ")");
      values_below(op.at("image"), static_cast<long long>(sites), pointer_child(gat, "image"), "a site index below " + std::to_string(sites));
      values_below(op.at("phase"), 2 * D, pointer_child(gat, "phase"), "a phase in 0..2D-1");
    }
  }
}

void lll_rules(const Json& data) {
  const std::string group = data.at("M").get<long long>() % 2 == 0 ? "O" : "2O";
  if (data.at("group") != group) malformed("/data/group", "\"" + group + "\" (the group of M's parity)");
  two_table_rules(data, "/data");
  const Json& manifolds = data.at("manifolds");
  const Json& labels = data.at("cross_check").at("labels");
  if (labels.size() != manifolds.size()) malformed("/data/cross_check/labels", "one label per manifold (" + std::to_string(manifolds.size()) + ")");
  const checker::StoredTable t = checker::parse_table(data.at("tables").at(data.at("M").get<long long>() % 2));
  auto irreps_known = [&](const Json& counts, const std::string& at) {
    for (const auto& kv : counts.items())
      if (std::find(t.irrep_names.begin(), t.irrep_names.end(), kv.key()) == t.irrep_names.end())
        malformed(pointer_child(at, kv.key()), "an irrep of " + t.group);
  };
  for (std::size_t k = 0; k < manifolds.size(); ++k) irreps_known(manifolds[k].at("decomposition"), pointer_child(pointer_child("/data/manifolds", k), "decomposition"));
  irreps_known(data.at("decomposition"), "/data/decomposition");
  irreps_known(data.at("expected_decomposition"), "/data/expected_decomposition");
}


// The fields of a kind's data (none for a kind whose data is a $ref, the character table).
const Json& data_fields(const std::string& kind) {
  static const Json none = Json::object();
  const Json& data = schemas().at(kind).at("properties").at("data");
  return data.contains("properties") ? data.at("properties") : none;
}

// The streamed field of a kind's data ("" if it has none).
std::string streamed_key(const std::string& kind) {
  for (const std::string& key : certificate_streamed_keys())
    if (data_fields(kind).contains(key)) return key;
  return "";
}

// The schema of a kind's skeleton: as the kind's, with a streamed array's entries unconstrained
// there (they are validated one at a time, entry_schema) and its length bounds checked on the
// count the source reports (streamed_length_rules).
std::map<std::string, Json> make_skeleton_schemas() {
  std::map<std::string, Json> out;
  for (const auto& [kind, schema] : schemas()) {
    Json skeleton = schema;
    const std::string key = streamed_key(kind);
    if (!key.empty()) skeleton["properties"]["data"]["properties"][key] = {{"type", "array"}};
    out[kind] = std::move(skeleton);
  }
  return out;
}

const Json& skeleton_schema(const std::string& kind) {
  static const std::map<std::string, Json> s = make_skeleton_schemas();
  return s.at(kind);
}

const Json& entry_schema(const std::string& kind, const std::string& key) {
  return data_fields(kind).at(key);
}

void streamed_length_rules(const std::string& kind, const std::string& key, std::size_t n) {
  const Json& s = entry_schema(kind, key);
  const std::string at = "/data/" + key;
  if (n < s.at("minItems").get<std::size_t>()) malformed(at, "expected at least " + s.at("minItems").dump() + " entries, found " + std::to_string(n));
  if (n > s.at("maxItems").get<std::size_t>()) malformed(at, "expected at most " + s.at("maxItems").dump() + " entries, found " + std::to_string(n));
}

// The kind's rules on the skeleton alone (a streamed entry's rules are entry_rules).
void polyhedral_rules(const Json& data) {
  const bool t = data.at("family") == "T";
  if (data.at("value_format") != (t ? certificate_format::value_T : certificate_format::value_I))
    malformed("/data/value_format", std::string("the values of family ") + (t ? "T: " : "I: ") + (t ? certificate_format::value_T : certificate_format::value_I));
  for (std::size_t k = 0; k < 2; ++k) {
    const std::string at = pointer_child(pointer_child("/data", "tables"), k);
    table_rules(data.at("tables")[k], at);
    const Json& irreps = data.at("tables")[k].at("irreps");
    for (std::size_t i = 0; i < irreps.size(); ++i)
      for (std::size_t c = 0; c < irreps[i].at("characters").size(); ++c) {
        const std::string v = irreps[i].at("characters")[c].get<std::string>();
        const bool sqrt5 = v.find("sqrt5") != std::string::npos, sqrt3 = v.find("sqrt3") != std::string::npos;
        if ((t && sqrt5) || (!t && sqrt3))
          malformed(pointer_child(pointer_child(pointer_child(pointer_child(at, "irreps"), i), "characters"), c),
                    t ? certificate_format::value_T : certificate_format::value_I);
      }
  }
}

void skeleton_rules(const std::string& kind, const Json& data) {
  if (kind == "polyhedral") polyhedral_rules(data);
  else if (kind == "character_table") table_rules(data, "/data");
  else if (kind == "branching") two_table_rules(data, "/data");
  else if (kind == "periodicity") two_table_rules(data, "/data");
  else if (kind == "representations") representation_rules(data);
  else if (kind == "cube_groups") cube_group_rules(data);
  else if (kind == "lowest_landau_level") lll_rules(data);
}

void entry_rules(const std::string& kind, const Json& data, std::size_t i, const Json& entry) {
  if (kind == "branching") branching_row_rules(data, i, entry);
  else if (kind == "lattice") lattice_rules(i, entry);
}

}  // namespace

namespace checker {

void for_each_valid_entry(const CertificateSource& c, const CertificateSource::EntryVisitor& f) {
  const Json& skeleton = c.skeleton();
  const std::string kind = skeleton.at("kind").get<std::string>(), key = streamed_key(kind);
  if (key.empty()) return;
  const Json& items = entry_schema(kind, key).at("items");
  const Json& data = skeleton.at("data");
  std::size_t seen = 0;
  c.for_each_streamed(key, [&](std::size_t i, const Json& entry) {
    validate_json_at(entry, items, certificate_schema(kind), pointer_child("/data/" + key, i), format_problem);
    entry_rules(kind, data, i, entry);
    f(i, entry);
    ++seen;
  });
  // A file read again after it was validated must still hold what was validated.
  if (seen != c.streamed_count(key)) malformed("/data/" + key, "the same entries on every reading (the file changed while it was read)");
}

}  // namespace checker

const std::vector<std::string>& certificate_streamed_keys() {
  static const std::vector<std::string> keys = {"rows", "lattices"};
  return keys;
}

std::vector<std::string> certificate_kinds() {
  std::vector<std::string> kinds;
  for (const auto& kv : schemas()) kinds.push_back(kv.first);
  return kinds;
}

const CertificateJson& certificate_schema(const std::string& kind) {
  auto it = schemas().find(kind);
  if (it == schemas().end()) throw std::invalid_argument("unknown certificate kind '" + kind + "'");
  return it->second;
}

void validate_certificate(const CertificateSource& source) {
  const Json& c = source.skeleton();
  if (!c.is_object()) throw MalformedCertificate("", "expected an object");
  if (!c.contains("kind") || !c.at("kind").is_string()) throw MalformedCertificate("/kind", "expected the certificate's kind as a string");
  const std::string kind = c.at("kind").get<std::string>();
  if (!schemas().count(kind)) {
    std::string known;
    for (const std::string& k : certificate_kinds()) known += (known.empty() ? "" : ", ") + k;
    throw MalformedCertificate("/kind", "one of " + known + ", found \"" + kind + "\"");
  }
  validate_json(c, skeleton_schema(kind), format_problem);
  const std::string key = streamed_key(kind);
  if (!key.empty()) streamed_length_rules(kind, key, source.streamed_count(key));
  skeleton_rules(kind, c.at("data"));
  checker::for_each_valid_entry(source, [](std::size_t, const Json&) {});
}

}  // namespace cubemono

// The JSON Schema subset of json_schema.h, case by case against hand-written documents, and every
// kind's schema against the committed certificates and the validator's own keyword list.
#include <catch2/catch.hpp>

#include <filesystem>

#include "cubemono/certify/check_certificate.h"
#include "test_support.h"

using namespace cubemono;
using Json = nlohmann::ordered_json;

namespace {

std::string violation(const Json& value, const Json& schema) {
  try {
    validate_json(value, schema, [](const std::string&, const std::string& v) { return v == "ok" ? "" : "the word ok"; });
  } catch (const SchemaViolation& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("json schema: types, bounds, lengths, required and extra fields, formats, references", "[certificate]") {
  const Json integer = {{"type", "integer"}, {"minimum", -3}, {"maximum", 10}};
  CHECK(violation(4, integer).empty());
  CHECK(violation(-3, integer).empty());
  CHECK(violation(11, integer) == "/: expected an integer in -3..10, found 11");
  CHECK(violation(-4, integer) == "/: expected an integer in -3..10, found -4");
  CHECK(violation(2.5, integer) == "/: expected an integer, found 2.5");
  CHECK(violation("4", integer) == "/: expected an integer, found \"4\"");
  // Unsigned values beyond 2^63 are compared as unsigned, never wrapped to negative numbers; and
  // 2^64 + 1, which nlohmann reads as a double, is not an integer at all.
  CHECK(!violation(Json::parse("18446744073709551615"), integer).empty());
  CHECK(violation(Json::parse("18446744073709551617"), integer).find("expected an integer, found") != std::string::npos);
  const Json negative_max = {{"type", "integer"}, {"maximum", -1}};
  CHECK(!violation(Json::parse("9223372036854775808"), negative_max).empty());

  const Json array = {{"type", "array"}, {"minItems", 1}, {"maxItems", 2}, {"items", integer}};
  CHECK(violation(Json::array({1, 2}), array).empty());
  CHECK(violation(Json::array(), array) == "/: expected at least 1 entries, found 0");
  CHECK(violation(Json::array({1, 2, 3}), array) == "/: expected at most 2 entries, found 3");
  CHECK(violation(Json::array({1, 20}), array) == "/1: expected an integer in -3..10, found 20");

  const Json object = {{"type", "object"},
                       {"required", {"a", "b/c"}},
                       {"properties", {{"a", integer}, {"b/c", {{"type", "string"}, {"format", "word"}, {"maxLength", 3}}}}},
                       {"additionalProperties", false}};
  CHECK(violation({{"a", 1}, {"b/c", "ok"}}, object).empty());
  CHECK(violation({{"a", 1}}, object) == "/: expected the field \"b/c\"");
  CHECK(violation({{"a", 1}, {"b/c", "no"}}, object) == "/b~1c: expected the word ok, found \"no\"");
  CHECK(violation({{"a", 1}, {"b/c", "okay"}}, object) == "/b~1c: expected a string of at most 3 characters, found 4");
  CHECK(violation({{"a", 1}, {"b/c", "ok"}, {"z", 0}}, object) == "/z: expected no field of this name here");

  const Json with_defs = {{"$defs", {{"n", integer}}}, {"type", "array"}, {"items", {{"$ref", "#/$defs/n"}}}};
  CHECK(violation(Json::array({0, 12}), with_defs) == "/1: expected an integer in -3..10, found 12");
  CHECK(violation("x", {{"enum", {"a", "b"}}}) == "/: expected one of [\"a\",\"b\"], found \"x\"");
  CHECK(violation(nullptr, {{"type", {"number", "null"}}}).empty());
  // A schema with a keyword the validator does not know is a programming error, not a pass.
  CHECK_THROWS_AS(violation(1, {{"type", "integer"}, {"exclusiveMaximum", 3}}), std::logic_error);
  CHECK_THROWS_AS(violation(1, {{"$ref", "#/$defs/missing"}}), std::logic_error);
}

TEST_CASE("every committed certificate is well-formed, and every kind has a schema", "[certificate]") {
  namespace fs = std::filesystem;
  std::size_t n = 0;
  for (const std::string dir : {"/proofs", "/proofs/lowest_landau_level"})
    for (const auto& e : fs::directory_iterator(std::string(CUBEMONO_SOURCE_DIR) + dir)) {
      if (e.path().extension() != ".json") continue;
      INFO(e.path());
      CHECK_NOTHROW(validate_certificate(Json::parse(test::read_file(e.path().string()))));
      ++n;
    }
  CHECK(n == 10 + 31);
  CHECK(certificate_kinds() == std::vector<std::string>{"branching", "character_table", "cube_groups", "lattice",
                                                        "lowest_landau_level", "periodicity", "polyhedral", "representations"});
  for (const std::string& kind : certificate_kinds()) CHECK(certificate_schema(kind).at("title") == "cubemono certificate: " + kind);
  CHECK_THROWS_AS(certificate_schema("nonsense"), std::invalid_argument);
  // The checked value and what was expected, at the right place.
  Json c = Json::parse(test::read_file(std::string(CUBEMONO_SOURCE_DIR) + "/proofs/representations_O.json"));
  c["data"]["irreps"][2]["matrices"][5][1].erase(0);
  try {
    validate_certificate(c);
    FAIL("a ragged matrix was accepted");
  } catch (const MalformedCertificate& e) {
    CHECK(e.pointer() == "/data/irreps/2/matrices/5/1");
    CHECK(e.expected() == "a row of 2 entries");
  }
}

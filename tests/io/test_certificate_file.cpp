// The certificate file read in parts (io/certificate_file.h) against the same file parsed whole
// by nlohmann-json: the same verdict and the same checks, and the reader's own refusals.
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "cubemono/certify/check_certificate.h"
#include "cubemono/core/json_input.h"
#include "cubemono/io/certificate_file.h"
#include "test_support.h"

using namespace cubemono;

namespace {

std::string scratch(const std::string& name, const std::string& content) { return test::scratch_file("cubemono_certificate_file", name, content); }

std::vector<std::string> summary(const CheckList& v) {
  std::vector<std::string> out;
  for (const auto& c : v.checks()) out.push_back(std::string(verdict_name(c.verdict)) + " " + c.name + " | " + c.detail);
  return out;
}

std::string committed(const std::string& name) { return std::string(CUBEMONO_SOURCE_DIR) + "/proofs/" + name; }

}  // namespace

TEST_CASE("a certificate read in parts is checked exactly as the whole document is", "[certificate_file]") {
  // Every committed exact certificate, and each with its streamed array's last entry changed (a
  // refuted row, a lattice whose phase is off): the two paths give the same checks, in order.
  for (const std::string name : {"cube_groups.json", "character_table_O.json", "character_table_2O.json", "representations_O.json",
                                 "representations_2O.json", "branching.json", "periodicity.json", "lattice.json"}) {
    INFO(name);
    const std::string text = test::read_file(committed(name));
    const CheckList whole = check_certificate(parse_json_unique_keys<CertificateJson>(text));
    const CheckList parts = check_certificate(*read_certificate(committed(name)));
    CHECK(whole.verdict() == Verdict::Holds);
    CHECK(summary(parts) == summary(whole));
  }
  auto c = parse_json_unique_keys<CertificateJson>(test::read_file(committed("branching.json")));
  c["data"]["rows"].back()["decomposition"] = {{"A1", 1}};
  auto l = parse_json_unique_keys<CertificateJson>(test::read_file(committed("lattice.json")));
  l["data"]["lattices"].back()["fields"][0]["theta"][0] = 1;
  for (const CertificateJson& tampered : {c, l}) {
    const CheckList whole = check_certificate(tampered);
    const CheckList parts = check_certificate(*read_certificate(scratch("t.json", tampered.dump())));
    CHECK(whole.verdict() == Verdict::Fails);
    CHECK(summary(parts) == summary(whole));
  }
}

TEST_CASE("a certificate file is refused with its place named: malformed entries, repeats, depth, lengths", "[certificate_file]") {
  auto c = parse_json_unique_keys<CertificateJson>(test::read_file(committed("branching.json")));
  auto refused = [](const CertificateJson& j, const std::string& text, const std::string& message) {
    const std::string path = scratch("c.json", text.empty() ? j.dump() : text);
    INFO(message);
    CHECK_THROWS_WITH(read_certificate(path), Catch::Contains(message));
    // The whole document says malformed too, except where only the reader's own limits speak.
    if (text.empty()) CHECK(check_certificate(j).checks().back().name == "the certificate is well-formed");
  };
  auto bad_row = c;
  bad_row["data"]["rows"][7]["M"] = -1;
  refused(bad_row, "", "malformed at /data/rows/7/M");
  auto unknown = c;
  unknown["data"]["rows"][3]["decomposition"]["Q9"] = 1;
  refused(unknown, "", "malformed at /data/rows/3/decomposition/Q9");
  auto too_many = c;
  too_many["data"]["rows"] = CertificateJson::array();
  refused(too_many, "", "malformed at /data/rows: expected at least 1 entries, found 0");
  auto misplaced = parse_json_unique_keys<CertificateJson>(test::read_file(committed("periodicity.json")));
  misplaced["data"]["rows"] = c["data"]["rows"];
  refused(misplaced, "", "malformed at /data/rows: expected no field of this name here");
  // Repeats inside a streamed entry, nesting, and arrays longer than any certificate's.
  std::string text = c.dump();
  refused(c, std::string(text).replace(text.find("\"M\":5,"), 6, "\"M\":5,\"M\":5,"), "the key \"M\" appears twice");
  refused(c, "{\"kind\":\"branching\",\"data\":" + std::string(40, '[') + std::string(40, ']') + "}", "nested at most 32 deep");
  std::string long_array = "{\"kind\":\"cube_groups\",\"data\":{\"elements_2O\":[";
  for (int i = 0; i < 5000; ++i) long_array += (i ? ",\"1 0 0 0\"" : "\"1 0 0 0\"");
  refused(c, long_array + "]}}", "an array of at most 4096 values");
  refused(c, text.substr(0, text.size() - 1), "not valid JSON");
  refused(c, "[1, 2]", "malformed at /: expected an object");
}

TEST_CASE("a certificate file that changes between its readings is never checked unvalidated", "[certificate_file]") {
  // Validated on open; then the last row is replaced (same length) before the checking reading.
  std::string text = test::read_file(committed("branching.json"));
  const std::string path = scratch("changing.json", text);
  const auto file = read_certificate(path);
  const std::size_t at = text.rfind("\"M\": 100");
  REQUIRE(at != std::string::npos);
  text.replace(at, 8, "\"M\": -99");
  std::ofstream(path, std::ios::binary) << text;  // the same inode, truncated and rewritten
  const CheckList v = check_certificate(*file);
  CHECK(v.verdict() == Verdict::Fails);
  CHECK(v.checks().back().name == "the certificate is well-formed");
  CHECK_THAT(v.checks().back().detail, Catch::Contains("/data/rows/100/M"));
}

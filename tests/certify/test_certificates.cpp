#include <filesystem>
#include <fstream>

#include "cubemono/certify/certificates.h"
#include "test_support.h"

using namespace cubemono;

namespace {

const std::string kProofs = std::string(CUBEMONO_SOURCE_DIR) + "/proofs/";

CertificateJson load(const std::string& name) { return CertificateJson::parse(test::read_file(kProofs + name)); }

}  // namespace

TEST_CASE("every certificate in proofs/ re-checks through the independent path", "[certificate]") {
  std::size_t n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kProofs)) {
    if (entry.path().extension() != ".json") continue;
    ++n;
    CheckList v = check_certificate(CertificateJson::parse(test::read_file(entry.path().string())));
    INFO(entry.path().filename().string());
    for (const Check& c : v.checks()) INFO(c.name << " " << c.detail);
    CHECK(v.verdict() == Verdict::Holds);
    CHECK(v.size() >= 3);
  }
  CHECK(n == 8);
}

TEST_CASE("the committed proofs/ are byte-identical to a fresh generation", "[certificate]") {
  for (const auto& [name, c] : make_certificates()) {
    INFO(name);
    CHECK(test::read_file(kProofs + name) == serialize_certificate(c));
  }
}

TEST_CASE("the compact lattice serialization is valid JSON that round-trips", "[certificate]") {
  for (const auto& [name, c] : make_certificates()) {
    INFO(name);
    CHECK(CertificateJson::parse(serialize_certificate(c)) == c);
  }
}

TEST_CASE("a tampered certificate is refuted", "[certificate]") {
  SECTION("group: a wrong element") {
    CertificateJson c = load("cube_groups.json");
    c["data"]["elements_2O"][7] = "1/2 1/2 1/2 -1/2";
    if (c["data"]["elements_2O"][7] == load("cube_groups.json")["data"]["elements_2O"][7])
      c["data"]["elements_2O"][7] = "0 1 0 0";
    CHECK(check_certificate(c).verdict() == Verdict::Fails);
  }
  SECTION("character table: one sign flipped") {
    CertificateJson c = load("character_table_2O.json");
    c["data"]["irreps"][5]["characters"][4] = "-sqrt2";
    CHECK(check_certificate(c).verdict() == Verdict::Fails);
  }
  SECTION("representations: one matrix entry changed") {
    CertificateJson c = load("representations_2O.json");
    c["data"]["irreps"][7]["matrices"][9][0][0] = "7";
    CHECK(check_certificate(c).verdict() == Verdict::Fails);
  }
  SECTION("branching: one multiplicity changed") {
    CertificateJson c = load("branching.json");
    c["data"]["rows"][9]["decomposition"]["H"] = 3;
    CHECK(check_certificate(c).verdict() == Verdict::Fails);
  }
  SECTION("periodicity: a class angle changed") {
    CertificateJson c = load("periodicity.json");
    c["data"]["tables"][1]["classes"][4]["w"] = "1/3";
    CHECK(check_certificate(c).verdict() == Verdict::Fails);
  }
  SECTION("lattice: one link phase changed") {
    CertificateJson c = load("lattice.json");
    auto& theta = c["data"]["lattices"][3]["fields"][2]["theta"];
    theta[10] = theta[10].get<long long>() + 1;
    CHECK(check_certificate(c).verdict() == Verdict::Fails);
  }
  SECTION("lattice: C4 with the other sign") {
    CertificateJson c = load("lattice.json");
    auto& field = c["data"]["lattices"][2]["fields"][1];
    long long D = field["D"].get<long long>();
    for (auto& p : field["C4"]["phase"]) p = (p.get<long long>() + D) % (2 * D);
    CheckList v = check_certificate(c);
    CHECK(v.verdict() == Verdict::Fails);  // relations still hold, the continuum rule does not
  }
  SECTION("malformed: data missing") {
    CertificateJson c = load("branching.json");
    c.erase("data");
    CheckList v = check_certificate(c);
    CHECK(v.verdict() == Verdict::Fails);
    CHECK(v.checks().back().name.find("malformed") != std::string::npos);
  }
}

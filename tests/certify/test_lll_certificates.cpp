#include <filesystem>

#include "cubemono/certify/lll_certificates.h"
#include "cubemono/certify/lll_recheck.h"
#include "test_support.h"

using namespace cubemono;

namespace {

const std::string kLevels = std::string(CUBEMONO_SOURCE_DIR) + "/proofs/lowest_landau_level/";

CertificateJson load(long M) {
  char name[32];
  std::snprintf(name, sizeof name, "M_%02ld.json", M);
  return CertificateJson::parse(test::read_file(kLevels + name));
}

Verdict recheck(const CertificateJson& c) { return recheck_lll_certificate(c).verdict(); }

}  // namespace

TEST_CASE("every committed lowest-Landau-level certificate re-checks through the full-matrix path", "[lll_certificates]") {
  std::size_t n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kLevels)) {
    if (entry.path().extension() != ".json") continue;
    ++n;
    const CheckList v = recheck_lll_certificate(CertificateJson::parse(test::read_file(entry.path().string())));
    INFO(entry.path().filename().string());
    for (const Check& c : v.checks()) INFO(c.name << " " << c.detail);
    CHECK(v.verdict() == Verdict::Holds);
    CHECK(v.size() >= 9);
  }
  CHECK(n == static_cast<std::size_t>(kLllCertificateMmax + 1));
}

TEST_CASE("a fresh generation agrees with the committed certificates (labels exactly, energies to 1e-9)", "[lll_certificates]") {
  // A regression guard beside the real check above: the numbers can differ in the last bits between
  // machines (vectorized sums), so energies are compared with a tolerance, far below any gap.
  for (const auto& [name, fresh] : make_lll_certificates(8)) {
    INFO(name);
    const CertificateJson stored = CertificateJson::parse(test::read_file(kLevels + name));
    CHECK(fresh["data"]["Nd"] == stored["data"]["Nd"]);
    CHECK(fresh["data"]["content"] == stored["data"]["content"]);
    REQUIRE(fresh["data"]["manifolds"].size() == stored["data"]["manifolds"].size());
    for (std::size_t k = 0; k < stored["data"]["manifolds"].size(); ++k) {
      const auto& a = fresh["data"]["manifolds"][k];
      const auto& b = stored["data"]["manifolds"][k];
      CHECK(a["label"] == b["label"]);
      CHECK(a["degeneracy"] == b["degeneracy"]);
      CHECK(std::abs(a["energy"].get<double>() - b["energy"].get<double>()) < 1e-9 * (1 + std::abs(b["energy"].get<double>())));
    }
  }
}

TEST_CASE("a tampered lowest-Landau-level certificate is refuted", "[lll_certificates]") {
  SECTION("a label renamed") {
    CertificateJson c = load(4);
    for (auto& m : c["data"]["manifolds"])
      if (m["label"] == "T2") m["label"] = "T1";
    CHECK(recheck(c) == Verdict::Fails);
  }
  SECTION("an energy moved by 1e-3") {
    CertificateJson c = load(6);
    c["data"]["manifolds"][1]["energy"] = c["data"]["manifolds"][1]["energy"].get<double>() + 1e-3;
    CHECK(recheck(c) == Verdict::Fails);
  }
  SECTION("another N_d") {
    CertificateJson c = load(12);
    c["data"]["Nd"] = c["data"]["Nd"].get<int>() + 1;
    CHECK(recheck(c) == Verdict::Fails);
  }
  SECTION("an N_d too small to hold the level (found by the mutation test: once a pass)") {
    for (int M : {7, 8, 9, 10}) {
      CertificateJson c = load(M);
      c["data"]["Nd"] = 2;
      CHECK(recheck(c) == Verdict::Fails);
    }
  }
  SECTION("the expected content changed along with the stored one") {
    CertificateJson c = load(9);
    c["data"]["expected"] = {{"G1", 1}, {"G2", 1}, {"H", 1}};
    c["data"]["content"] = c["data"]["expected"];
    CHECK(recheck(c) == Verdict::Fails);
  }
  SECTION("a multiplicity of a manifold") {
    CertificateJson c = load(8);
    c["data"]["manifolds"][0]["multiplicities"] = {{"A1", 2}};
    CHECK(recheck(c) == Verdict::Fails);
  }
  SECTION("malformed, or beyond the work budget") {
    CertificateJson c = load(3);
    c["data"].erase("manifolds");
    CheckList v = recheck_lll_certificate(c);
    CHECK(v.verdict() == Verdict::Fails);
    CHECK(v.checks().back().name == "the certificate is well-formed");
    CHECK(v.checks().back().detail == "/data: expected the field \"manifolds\"");
    CertificateJson big = load(3);
    big["data"]["Nd"] = 1000;
    CHECK(recheck(big) == Verdict::Fails);
    CertificateJson negative = load(3);
    negative["data"]["M"] = -1;
    CHECK(recheck(negative) == Verdict::Fails);
  }
}

TEST_CASE("at an N_d solved by Lanczos (not densely), N_d = 14, the certificate and its re-check agree too", "[lll_certificates]") {
  LllOptions at14;
  at14.nd = 14;  // 1016 sites: the largest sectors and the full matrix go through Lanczos and Sylvester
  for (long M : {4L, 7L}) {
    const LllVerification l = verify_lowest_landau_level(M, at14);
    REQUIRE(l.verdict == Verdict::Holds);
    CHECK(l.sylvester_backward_error > 0);
    CHECK(l.sylvester_backward_error < l.sylvester_clearance);
    const CheckList v = recheck_lll_certificate(lll_certificate(l));
    for (const Check& c : v.checks()) INFO(c.name << " " << c.detail);
    CHECK(v.verdict() == Verdict::Holds);
  }
  LllVerification undecided = verify_lowest_landau_level(30, LllOptions{3});
  CHECK_THROWS_AS(lll_certificate(undecided), std::invalid_argument);
}

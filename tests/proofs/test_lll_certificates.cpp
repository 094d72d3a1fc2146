// The lowest-Landau-level certificates (format 2) against their independent re-prover
// (check_certificate -> certify/check_lowest_landau_level.cpp): every committed one re-proves, a
// fresh generation agrees with them, and every kind of edit is refused.
#include <filesystem>

#include "cubemono/proofs/lll_certificates.h"
#include "test_support.h"

using namespace cubemono;

namespace {

const std::string kLevels = std::string(CUBEMONO_SOURCE_DIR) + "/proofs/lowest_landau_level/";

CertificateJson load(long M) {
  char name[32];
  std::snprintf(name, sizeof name, "M_%02ld.json", M);
  return CertificateJson::parse(test::read_file(kLevels + name));
}

Verdict recheck(const CertificateJson& c) { return check_certificate(c).verdict(); }

// A decimal string plus x (for edits).
std::string moved(const CertificateJson& text, double x) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.12g", std::stod(text.get<std::string>()) + x);
  return buffer;
}

}  // namespace

TEST_CASE("every committed lowest-Landau-level certificate is re-proved by the independent checker", "[lll_certificates]") {
  std::size_t n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kLevels)) {
    if (entry.path().extension() != ".json") continue;
    ++n;
    const CheckList v = check_certificate(CertificateJson::parse(test::read_file(entry.path().string())));
    INFO(entry.path().filename().string() << ": " << test::failing_checks(v));
    CHECK(v.verdict() == Verdict::Holds);
    CHECK(v.size() >= 9);
  }
  CHECK(n == static_cast<std::size_t>(kLllCertificateMmax + 1));
}

TEST_CASE("a fresh generation agrees with the committed certificates (exact fields exactly, intervals overlapping)",
          "[lll_certificates]") {
  // A regression guard beside the real check above: the intervals come from another machine's
  // vectors, so they are compared by overlap, the rest exactly.
  for (const auto& [name, fresh] : make_lll_certificates(6)) {
    INFO(name);
    const CertificateJson stored = CertificateJson::parse(test::read_file(kLevels + name));
    CHECK(fresh["data"]["Nd"] == stored["data"]["Nd"]);
    CHECK(fresh["data"]["decomposition"] == stored["data"]["decomposition"]);
    CHECK(fresh["data"]["below_shift"] == stored["data"]["below_shift"]);
    REQUIRE(fresh["data"]["manifolds"].size() == stored["data"]["manifolds"].size());
    for (std::size_t k = 0; k < stored["data"]["manifolds"].size(); ++k) {
      const auto& a = fresh["data"]["manifolds"][k];
      const auto& b = stored["data"]["manifolds"][k];
      CHECK(a["label"] == b["label"]);
      CHECK(a["decomposition"] == b["decomposition"]);
      CHECK(std::stod(a["energy"]["lower"].get<std::string>()) <= std::stod(b["energy"]["upper"].get<std::string>()));
      CHECK(std::stod(b["energy"]["lower"].get<std::string>()) <= std::stod(a["energy"]["upper"].get<std::string>()));
    }
    CHECK(check_certificate(fresh).verdict() == Verdict::Holds);
  }
}

TEST_CASE("a tampered lowest-Landau-level certificate is refused", "[lll_certificates]") {
  SECTION("a wrong label planted self-consistently (label, decomposition of a manifold)") {
    // M = 4: the level is E + T2 in some order; swapping T2 for T1 keeps dimensions and the sums
    // of the file consistent, but the proof finds T2.
    CertificateJson c = load(4);
    bool planted = false;
    for (auto& m : c["data"]["manifolds"])
      if (m["label"] == "T2") {
        m["label"] = "T1";
        m["decomposition"] = {{"T1", 1}};
        planted = true;
      }
    REQUIRE(planted);
    CHECK(recheck(c) == Verdict::Fails);
  }
  SECTION("an energy interval moved, narrowed or widened") {
    const CertificateJson c = load(6);
    CertificateJson up = c, narrow = c, wide = c;
    up["data"]["manifolds"][1]["energy"]["lower"] = moved(c["data"]["manifolds"][1]["energy"]["lower"], 1e-6);
    up["data"]["manifolds"][1]["energy"]["upper"] = moved(c["data"]["manifolds"][1]["energy"]["upper"], 1e-6);
    CHECK(recheck(up) == Verdict::Fails);
    narrow["data"]["manifolds"][0]["energy"]["upper"] = narrow["data"]["manifolds"][0]["energy"]["lower"];
    CHECK(recheck(narrow) == Verdict::Fails);
    wide["data"]["manifolds"][0]["energy"]["upper"] = moved(c["data"]["manifolds"][0]["energy"]["upper"], 0.1);
    CHECK(recheck(wide) == Verdict::Fails);
  }
  SECTION("the count, the shift") {
    CertificateJson count = load(5), low = load(5), inside = load(5);
    count["data"]["below_shift"] = 999;
    CHECK(recheck(count) == Verdict::Fails);
    low["data"]["shift"] = "-5";
    CHECK(recheck(low) == Verdict::Fails);
    inside["data"]["shift"] = inside["data"]["manifolds"][0]["energy"]["upper"];
    CHECK(recheck(inside) == Verdict::Fails);
  }
  SECTION("a label radius raised to 0.49, or below the proof's") {
    CertificateJson high = load(7), low = load(7);
    high["data"]["manifolds"][0]["label_radius"] = "0.49";
    CHECK(recheck(high) == Verdict::Fails);
    low["data"]["manifolds"][0]["label_radius"] = "1e-30";
    CHECK(recheck(low) == Verdict::Fails);
  }
  SECTION("the level's gap, width or mean") {
    CertificateJson gap = load(8), width = load(8), mean = load(8);
    gap["data"]["level"]["gap_lower"] = moved(gap["data"]["level"]["gap_lower"], 0.01);
    CHECK(recheck(gap) == Verdict::Fails);
    width["data"]["level"]["width_upper"] = "1e-9";
    CHECK(recheck(width) == Verdict::Fails);
    mean["data"]["level"]["mean"]["upper"] = moved(mean["data"]["level"]["mean"]["upper"], 1.0);
    CHECK(recheck(mean) == Verdict::Fails);
  }
  SECTION("another N_d, or one below the rule") {
    CertificateJson other = load(12), below = load(12);
    other["data"]["Nd"] = other["data"]["Nd"].get<int>() + 1;
    CHECK(recheck(other) == Verdict::Fails);
    below["data"]["Nd"] = 5;
    const CheckList v = check_certificate(below);
    CHECK(v.verdict() == Verdict::Fails);
  }
  SECTION("the expected content changed along with the stored one") {
    CertificateJson c = load(9);
    c["data"]["expected_decomposition"] = {{"G1", 1}, {"G2", 1}, {"H", 1}};
    c["data"]["decomposition"] = c["data"]["expected_decomposition"];
    CHECK(recheck(c) == Verdict::Fails);
  }
  SECTION("malformed, or beyond the work budget") {
    CertificateJson c = load(3);
    c["data"].erase("manifolds");
    CheckList v = check_certificate(c);
    CHECK(v.verdict() == Verdict::Fails);
    CHECK(v.checks().back().name == "the certificate is well-formed");
    CertificateJson big = load(3), negative = load(3), two = load(3), text = load(3);
    big["data"]["Nd"] = 1000;
    CHECK(recheck(big) == Verdict::Fails);
    negative["data"]["M"] = -1;
    CHECK(recheck(negative) == Verdict::Fails);
    two["data"]["Nd"] = 2;
    CHECK(check_certificate(two).checks().back().name == "the certificate is well-formed");
    text["data"]["shift"] = "one";
    CHECK(check_certificate(text).checks().back().name == "the certificate is well-formed");
  }
}

TEST_CASE("only a proved level has a certificate", "[lll_certificates]") {
  LllOptions at3;
  at3.nd = 3;
  const LllVerification undecided = verify_lowest_landau_level(30, at3);
  CHECK_THROWS_AS(lll_certificate(undecided, 128), std::invalid_argument);
}

#include <filesystem>
#include <functional>
#include <fstream>

#include "cubemono/proofs/certificates.h"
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
    INFO(entry.path().filename().string() << ": " << test::failing_checks(v));
    CHECK(v.verdict() == Verdict::Holds);
    CHECK(v.size() >= 3);
  }
  CHECK(n == 10);
}

TEST_CASE("the committed proofs/ are byte-identical to a fresh generation", "[certificate]") {
  for (const auto& [name, c] : make_certificates()) {
    INFO(name);
    // The commit that made them aside (test::without_provenance): everything else byte for byte.
    CHECK(test::without_provenance(test::read_file(kProofs + name)) == test::without_provenance(serialize_certificate(c)));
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
    CHECK(v.checks().back().name == "the certificate is well-formed");
    CHECK(v.checks().back().detail == "/: expected the field \"data\"");
  }
}

namespace {

// Renames irrep a to b and b to a in a table, and in the rows' decompositions if there are any.
void swap_irrep_names(CertificateJson& table, const std::string& a, const std::string& b) {
  for (auto& irrep : table["irreps"]) {
    if (irrep["name"] == a) irrep["name"] = b;
    else if (irrep["name"] == b) irrep["name"] = a;
  }
}

void swap_in_rows(CertificateJson& rows, const std::string& a, const std::string& b) {
  for (auto& row : rows) {
    CertificateJson& d = row["decomposition"];
    CertificateJson swapped = CertificateJson::object();
    for (auto& [name, n] : d.items()) swapped[name == a ? b : name == b ? a : name] = n;
    d = swapped;
  }
}

std::size_t class_index(const CertificateJson& table, const std::string& name) {
  for (std::size_t c = 0; c < table["classes"].size(); ++c)
    if (table["classes"][c]["name"] == name) return c;
  FAIL("no class " << name);
  return 0;
}

}  // namespace

TEST_CASE("certificates pin down what they name: swapped columns, swapped or renamed irreps are refuted", "[certificate]") {
  SECTION("character table 2O: the 6C4 and 6C2 character columns swapped") {
    CertificateJson c = load("character_table_2O.json");
    auto& t = c["data"];
    const std::size_t a = class_index(t, "6C4"), b = class_index(t, "6C2");
    for (auto& irrep : t["irreps"]) std::swap(irrep["characters"][a], irrep["characters"][b]);
    CHECK(check_certificate(c).verdict() == Verdict::Fails);
  }
  SECTION("character table 2O: the 6C4 and 6C2 classes relabelled (names and sizes, not their elements)") {
    CertificateJson c = load("character_table_2O.json");
    auto& classes = c["data"]["classes"];
    const std::size_t a = class_index(c["data"], "6C4"), b = class_index(c["data"], "6C2");
    std::swap(classes[a]["name"], classes[b]["name"]);
    std::swap(classes[a]["w"], classes[b]["w"]);
    CHECK(check_certificate(c).verdict() == Verdict::Fails);
  }
  SECTION("character table 2O: G1 and G2 renamed into each other") {
    CertificateJson c = load("character_table_2O.json");
    swap_irrep_names(c["data"], "G1", "G2");
    CHECK(check_certificate(c).verdict() == Verdict::Fails);
  }
  SECTION("character table O: T1 and T2 renamed into each other") {
    CertificateJson c = load("character_table_O.json");
    swap_irrep_names(c["data"], "T1", "T2");
    CHECK(check_certificate(c).verdict() == Verdict::Fails);
  }
  SECTION("character table O: A1 and A2 renamed, and a spinorial flag set") {
    CertificateJson c = load("character_table_O.json");
    swap_irrep_names(c["data"], "A1", "A2");
    CHECK(check_certificate(c).verdict() == Verdict::Fails);
    CertificateJson d = load("character_table_O.json");
    d["data"]["irreps"][2]["spinorial"] = true;
    CHECK(check_certificate(d).verdict() == Verdict::Fails);
  }
  SECTION("branching: G1 and G2 swapped throughout (table and rows)") {
    CertificateJson c = load("branching.json");
    swap_irrep_names(c["data"]["tables"][1], "G1", "G2");
    swap_in_rows(c["data"]["rows"], "G1", "G2");
    CHECK(check_certificate(c).verdict() == Verdict::Fails);
  }
  SECTION("periodicity: T1 and T2 swapped in the O table") {
    CertificateJson c = load("periodicity.json");
    swap_irrep_names(c["data"]["tables"][0], "T1", "T2");
    CHECK(check_certificate(c).verdict() == Verdict::Fails);
  }
  SECTION("a representative replaced by another element of the same class still passes (names are bound, not elements)") {
    CertificateJson c = load("character_table_2O.json");
    const std::size_t a = class_index(c["data"], "6C4");
    c["data"]["classes"][a]["representative"] = "1/2*sqrt2 1/2*sqrt2 0 0";  // pi/2 about x, not z
    CHECK(check_certificate(c).verdict() == Verdict::Holds);
  }
  SECTION("a representative of another class is refuted") {
    CertificateJson c = load("character_table_2O.json");
    const std::size_t a = class_index(c["data"], "6C4");
    c["data"]["classes"][a]["representative"] = "0 1 0 0";  // pi about x: 6C2
    CHECK(check_certificate(c).verdict() == Verdict::Fails);
  }
}

TEST_CASE("a character table's sizes and counts are validated before any arithmetic", "[certificate]") {
  // Each edit once crashed the checker (SIGFPE on a class of size 0, a huge order narrowed to
  // int); now each is refused as malformed, naming the field's JSON pointer.
  struct Edit {
    std::function<void(CertificateJson&)> apply;
    std::string names;
  };
  const std::vector<Edit> edits = {
      {[](CertificateJson& c) { c["data"]["classes"][3]["size"] = 0; }, "/data/classes/3/size"},
      {[](CertificateJson& c) { c["data"]["classes"][1]["size"] = -8; }, "/data/classes/1/size"},
      {[](CertificateJson& c) { c["data"]["classes"][1]["size"] = 2.5; }, "/data/classes/1/size"},
      {[](CertificateJson& c) { c["data"]["order"] = 4294967320ULL; }, "/data/order"},
      {[](CertificateJson& c) { c["data"]["classes"] = CertificateJson::array(); }, "/data/classes"},
      {[](CertificateJson& c) { c["data"]["irreps"] = CertificateJson::array(); }, "/data/irreps"},
  };
  for (const Edit& e : edits) {
    CertificateJson c = load("character_table_O.json");
    e.apply(c);
    const CheckList v = check_certificate(c);
    CHECK(v.verdict() == Verdict::Fails);
    bool named = false;
    for (const Check& k : v.checks()) named = named || (k.fails() && k.detail.find(e.names + ":") == 0);
    INFO(e.names);
    CHECK(named);
    CHECK_THROWS_AS(validate_certificate(c), MalformedCertificate);
  }
}

TEST_CASE("the polyhedral certificates refute renamed irreps, swapped columns and altered rows", "[certificate]") {
  // Each edit leaves a well-formed file; the checker's own field arithmetic must find it.
  auto fails = [](const CertificateJson& c) {
    const CheckList v = check_certificate(c);
    INFO(test::failing_checks(v));
    return v.verdict() == Verdict::Fails;
  };
  for (const std::string family : {"T", "I"}) {
    INFO(family);
    const std::string file = "polyhedral_" + family + ".json";
    const CheckList good = check_certificate(load(file));
    INFO(test::failing_checks(good));
    REQUIRE(good.verdict() == Verdict::Holds);
    const std::string a = family == "T" ? "1E" : "T1", b = family == "T" ? "2E" : "T2";
    SECTION("two irreps renamed into each other in the binary table, and in the rows") {
      CertificateJson c = load(file);
      swap_irrep_names(c["data"]["tables"][1], a, b);
      swap_in_rows(c["data"]["rows"], a, b);
      CHECK(fails(c));
    }
    SECTION("the same two renamed in the rotation group's table only") {
      CertificateJson c = load(file);
      swap_irrep_names(c["data"]["tables"][0], a, b);
      CHECK(fails(c));
    }
    SECTION("two spinorial irreps renamed (E1/2 and the next)") {
      CertificateJson c = load(file);
      swap_irrep_names(c["data"]["tables"][1], "E1/2", family == "T" ? "1F3/2" : "E7/2");
      CHECK(fails(c));
    }
    SECTION("two character columns swapped") {
      CertificateJson c = load(file);
      auto& t = c["data"]["tables"][1];
      const std::size_t x = class_index(t, family == "T" ? "4C3" : "12C5"), y = class_index(t, family == "T" ? "4C3^2" : "12C5^2");
      for (auto& irrep : t["irreps"]) std::swap(irrep["characters"][x], irrep["characters"][y]);
      CHECK(fails(c));
    }
    SECTION("two classes relabelled (names and sizes, not their elements)") {
      CertificateJson c = load(file);
      auto& t = c["data"]["tables"][1];
      const std::size_t x = class_index(t, family == "T" ? "4C3" : "12C5"), y = class_index(t, family == "T" ? "4C3^2" : "12C5^2");
      std::swap(t["classes"][x]["name"], t["classes"][y]["name"]);
      CHECK(fails(c));
    }
    SECTION("one decomposition changed, and one row's multiplicity moved to another irrep of the same dimension") {
      CertificateJson c = load(file);
      c["data"]["rows"][6]["decomposition"]["A"] = 7;
      CHECK(fails(c));
      CertificateJson d = load(file);  // 1E and 2E always occur together: move A's count to 1E for T
      swap_in_rows(d["data"]["rows"], family == "T" ? "A" : a, family == "T" ? "1E" : b);
      CHECK(fails(d));
    }
    SECTION("an element replaced by another (no longer distinct), and the period halved") {
      CertificateJson c = load(file);
      c["data"]["elements"][0] = c["data"]["elements"][1];
      CHECK(fails(c));
      CertificateJson d = load(file);
      d["data"]["period"] = d["data"]["period"].get<long>() / 2;
      CHECK(fails(d));
    }
  }
}

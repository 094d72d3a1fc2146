#include "cubemono/core/json.h"
#include "cubemono/io/claims_file.h"

#include <cmath>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <istream>
#include <streambuf>
#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "cubemono/io/bounded_file.h"
#include "cubemono/core/json_input.h"
#include "cubemono/lattice/cube_lattice.h"
#include "cubemono/lattice/hamiltonian.h"
#include "cubemono/io/npy.h"

namespace cubemono {

namespace {


[[noreturn]] void bad_claims(const std::string& where, const std::string& what) { throw std::invalid_argument(where + ": " + what); }

// The claims file read as a stream of JSON events (nlohmann-json's SAX interface) straight into a
// ClaimSet, so that no document tree is built: a document tree takes 10-15 times the text (542 MB
// for a 41 MB file of 700000 claims), the claims themselves 80 bytes each, about the size of their
// shortest text. Run twice: the first pass checks the whole file and counts the claims, and
// stores nothing; the second, with the claims' number known, reserves them once and stores them
// (and reads their vectors). Each event is checked where it stands, so the first bad value ends
// the read with its place named.
class ClaimsReader : public nlohmann::json_sax<Json> {
 public:
  ClaimsReader(const std::string& path, ClaimSet* store, std::size_t sites) : path_(path), store_(store), sites_(sites) {}

  // After the first pass: what the second needs.
  std::size_t count() const { return index_; }
  int nd() const { return nd_; }
  const std::string& surface() const { return surface_; }

  bool null() override { return scalar("null"); }
  bool boolean(bool) override { return scalar("a boolean"); }
  bool number_integer(number_integer_t v) override { return integer(static_cast<long double>(v)); }
  bool number_unsigned(number_unsigned_t v) override { return integer(static_cast<long double>(v)); }
  bool number_float(number_float_t v, const string_t&) override {
    if (depth_ == 3 && key_ == "energy") {
      if (!std::isfinite(v)) bad_claims(where() + ".energy", "not a finite number");
      claim_.energy = v;
      return true;
    }
    if (depth_ == 3 && key_ == "degeneracy") bad_claims(where() + ".degeneracy", "expected an integer");
    if (depth_ == 1 && (key_ == "M" || key_ == "Nd")) bad_claims(path_ + ": " + key_, "expected an integer");
    return scalar("a number");
  }
  bool string(string_t& v) override {
    if (depth_ == 1 && key_ == "hamiltonian") {
      try {
        kind_ = parse_hamiltonian_kind(v);
      } catch (const std::invalid_argument& e) {
        bad_claims(path_ + ": hamiltonian", e.what());
      }
      return true;
    }
    if (depth_ == 3 && key_ == "label") {
      claim_.label = v;
      return true;
    }
    if (depth_ == 1 && key_ == "surface") {
      static const std::set<std::string> meshed = {"cube", "tetrahedron", "octahedron", "icosahedron"};
      if (meshed.count(v) == 0) bad_claims(path_ + ": surface", "'" + v + "' is not one of cube, tetrahedron, octahedron, icosahedron");
      surface_ = v;
      return true;
    }
    if (depth_ == 3 && key_ == "vectors") {
      if (store_ != nullptr) {
        const std::filesystem::path file = std::filesystem::path(path_).parent_path() / v;
        try {
          claim_.vectors = read_npy_complex(file.string());
        } catch (const std::invalid_argument& err) {
          bad_claims(where() + ".vectors", err.what());
        }
      }
      return true;
    }
    return scalar("a string");
  }
  bool binary(binary_t&) override { return scalar("binary data"); }

  bool start_object(std::size_t) override {
    if (depth_ == 0) {
      depth_ = 1;
    } else if (depth_ == 2) {
      depth_ = 3;
      claim_ = Claim{};
    } else {
      wrong("an object");
    }
    keys_[depth_ == 1 ? 0 : 1].clear();
    key_.clear();
    return true;
  }
  bool key(string_t& k) override {
    std::set<std::string>& seen = keys_[depth_ == 1 ? 0 : 1];
    if (!seen.insert(k).second) bad_claims(path_, "not usable JSON: " + std::string(DuplicateJsonKey(k).what()));
    static const std::set<std::string> top = {"surface", "M", "Nd", "hamiltonian", "manifolds"};
    static const std::set<std::string> entry = {"energy", "degeneracy", "label", "vectors"};
    if (depth_ == 1 && top.count(k) == 0) bad_claims(path_, "unknown key '" + k + "'");
    if (depth_ == 3 && entry.count(k) == 0) bad_claims(where(), "unknown key '" + k + "'");
    key_ = k;
    return true;
  }
  bool end_object() override {
    if (depth_ == 3) {
      for (const char* k : {"energy", "degeneracy", "label"})
        if (keys_[1].count(k) == 0) bad_claims(where(), std::string("the key '") + k + "' is missing");
      if (store_ != nullptr) store_->claims.push_back(std::move(claim_));
      ++index_;
      depth_ = 2;
      key_.clear();
      return true;
    }
    for (const char* k : {"M", "Nd", "hamiltonian", "manifolds"})
      if (keys_[0].count(k) == 0) bad_claims(path_, std::string("the key '") + k + "' is missing");
    if (index_ == 0) bad_claims(path_ + ": manifolds", "expected a non-empty array");
    if (store_ != nullptr) {
      store_->surface = surface_;
      store_->M = M_;
      store_->nd = nd_;
      store_->kind = kind_;
    }
    depth_ = 0;
    return true;
  }
  bool start_array(std::size_t) override {
    if (depth_ == 1 && key_ == "manifolds") {
      depth_ = 2;
      return true;
    }
    return wrong("an array");
  }
  bool end_array() override {
    depth_ = 1;
    key_.clear();
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) override {
    // Syntax errors, and out_of_range for a number beyond a double (found by tests/fuzz/fuzz_readers).
    bad_claims(path_, std::string("not valid JSON: ") + e.what());
  }

 private:
  std::string where() const { return path_ + ": manifolds[" + std::to_string(index_) + "]"; }

  // A value where the schema has another kind of value (or none).
  bool wrong(const std::string& found) {
    if (depth_ == 0) bad_claims(path_, "expected a JSON object");
    if (depth_ == 1 && key_ == "manifolds") bad_claims(path_ + ": manifolds", "expected a non-empty array");
    if (depth_ == 1 && key_ == "hamiltonian") bad_claims(path_ + ": hamiltonian", "expected a string");
    if (depth_ == 1 && key_ == "surface") bad_claims(path_ + ": surface", "expected a string");
    if (depth_ == 1) bad_claims(path_ + ": " + key_, "expected an integer, got " + found);
    if (depth_ == 2) bad_claims(where(), "expected an object");
    if (key_ == "energy") bad_claims(where() + ".energy", "expected a number");
    if (key_ == "degeneracy") bad_claims(where() + ".degeneracy", "expected an integer");
    if (key_ == "label") bad_claims(where() + ".label", "expected a string");
    bad_claims(where() + ".vectors", "expected the path of a .npy file");
  }
  bool scalar(const std::string& found) { return wrong(found); }

  // An integer value: M, Nd or a degeneracy (integers only: 4.0, "4" or 2^40 are refused rather
  // than narrowed).
  bool integer(long double v) {
    auto in = [&](const std::string& at, long double lo, long double hi) {
      if (v < lo || v > hi)
        bad_claims(at, std::to_string(static_cast<long long>(std::min<long double>(v, 4.6e18L))) + " is outside " +
                    std::to_string(static_cast<long long>(lo)) + ".." + std::to_string(static_cast<long long>(hi)));
      return static_cast<long>(v);
    };
    if (depth_ == 1 && key_ == "M") M_ = in(path_ + ": M", 0, 10000);
    else if (depth_ == 1 && key_ == "Nd") nd_ = static_cast<int>(in(path_ + ": Nd", 2, kMaxNd));
    else if (depth_ == 3 && key_ == "degeneracy")
      claim_.degeneracy = static_cast<std::size_t>(in(where() + ".degeneracy", 1, sites_ > 0 ? static_cast<long double>(sites_) : 4.6e18L));
    else if (depth_ == 3 && key_ == "energy") claim_.energy = static_cast<double>(v);
    else return wrong("an integer");
    return true;
  }

  std::string path_;
  ClaimSet* store_;
  std::size_t sites_;  // 0 in the first pass, which may meet the degeneracies before N_d
  int depth_ = 0;      // 0 outside, 1 the top object, 2 the manifolds array, 3 one manifold
  std::string key_;    // the key whose value comes next
  std::set<std::string> keys_[2];  // the keys seen in the top object and in the current manifold
  long M_ = 0;
  int nd_ = 0;
  HamiltonianKind kind_ = HamiltonianKind::Continuum;
  std::string surface_ = "cube";
  Claim claim_;
  std::size_t index_ = 0;
};

void read_pass(const std::string& path, ClaimsReader& reader) {
  // nlohmann reads the stream's buffer directly (sbumpc), so its errors reach the caller.
  BoundedFileBuffer buffer(path, kMaxTextInputBytes, "claims file");
  std::istream in(&buffer);
  Json::sax_parse(in, &reader);
}

}  // namespace

ClaimSet read_claims(const std::string& path) {
  ClaimsReader first(path, nullptr, 0);  // its BoundedFileBuffer checks the file and its size
  read_pass(path, first);
  // More manifolds than the lattice has states cannot all be right; answered before any is stored.
  const std::size_t sites = claim_site_count(first.surface(), first.nd());
  if (first.count() > sites)
    bad_claims(path + ": manifolds", std::to_string(first.count()) + " claimed, more than the " + std::to_string(sites) +
                                  " states of the N_d = " + std::to_string(first.nd()) +
                                  (first.surface() == "cube" ? std::string(" lattice") : " " + first.surface() + " mesh"));
  ClaimSet c;
  c.claims.reserve(first.count());
  ClaimsReader second(path, &c, sites);
  read_pass(path, second);
  // The labels and the vectors' shapes: the same checks as for claims built in code.
  try {
    check_claims(c);
  } catch (const std::invalid_argument& err) {
    bad_claims(path, err.what());
  }
  return c;
}

}  // namespace cubemono

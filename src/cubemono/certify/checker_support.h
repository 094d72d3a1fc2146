#pragma once
/// \file checker_support.h
/// Internal to the certificate checker: stored-data parsers and the checks that several kinds
/// share. The checker reads only the stored data and recomputes every claim with exact
/// arithmetic; this header, like every checker file, includes nothing above the exact layer, and
/// the build enforces it (the checker target links only cubemono::exact and the JSON reader).
#include <array>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cubemono/core/json.h"
#include "cubemono/certify/check_certificate.h"
#include "cubemono/exact/cyclotomic8.h"
#include "cubemono/exact/matrix.h"
#include "cubemono/exact/quaternion.h"

namespace cubemono::checker {

using Q = Quaternion<QSqrt2>;
using Report = CheckList;

std::vector<std::string> split_words(const std::string& s);
Q parse_quaternion(const std::string& s);
Matrix<Rational> parse_rotation(const std::string& s);
/// The rotation of a unit quaternion computed by its action v -> q v q^* on the basis vectors,
/// not by the closed-form matrix the generator uses.
Matrix<Rational> rotation_by_action(const Q& q);

// Index of each stored element, keyed by its exact text, and the product table recomputed.
template <class T, class Key>
std::vector<std::vector<int>> product_table(const std::vector<T>& elements, Key key, Report& rep) {
  std::map<std::string, int> index;
  for (std::size_t i = 0; i < elements.size(); ++i) index[key(elements[i])] = static_cast<int>(i);
  rep.add(index.size() == elements.size(), "the " + std::to_string(elements.size()) + " stored elements are distinct");
  std::vector<std::vector<int>> table(elements.size(), std::vector<int>(elements.size(), -1));
  bool closed = true;
  for (std::size_t a = 0; a < elements.size(); ++a)
    for (std::size_t b = 0; b < elements.size(); ++b) {
      auto it = index.find(key(elements[a] * elements[b]));
      if (it == index.end()) closed = false;
      else table[a][b] = it->second;
    }
  rep.add(closed, "the stored elements are closed under the product");
  return table;
}

struct StoredTable {
  std::string group;
  long order = 0;
  std::vector<std::string> class_names;
  std::vector<long> class_sizes;
  std::vector<QSqrt2> w;  // scalar part of a lift of each class representative
  std::vector<Q> representatives;  // a stored SU(2) lift of each class representative
  std::vector<std::string> irrep_names;
  std::vector<bool> spinorial;
  std::vector<std::vector<QSqrt2>> irr;
};

StoredTable parse_table(const Json& j);
/// (1/|G|) sum_C |C| f(C) g(C); the stored values are real, so no conjugation is needed.
QSqrt2 inner(const StoredTable& t, const std::vector<QSqrt2>& f, const std::vector<QSqrt2>& g);
/// The character-table claims: class sizes, counts, degrees, both orthogonality relations.
void check_table(const StoredTable& t, Report& rep);
/// What binds the names: each class's name and size from its stored representative, each irrep's
/// name from its defining characters recomputed on the representatives (check_names.cpp).
void check_names(const StoredTable& t, Report& rep);
/// What binds irrep names to characters: each named irrep's values on the class representatives
/// equal its defining characters there, and the names are the group's, once each; with flags, the
/// spinorial flags are those of G1, G2 and H.
void check_irrep_names(const std::string& group, const std::vector<Q>& representatives, const std::vector<std::string>& names,
                       const std::vector<std::vector<QSqrt2>>& irr, const std::vector<bool>* spinorial_flags, Report& rep);
/// An SU(2) lift q of a rotation R of the cube group (v -> q v q^* is R), one of the two, exactly:
/// the entries of q lie in Q(sqrt2)/2 for these rotations. Throws std::invalid_argument if R has no
/// such lift (it is not a rotation of the cube).
Q lift_rotation(const Matrix<Rational>& r);
/// data["tables"][0] (O) and [1] (2O), parsed, each checked by check_table and check_names.
std::array<StoredTable, 2> checked_tables(const Json& data, Report& rep);

/// chi_j = the weight sum on a class with half-angle cosine w, for 2j = 0, 1, 2, ... in turn
/// (check_branching.cpp): O(1) exact operations per step, two values held.
class WeightSums {
 public:
  explicit WeightSums(const QSqrt2& w);
  long two_j() const { return n_; }
  const QSqrt2& value() const { return chi_; }
  void advance();

 private:
  QSqrt2 w_, t_prev_, t_cur_, chi_prev_, chi_;  // T_{n-1}(w), T_n(w), chi_{n-2}, chi_n (2j = n)
  long n_ = 0;
};
/// chi_j for one 2j (the sequence above run to it).
QSqrt2 weight_sum(long two_j, const QSqrt2& w);
/// Whether the stored decomposition (irrep name -> multiplicity) has positive multiplicities of
/// M's parity, dimension M + 1 and character chi_j.
bool decomposition_reproduces(const StoredTable& t, long M, const Json& decomposition, const std::vector<QSqrt2>& chi_j);

/// The entries of the streamed array of a source's kind (none if it has none), each validated
/// against its schema and rules just before f sees it (certificate_schemas.cpp); throws
/// MalformedCertificate at the first that fails, or if the source yields another count than it
/// reported (a file changed between readings).
void for_each_valid_entry(const CertificateSource& c, const CertificateSource::EntryVisitor& f);
/// A streamed array as a checker reads it: visit(f) calls f(i, entry) for each valid entry.
using StreamedEntries = std::function<void(const CertificateSource::EntryVisitor&)>;

// One checker per kind of certificate (one file each). The kinds with a streamed array read it
// through `entries`, one entry at a time; `data` is then the skeleton's (that array empty).
void check_cube_groups(const Json& data, Report& rep);
void check_representations(const Json& data, Report& rep);
void check_branching(const Json& data, std::size_t rows, const StreamedEntries& entries, Report& rep);
void check_periodicity(const Json& data, Report& rep);
/// T/2T or I/2I: the group, both tables, the names, the branching rows and the periodicity law (check_polyhedral.cpp).
void check_polyhedral(const Json& data, std::size_t rows, const StreamedEntries& entries, Report& rep);
void check_lattice(const StreamedEntries& entries, Report& rep);
void check_lowest_landau_level(const Json& data, Report& rep);

}  // namespace cubemono::checker

#pragma once
/// \file check_certificate.h
/// The independent certificate checker: re-checks a certificate of certificates.h from its stored
/// data alone, through its own code path (exact arithmetic on the stored elements, its own
/// Chebyshev and weight sums, its own products of the stored operators). The checker is a target
/// of its own (cubemono::checker) that links only cubemono::exact and the JSON reader: that it
/// never calls the group, character-table, representation, branching or lattice code whose
/// results it re-checks is a fact of the build, not of a comment.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cubemono/certify/json_schema.h"
#include "cubemono/core/json.h"
#include "cubemono/core/verdict.h"

namespace cubemono {

using CertificateJson = Json;  // core/json.h

/// A certificate that is not well-formed: pointer() is the JSON pointer of the first offending value
/// and expected() what should have been there. Unlike a claim that does not hold, this says the
/// file cannot be read as a certificate at all (the command line's exit status 2, not 1).
using MalformedCertificate = SchemaViolation;

/// A certificate as the checker reads it: the document with its long array left out, and that
/// array's entries one at a time. Two kinds hold an array that a valid certificate may make long,
/// branching's "rows" (up to 100001) and the lattice kind's "lattices" (up to 16 lattices of up to
/// about 1.7 10^5 values each); every other part of every kind is bounded by its schema to a few
/// thousand values. A file read through a source (io/certificate_file.h) is therefore held as its
/// skeleton and one entry at a time, not as one document tree (which takes up to 14 times the text).
/// The streamed arrays are those under "data" named by certificate_streamed_keys(), whatever the
/// kind: in a kind that has no such field the (empty) array stays in the skeleton, and its schema
/// refuses it there.
class CertificateSource {
 public:
  /// f(i, entry) for each entry i of data[key], in order.
  using EntryVisitor = std::function<void(std::size_t, const CertificateJson&)>;
  virtual ~CertificateSource() = default;
  /// The certificate with data[key] an empty array for each streamed key that holds an array.
  virtual const CertificateJson& skeleton() const = 0;
  /// The number of entries of data[key] (0 if the skeleton has no such array).
  virtual std::size_t streamed_count(const std::string& key) const = 0;
  /// Calls f on each entry of data[key]. May throw what reading throws (std::invalid_argument for
  /// a file that can no longer be read) and what f throws.
  virtual void for_each_streamed(const std::string& key, const EntryVisitor& f) const = 0;
};
/// The keys under "data" whose arrays a source streams: "rows" and "lattices".
const std::vector<std::string>& certificate_streamed_keys();

/// The certificate kinds, each with a schema: cube_groups, character_table, representations,
/// branching, periodicity, lattice (exact, re-checked here) and lowest_landau_level (re-proved in
/// ball arithmetic on the checker's own lattice: check_lowest_landau_level.cpp).
std::vector<std::string> certificate_kinds();
/// The JSON Schema (draft 2020-12 subset of json_schema.h) of a kind: every field required, no
/// other field allowed, every integer and length bounded by what the kind allows, every exact value
/// a string in its format. Fields marked "prose for the reader" are not read by any check.
/// Throws std::invalid_argument for an unknown kind.
const CertificateJson& certificate_schema(const std::string& kind);
/// Validates a certificate before any arithmetic: its kind's schema, then the rules a schema cannot
/// state (arrays whose lengths must agree, indices below a count of the same file, the groups of
/// the two tables, a decomposition's irreps among its table's). Throws MalformedCertificate at the
/// first violation.
/// The work a valid certificate asks for is bounded by the schema's limits: branching up to
/// M = 100000 (O(1) per row), lattices up to N_d = 16 with 16 fields each, levels up to M = 200 at
/// N_d <= 40.
void validate_certificate(const CertificateJson& c);
/// The same, for a certificate read in parts: the skeleton against the schema (a streamed array's
/// length against its bounds), then each streamed entry against its schema and rules as it is read.
void validate_certificate(const CertificateSource& c);

/// The format strings a certificate declares and the checker reads by (the generator writes these).
namespace certificate_format {
extern const char* const quaternion;
extern const char* const element_2O;
extern const char* const element_O;
extern const char* const entry;
extern const char* const phase;
extern const char* const lattice_operator;
// The polyhedral certificates (kind "polyhedral", format_version 1): quaternions over Q(sqrt5),
// character values of family T in Q(sqrt -3) and of family I in Q(sqrt5).
extern const char* const golden_quaternion;
extern const char* const value_T;
extern const char* const value_I;
// The versions of the data layouts that carry one. A file of another version is malformed (its
// keys are not these): lattice 2 names the lattice size "Nd" (1, unnumbered, said "N_d");
// lowest_landau_level 3 names the level's irrep counts "decomposition" and the branching rule's
// "expected_decomposition" (2 said "content" and "expected").
constexpr int lattice_version = 2;
constexpr int lowest_landau_level_version = 3;
}  // namespace certificate_format

/// Re-checks a certificate from its stored data alone, with the exact layer and no code of the
/// generator (the build links nothing else into this target).
/// \param c a parsed certificate {"kind", ..., "data"}, possibly from an untrusted file.
/// \returns one check per claim, in order; verdict() Holds only if every claim does. A malformed
///          certificate (validate_certificate) gives a single failing check "the certificate is
///          well-formed" with the place and what was expected.
/// \pre none: never throws.
/// Example: examples/certificates.cpp.
CheckList check_certificate(const CertificateJson& c);
/// The same, for a certificate read in parts (io/certificate_file.h): each streamed entry is
/// validated again just before it is checked, so that a file changed between two readings is
/// reported as malformed, never checked unvalidated.
CheckList check_certificate(const CertificateSource& c);

}  // namespace cubemono

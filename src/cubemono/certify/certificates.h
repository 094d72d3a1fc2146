#pragma once
/// \file certificate.h
/// Machine-checkable certificates for the exact claims of cubemono. A certificate is a JSON
/// object {"kind", "claim" (one sentence), "recheck" (the command that re-checks it),
/// "generated_by", "data"}. make_certificates() produces them from the main code path;
/// check_certificate() re-checks one through a separate code path that reads only the stored
/// data and uses only exact arithmetic (quaternion and matrix products, Chebyshev recurrences,
/// character sums): it never calls the group, character-table, representation or branching
/// modules that generated the data.
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace cubemono {

using CertificateJson = nlohmann::ordered_json;

/// Default range of the stored branching certificate.
constexpr long kCertificateBranchingMmax = 100;
/// Range on which the periodicity certificate records a direct check.
constexpr long kCertificatePeriodicityMmax = 1000;

/// Range of the lattice certificate.
constexpr int kCertificateLatticeNdMin = 2;
constexpr int kCertificateLatticeNdMax = 8;
constexpr long kCertificateLatticeMmax = 6;

/// (file name, certificate) for every exact claim: cube_groups, character_table_O,
/// character_table_2O, representations_O, representations_2O, branching, periodicity, lattice.
std::vector<std::pair<std::string, CertificateJson>> make_certificates(long branching_Mmax = kCertificateBranchingMmax);

/// Serialized form written to proofs/: indented JSON and a final newline (stable bytes).
std::string serialize_certificate(const CertificateJson& c);

struct CertificateVerdict {
  bool passed = false;             // every check held
  std::vector<std::string> lines;  // one line per check ("ok ..." / "FAIL ...")
};

/// Re-checks a certificate from its stored data alone. A malformed certificate fails with a line
/// saying what is missing; it never throws.
CertificateVerdict check_certificate(const CertificateJson& c);

}  // namespace cubemono

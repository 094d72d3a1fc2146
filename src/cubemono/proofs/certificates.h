#pragma once
/// \file certificates.h
/// Machine-checkable certificates for the exact claims of cubemono. A certificate is a JSON
/// object {"kind", "claim" (one sentence), "recheck" (the command that re-checks it),
/// "generated_by", "data"}. make_certificates() produces them from the main code path;
/// check_certificate() (check_certificate.h, its own target) re-checks one through a separate code path that reads only the stored
/// data and uses only exact arithmetic (quaternion and matrix products, Chebyshev recurrences,
/// character sums): it never calls the group, character-table, representation or branching
/// modules that generated the data.
#include <string>
#include <utility>
#include <vector>

#include "cubemono/certify/check_certificate.h"
#include "cubemono/group/cube_groups.h"

namespace cubemono {

/// Default range of the stored branching certificate.
constexpr long kCertificateBranchingMmax = 100;
/// Range on which the periodicity certificate records a direct check.
constexpr long kCertificatePeriodicityMmax = 1000;

/// Range of the lattice certificate.
constexpr int kCertificateLatticeNdMin = 2;
constexpr int kCertificateLatticeNdMax = 8;
constexpr long kCertificateLatticeMmax = 6;

/// Every exact claim as a certificate that check_certificate re-checks by its own code path.
/// \param branching_Mmax the branching certificate covers M = 0..branching_Mmax.
/// \returns (file name, certificate) for cube_groups, character_table_O, character_table_2O,
///          representations_O, representations_2O, branching, periodicity, lattice, and
///          polyhedral_T, polyhedral_I (polyhedral_certificates.h).
/// \pre 0 <= branching_Mmax <= kMaxMonopole (std::invalid_argument otherwise).
/// Example: examples/certificates.cpp.
std::vector<std::pair<std::string, CertificateJson>> make_certificates(long branching_Mmax = kCertificateBranchingMmax);

/// The character table of g as the certificates store it (classes with size, w and a
/// representative quaternion; irreps with spinorial flag and characters as exact strings).
CertificateJson character_table_json(const CubeGroup& g);

/// Serialized form written to proofs/: indented JSON and a final newline (stable bytes).
std::string serialize_certificate(const CertificateJson& c);

/// A certificate's envelope: kind, claim, the recheck command for proofs/<file>, the generating
/// command, and "cubemono": {"version", "commit"}, what made it (read by no check, like the prose;
/// the committed-versus-fresh comparisons skip the commit).
CertificateJson certificate_envelope(const std::string& kind, const std::string& file, const std::string& claim);

}  // namespace cubemono

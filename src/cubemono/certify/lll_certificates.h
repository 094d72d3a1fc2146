#pragma once
/// \file lll_certificates.h
/// Certificates of the numerical labels: for each M, the lowest Landau level of the lattice at the
/// N_d of the ladder rule (lowest_landau_level.h), with everything that certifies it: energies,
/// eigenvalues and residuals, the gaps, the solver's Sylvester shift, count, backward-error bound
/// and clearance, the traces per class, the double and high-precision label bounds, and the
/// certified content next to the branching rule. recheck_lll_certificate() re-derives it by
/// another path (lll_recheck.h).
#include <string>
#include <utility>
#include <vector>

#include "cubemono/analysis/lowest_landau_level.h"
#include "cubemono/certify/check_certificate.h"

namespace cubemono {

/// proofs/lowest_landau_level/ holds M = 0..kLllCertificateMmax.
constexpr long kLllCertificateMmax = 30;

/// The certificate of one level (kind "lowest_landau_level").
/// \pre l.verdict == Verdict::Holds (std::invalid_argument otherwise: only a certified level has a certificate).
CertificateJson lll_certificate(const LllVerification& l);

/// (file name "M_05.json", certificate) for M = 0..Mmax at the ladder rule's N_d.
/// \pre 0 <= Mmax <= 200 (std::invalid_argument otherwise).
std::vector<std::pair<std::string, CertificateJson>> make_lll_certificates(long Mmax = kLllCertificateMmax);

}  // namespace cubemono

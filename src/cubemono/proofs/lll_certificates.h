#pragma once
/// \file lll_certificates.h
/// Certificates of the lowest Landau levels (kind "lowest_landau_level", format 2): for each M,
/// the level at the rule's N_d (core/lll_rule.h) as verify-branching proves it in ball arithmetic
/// (analysis/lowest_landau_level.h): the shift and the proved count below it, each manifold's
/// degeneracy, proved decomposition, energy interval and label radius, the level's mean, width
/// and gap, the content beside the branching rule, the character tables, and the MPFR
/// cross-check's labels (reported). check-certificate re-proves each one on its own path
/// (certify/check_lowest_landau_level.cpp); the stored numbers are written as lll_rule.h says.
#include <string>
#include <utility>
#include <vector>

#include "cubemono/analysis/lowest_landau_level.h"
#include "cubemono/certify/check_certificate.h"

namespace cubemono {

/// proofs/lowest_landau_level/ holds M = 0..kLllCertificateMmax.
constexpr long kLllCertificateMmax = 30;

/// The certificate of one level.
/// \pre l.verdict == Verdict::Holds (std::invalid_argument otherwise: only a proved level has one).
CertificateJson lll_certificate(const LllVerification& l, int bits);

/// (file name "M_05.json", certificate) for M = 0..Mmax at the rule's N_d, cross-checked at `bits`.
/// \pre 0 <= Mmax <= 200 (std::invalid_argument otherwise).
std::vector<std::pair<std::string, CertificateJson>> make_lll_certificates(long Mmax = kLllCertificateMmax, int bits = 128);

}  // namespace cubemono

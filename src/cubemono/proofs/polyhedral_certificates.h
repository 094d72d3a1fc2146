#pragma once
/// \file polyhedral_certificates.h
/// The certificates of the tetrahedral and icosahedral families (kind "polyhedral"): the 24 or 120
/// quaternions of 2T or 2I, the character tables of T and 2T (or I and 2I) with the classes'
/// representatives, the branching of D^(M/2) for M = 0..kCertificatePolyhedralMmax and the period
/// of the law. check_certificate re-derives all of it in its own quadratic-field arithmetic
/// (certify/quadratic_field.h, certify/check_polyhedral.cpp).
#include <string>

#include "cubemono/certify/check_certificate.h"

namespace cubemono {

/// The range of the stored branching rows: two periods of I (P = 60), ten of T.
constexpr long kCertificatePolyhedralMmax = 120;

/// The certificate of family "T" or "I" (std::invalid_argument otherwise), written to
/// proofs/polyhedral_T.json or proofs/polyhedral_I.json.
CertificateJson polyhedral_certificate(const std::string& family);

}  // namespace cubemono

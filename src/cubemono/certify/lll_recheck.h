#pragma once
/// \file lll_recheck.h
/// The re-check of a lowest-Landau-level certificate by another path than the one that made it:
/// the full-matrix solver (one shift-invert factorization of the whole H and its own Sylvester
/// count, where the certificate came from the symmetry sectors, each with its own), labels from
/// that basis, and the MPFR cross-check at 96 bits instead of 128. Everything must agree with the
/// stored data: the degeneracies, the energies (within both residuals and spreads), the labels,
/// bounds below 1/2, the content against the branching rule, and the separation of the level.
#include "cubemono/certify/check_certificate.h"

namespace cubemono {

/// One check per claim, in order. A malformed certificate gives a failing check saying what is
/// wrong; never throws. Work is bounded: N_d above 40 or M above 200 is refused as a failing check.
CheckList recheck_lll_certificate(const CertificateJson& c);

}  // namespace cubemono

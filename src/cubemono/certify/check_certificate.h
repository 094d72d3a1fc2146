#pragma once
/// \file check_certificate.h
/// The independent certificate checker: re-checks a certificate of certificates.h from its stored
/// data alone, through its own code path (exact arithmetic on the stored elements, its own
/// Chebyshev and weight sums, its own products of the stored operators). The checker is a target
/// of its own (cubemono::checker) that links only cubemono::exact and the JSON reader: that it
/// never calls the group, character-table, representation, branching or lattice code whose
/// results it re-checks is a fact of the build, not of a comment.
#include <nlohmann/json.hpp>

#include "cubemono/core/verdict.h"

namespace cubemono {

using CertificateJson = nlohmann::ordered_json;

/// Re-checks a certificate from its stored data alone, with the exact layer and no code of the
/// generator (the build links nothing else into this target).
/// \param c a parsed certificate {"kind", ..., "data"}, possibly from an untrusted file.
/// \returns one check per claim, in order; verdict() Holds only if every claim does. A malformed
///          certificate gives a failing check saying what is missing.
/// \pre none: never throws.
/// Example: examples/certificates.cpp.
CheckList check_certificate(const CertificateJson& c);

}  // namespace cubemono

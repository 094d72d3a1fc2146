#pragma once
/// \file certificate_file.h
/// A certificate file as `cubemono check-certificate` reads it: a regular file of at most 8 MiB
/// (io/bounded_file.h), JSON with no key twice in one object (core/json_input.h), and well formed
/// for its kind (validate_certificate, certify/check_certificate.h: fields, types, lengths, ranges,
/// indices). Whether its claims hold is check_certificate's question; this answers only whether
/// there is a certificate to ask it of.
#include <string>

#include "cubemono/certify/check_certificate.h"

namespace cubemono {

/// \throws std::invalid_argument naming the file and, for a malformed certificate, the JSON
///         pointer of the first bad value and what was expected there.
CertificateJson read_certificate(const std::string& path);

}  // namespace cubemono

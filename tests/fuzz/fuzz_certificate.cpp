// libFuzzer harness of the certificate reader: any bytes are parsed as JSON, validated against the
// kind's schema and, when well-formed and exact, re-checked. Every outcome is allowed except a
// crash, a sanitizer report, a hang or an exception escaping check_certificate (which promises
// never to throw).
#include <cstdint>
#include <cstdlib>
#include <string>

#include "cubemono/certify/check_certificate.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using cubemono::CertificateJson;
  CertificateJson c = CertificateJson::parse(data, data + size, nullptr, /*allow_exceptions=*/false);
  if (c.is_discarded()) return 0;
  bool well_formed = true;
  try {
    cubemono::validate_certificate(c);
  } catch (const cubemono::MalformedCertificate&) {
    well_formed = false;
  }
  // The numerical kind is re-derived by the eigensolvers, which are not what is fuzzed here.
  if (well_formed && c.at("kind") == "lowest_landau_level") return 0;
  const cubemono::CheckList v = cubemono::check_certificate(c);
  // A malformed file must be refused as such, with one failing check.
  if (!well_formed && (v.size() != 1 || v.checks()[0].name != "the certificate is well-formed")) std::abort();
  return 0;
}

// Certificates of the exact claims (proofs/certificates.h) and their independent re-check
// (certify/check_certificate.h): every one holds, and a one-value edit is refuted.
#include <iostream>

#include "cubemono/proofs/certificates.h"
#include "cubemono/certify/check_certificate.h"

int main() {
  using namespace cubemono;
  int failures = 0;
  for (const auto& [name, certificate] : make_certificates(12)) {
    const CheckList checks = check_certificate(certificate);
    std::cout << name << ": " << checks.size() << " checks, " << verdict_name(checks.verdict()) << "\n";
    if (!checks.holds()) ++failures;
  }
  CertificateJson tampered = make_certificates(12)[5].second;  // branching.json
  tampered["data"]["rows"][4]["decomposition"]["E"] = 2;       // M = 4: 2E + T2 instead of E + T2
  const bool refuted = check_certificate(tampered).verdict() == Verdict::Fails;
  std::cout << "a tampered branching row is " << (refuted ? "refuted" : "NOT refuted") << "\n";
  return failures == 0 && refuted ? 0 : 1;
}

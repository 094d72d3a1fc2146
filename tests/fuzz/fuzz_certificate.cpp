// libFuzzer harness of the certificate reader: any bytes are parsed as JSON, validated against the
// kind's schema and, when well-formed and exact, re-checked. Every outcome is allowed except a
// crash, a sanitizer report, a hang or an exception escaping check_certificate (which promises
// never to throw). The same bytes are then read as a file in parts (io/certificate_file.h), the
// way check-certificate reads them: that reader must accept exactly what the whole document's
// validation accepts (no valid certificate reaches its depth, length or size limits) and give
// the same checks, with the same details.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

#include "cubemono/certify/check_certificate.h"
#include "cubemono/core/json_input.h"
#include "cubemono/io/certificate_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using cubemono::CertificateJson;
  CertificateJson c;
  try {
    c = cubemono::parse_json_unique_keys<CertificateJson>(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const std::exception&) {
    return 0;  // not JSON, or a key twice: the file reader refuses these too (tests/io)
  }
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

  const std::string path = "/tmp/cubemono_fuzz_certificate_" + std::to_string(getpid()) + ".json";
  {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const auto file = cubemono::read_certificate(path);
    if (!well_formed) std::abort();
    const cubemono::CheckList w = cubemono::check_certificate(*file);
    if (w.size() != v.size()) std::abort();
    for (std::size_t i = 0; i < v.size(); ++i)
      if (w.checks()[i].name != v.checks()[i].name || w.checks()[i].verdict != v.checks()[i].verdict ||
          w.checks()[i].detail != v.checks()[i].detail)
        std::abort();
  } catch (const std::invalid_argument&) {
    if (well_formed) std::abort();
  }
  std::remove(path.c_str());
  return 0;
}

#include "cubemono/io/certificate_file.h"

#include <stdexcept>

#include "cubemono/core/json_input.h"
#include "cubemono/io/bounded_file.h"

namespace cubemono {

CertificateJson read_certificate(const std::string& path) {
  const std::string text = read_bounded_file(path, kMaxCertificateBytes, "certificate");
  CertificateJson c;
  try {
    c = parse_json_unique_keys<CertificateJson>(text);
    validate_certificate(c);
  } catch (const MalformedCertificate& e) {
    throw std::invalid_argument("certificate '" + path + "' is malformed at " + e.what());
  } catch (const std::exception& e) {
    throw std::invalid_argument("certificate '" + path + "' is not valid JSON: " + e.what());
  }
  return c;
}

}  // namespace cubemono

// libFuzzer harness of the two user-file readers of `cubemono oracle`: the eigenvalue list (text)
// and the claims file (JSON). The first byte chooses the reader, the rest is the file. A reader may
// accept or refuse (std::invalid_argument); anything else is a failure. An accepted
// eigenvalue list holds only finite numbers.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

#include "cubemono/io/claims_file.h"
#include "cubemono/io/eigenvalue_file.h"

namespace {

std::string scratch_file(const char* suffix) {
  return "/tmp/cubemono_fuzz_" + std::to_string(getpid()) + suffix;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const bool claims = data[0] % 2 == 1;
  const std::string path = scratch_file(claims ? ".json" : ".txt");
  {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  try {
    if (claims) {
      (void)cubemono::read_claims(path);
    } else {
      for (double v : cubemono::read_eigenvalues(path))
        if (!std::isfinite(v)) std::abort();
    }
  } catch (const std::invalid_argument&) {
  }
  std::remove(path.c_str());
  return 0;
}

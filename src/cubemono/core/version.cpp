#include "cubemono/core/version.h"

#include "cubemono_commit.h"  // generated into the build tree (cmake/write_commit.cmake)

namespace cubemono {

const std::string& version() {
  static const std::string v = CUBEMONO_VERSION;
  return v;
}

const std::string& commit() {
  static const std::string c = CUBEMONO_COMMIT;
  return c;
}

Json provenance() { return Json{{"version", version()}, {"commit", commit()}}; }

std::string provenance_line() { return "cubemono " + version() + " (commit " + commit() + ")"; }

}  // namespace cubemono

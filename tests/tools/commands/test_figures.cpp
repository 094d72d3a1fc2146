// figures, run as a user would (the figures themselves: tests/tools/figures_quick.sh).
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "numdiff.h"
#include "test_support.h"
#include "tools/cli_runner.h"


TEST_CASE("figures refuses unknown names and leaves nothing behind when drawing fails", "[tools]") {
  namespace fs = std::filesystem;
  fs::path out = fresh_dir("figures");
  Result bad = run("cubemono figures --quick --out " + out.string() + " --only link_variables,nope");
  CHECK(bad.status == 2);
  CHECK(bad.err.find("'nope'") != std::string::npos);
  CHECK(!fs::exists(out / "link_variables"));
  // A plotting step that fails: exit 2, and neither the figure's folder nor its staging folder stays.
  ::setenv("CUBEMONO_PYTHON", "/bin/false", 1);
  Result failed = run("cubemono figures --quick --out " + out.string() + " --only link_variables");
  ::unsetenv("CUBEMONO_PYTHON");
  CHECK(failed.status == 2);
  CHECK(failed.err.find("could not be drawn") != std::string::npos);
  CHECK(!fs::exists(out / "link_variables"));
  // The output folder it made for the figure goes too.
  CHECK(!fs::exists(out));
  fs::remove_all(out);
}

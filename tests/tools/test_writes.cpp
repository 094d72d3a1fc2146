// Every command that writes several files, killed at every step of its write ($CUBEMONO_FAULT_STEP,
// src/cubemono/core/folder_write.h): the output folder shows the old content or the new, whole, and
// the next run tidies up; two runs at once never mix or lose a file.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "folder_snapshot.h"
#include "test_support.h"

namespace fs = std::filesystem;
using Snapshot = std::map<std::string, std::string>;

namespace {

// Runs `cubemono args...` with $CUBEMONO_FAULT_STEP=fault (unset if empty), output discarded;
// the wait status.
pid_t start_cubemono(const std::vector<std::string>& args, const std::string& fault) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (fault.empty()) {
      ::unsetenv("CUBEMONO_FAULT_STEP");
    } else {
      ::setenv("CUBEMONO_FAULT_STEP", fault.c_str(), 1);
    }
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    const std::string bin = std::string(CUBEMONO_BIN_DIR) + "/cubemono";
    std::vector<char*> argv{const_cast<char*>(bin.c_str())};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(bin.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

int wait_for(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

int run_cubemono(const std::vector<std::string>& args, const std::string& fault = "") {
  return wait_for(start_cubemono(args, fault));
}

bool succeeded(int status) { return WIFEXITED(status) && WEXITSTATUS(status) == 0; }

// One multi-file command, the folder it writes, and how to put the folder's old content back.
struct Case {
  std::string name;
  fs::path dir;                       // the folder the command switches
  std::vector<std::string> write;     // the command that writes the new content
  std::function<void()> make_old;     // the old content (with a file of someone else's)
};

// Kills `c.write` at every step; returns the number of runs (the last one completes).
int kill_at_every_step(const Case& c) {
  const fs::path pristine = c.dir.parent_path() / ("pristine_" + c.dir.filename().string());
  auto restore = [&] {
    fs::remove_all(c.dir);
    for (const std::string& l : cubemono::test::write_leftovers(c.dir)) fs::remove_all(c.dir.parent_path() / l);
    fs::copy(pristine, c.dir, fs::copy_options::recursive);
  };
  fs::remove_all(pristine);
  fs::create_directories(c.dir.parent_path());
  c.make_old();
  fs::rename(c.dir, pristine);
  restore();
  const Snapshot before = cubemono::test::folder_snapshot(c.dir);
  REQUIRE(succeeded(run_cubemono(c.write)));
  const Snapshot after = cubemono::test::folder_snapshot(c.dir);
  REQUIRE(after != before);
  int step = 1;
  for (; step < 500; ++step) {
    restore();
    const int status = run_cubemono(c.write, std::to_string(step));
    if (succeeded(status)) {
      CHECK(cubemono::test::folder_snapshot(c.dir) == after);
      CHECK(cubemono::test::write_leftovers(c.dir).empty());
      break;
    }
    INFO(c.name << ": killed at step " << step);
    REQUIRE(WIFSIGNALED(status));
    REQUIRE(WTERMSIG(status) == SIGKILL);
    const Snapshot seen = cubemono::test::folder_snapshot(c.dir);
    CHECK((seen == before || seen == after));
    CHECK(cubemono::test::write_leftovers(c.dir).size() <= 1);
    REQUIRE(succeeded(run_cubemono(c.write)));
    CHECK(cubemono::test::folder_snapshot(c.dir) == after);
    CHECK(cubemono::test::write_leftovers(c.dir).empty());
  }
  fs::remove_all(pristine);
  return step;
}

void write_text(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

fs::path fresh_root(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("cubemono_writes_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST_CASE("every multi-file command killed at every step of its write leaves the old content or the new", "[tools]") {
  const fs::path root = fresh_root("kill");
  auto old_by = [&](const fs::path& dir, std::vector<std::string> args) {
    return [dir, args] {
      REQUIRE(succeeded(run_cubemono(args)));
      write_text(dir / "NOTES.txt", "someone else's file");
    };
  };
  const fs::path e = root / "export", v = root / "vectors", p = root / "proofs", t = root / "tables", c = root / "continuum";
  std::vector<Case> cases = {
      {"lattice --export", e, {"lattice", "--Nd", "4", "--M", "2", "--export", e.string()},
       old_by(e, {"lattice", "--Nd", "4", "--M", "1", "--export", e.string()})},
      {"spectrum --vectors", v, {"spectrum", "--M", "2", "--Nd", "6", "--manifolds", "2", "--vectors", v.string()},
       old_by(v, {"spectrum", "--M", "1", "--Nd", "6", "--manifolds", "2", "--vectors", v.string()})},
      {"make-certificates", p, {"make-certificates", "--out", p.string(), "--Mmax", "2", "--lll-Mmax", "1"},
       old_by(p, {"make-certificates", "--out", p.string(), "--Mmax", "1", "--lll-Mmax", "0"})},
      {"make-tables", t, {"make-tables", "--out", t.string(), "--Mmax", "3"}, old_by(t, {"make-tables", "--out", t.string(), "--Mmax", "2"})},
      {"continuum --tables", c, {"continuum", "--Mmax", "1", "--Nd", "6,8,10,12,14", "--tables", c.string()},
       old_by(c, {"continuum", "--Mmax", "0", "--Nd", "6,8,10,12,14", "--tables", c.string()})},
  };
  // figures: a stand-in for the plotting script (what is under test is the switch of the figure's
  // folder, not matplotlib), and an old figure folder with a file the new one does not have.
  const fs::path plotter = root / "plot.sh", f = root / "figures" / "link_variables";
  write_text(plotter, "for x in png pdf; do echo drawn > \"$1/link_variables.$x\"; done\n");
  ::setenv("CUBEMONO_PYTHON", "/bin/sh", 1);
  ::setenv("CUBEMONO_PLOT_SCRIPT", plotter.c_str(), 1);
  cases.push_back({"figures", f, {"figures", "--quick", "--only", "link_variables", "--out", (root / "figures").string()}, [f] {
                     write_text(f / "figure.json", "old");
                     write_text(f / "stale.csv", "only in the old figure");
                   }});
  for (const Case& one : cases) {
    INFO(one.name);
    const int runs = kill_at_every_step(one);
    CHECK(runs > 3);  // each file, the switch and the removal are steps
  }
  ::unsetenv("CUBEMONO_PYTHON");
  ::unsetenv("CUBEMONO_PLOT_SCRIPT");
  fs::remove_all(root);
}

TEST_CASE("a multi-file write that fails at any step before its switch leaves the folder as it was", "[tools]") {
  const fs::path root = fresh_root("fail"), out = root / "tables";
  write_text(out / "table1_O_character_table.tex", "OLD");
  const Snapshot before = cubemono::test::folder_snapshot(out);
  // Four tables, then the switch: five steps that can fail.
  for (int step = 1; step <= 5; ++step) {
    INFO("failure at step " << step);
    const int status = run_cubemono({"make-tables", "--out", out.string()}, std::to_string(step) + ":fail");
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 2);
    CHECK(cubemono::test::folder_snapshot(out) == before);
    CHECK(cubemono::test::write_leftovers(out).empty());
  }
  // Into a folder that did not exist: the folders made for it go again.
  const int status = run_cubemono({"make-tables", "--out", (root / "a" / "b" / "tables").string()}, "1:fail");
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 2);
  CHECK(!fs::exists(root / "a"));
  fs::remove_all(root);
}

TEST_CASE("two commands writing into one folder at once never mix or lose a file", "[tools]") {
  const fs::path root = fresh_root("concurrent"), e = root / "export";
  // What each writes alone (beside a file of someone else's, which both keep).
  auto alone = [&](const std::string& M) {
    fs::remove_all(e);
    write_text(e / "NOTES.txt", "someone else's file");
    REQUIRE(succeeded(run_cubemono({"lattice", "--Nd", "6", "--M", M, "--export", e.string()})));
    return cubemono::test::folder_snapshot(e);
  };
  const Snapshot one = alone("1"), two = alone("2");
  REQUIRE(one != two);
  // Every step of the writes 30 ms slower, so that the two writes overlap.
  ::setenv("CUBEMONO_FAULT_DELAY_MS", "30", 1);
  for (int trial = 0; trial < 5; ++trial) {
    INFO("trial " << trial);
    const pid_t a = start_cubemono({"lattice", "--Nd", "6", "--M", "1", "--export", e.string()}, "");
    const pid_t b = start_cubemono({"lattice", "--Nd", "6", "--M", "2", "--export", e.string()}, "");
    CHECK(succeeded(wait_for(a)));
    CHECK(succeeded(wait_for(b)));
    const Snapshot seen = cubemono::test::folder_snapshot(e);
    CHECK((seen == one || seen == two));
    CHECK(cubemono::test::write_leftovers(e).empty());
  }
  // Two different commands into one folder (tables/ holds both): each keeps the other's files.
  const fs::path t = root / "tables";
  const pid_t a = start_cubemono({"make-tables", "--out", t.string(), "--Mmax", "2"}, "");
  const pid_t b = start_cubemono({"continuum", "--Mmax", "0", "--Nd", "6,8,10,12,14", "--tables", t.string()}, "");
  CHECK(succeeded(wait_for(a)));
  CHECK(succeeded(wait_for(b)));
  std::vector<std::string> names;
  for (const auto& x : fs::directory_iterator(t)) names.push_back(x.path().filename().string());
  std::sort(names.begin(), names.end());
  CHECK(names == std::vector<std::string>{"continuum_lll.csv", "continuum_lll.tex", "polyhedral_2I_character_table.tex",
                                          "polyhedral_2T_character_table.tex", "polyhedral_I_branching.tex",
                                          "polyhedral_I_character_table.tex", "polyhedral_T_branching.tex",
                                          "polyhedral_T_character_table.tex", "table1_O_character_table.tex",
                                          "table2_2O_character_table.tex", "table3_spectrum.tex", "table4_lll_branching.tex"});
  ::unsetenv("CUBEMONO_FAULT_DELAY_MS");
  fs::remove_all(root);
}

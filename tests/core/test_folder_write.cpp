// The all-or-nothing, locked multi-file write: a writer killed at every step leaves the old content
// or the new, whole (and its leftovers go with the next write); a failure at every step leaves the
// old content and nothing else; concurrent writers never mix or lose a file.
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "cubemono/core/folder_write.h"
#include "folder_snapshot.h"
#include "test_support.h"

using namespace cubemono;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("cubemono_fw_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// The old content: two files this write replaces, one it does not, a foreign subfolder, a link.
void make_old(const fs::path& dir) {
  fs::create_directories(dir / "sub");
  fs::create_directories(dir / "theirs");
  std::ofstream(dir / "a.txt") << "old a";
  std::ofstream(dir / "sub" / "b.txt") << "old b";
  std::ofstream(dir / "sub" / "kept.txt") << "kept in sub";
  std::ofstream(dir / "README") << "not ours";
  std::ofstream(dir / "theirs" / "c.txt") << "theirs";
  fs::create_symlink("README", dir / "link");
}

const FileContents kNew = {{"a.txt", "new a"}, {"sub/b.txt", "new b"}, {"sub/deeper/d.txt", "new d"}, {"z.txt", "new z"}};

// Runs `body` in a child with $CUBEMONO_FAULT_STEP set; the child's wait status.
template <class Body>
int in_child(const std::string& fault, Body body) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (fault.empty()) {
      ::unsetenv("CUBEMONO_FAULT_STEP");
    } else {
      ::setenv("CUBEMONO_FAULT_STEP", fault.c_str(), 1);
    }
    try {
      body();
    } catch (const WriteError&) {
      ::_exit(3);
    } catch (...) {
      ::_exit(4);
    }
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

// Kills the write at every one of its steps, from `before` each time; returns the number of steps.
template <class Write>
int kill_at_every_step(const fs::path& dir, const std::map<std::string, std::string>& before,
                       const std::map<std::string, std::string>& after, const std::function<void()>& restore, Write write,
                       bool two_renames = false) {
  int step = 1;
  for (;; ++step) {
    restore();
    REQUIRE(test::folder_snapshot(dir) == before);
    const int status = in_child(std::to_string(step), write);
    if (WIFEXITED(status)) {
      REQUIRE(WEXITSTATUS(status) == 0);
      CHECK(test::folder_snapshot(dir) == after);
      CHECK(test::write_leftovers(dir).empty());
      break;
    }
    INFO("killed at step " << step);
    REQUIRE(WIFSIGNALED(status));
    REQUIRE(WTERMSIG(status) == SIGKILL);
    const auto seen = test::folder_snapshot(dir);
    // Without RENAME_EXCHANGE the folder is absent between the two renames (the old content
    // waits under the "aside" name, and the next write puts it back before writing).
    const bool gap = two_renames && seen == std::map<std::string, std::string>{{"<absent>", ""}};
    CHECK((seen == before || seen == after || gap));
    CHECK(test::write_leftovers(dir).size() <= (gap ? 2u : 1u));
    // The next write removes the leftovers and ends with the new content.
    REQUIRE(in_child("", write) == 0);
    CHECK(test::folder_snapshot(dir) == after);
    CHECK(test::write_leftovers(dir).empty());
  }
  return step;
}

}  // namespace

TEST_CASE("write_into_folder killed at every step leaves the old content or the new, and the next write tidies up", "[folder_write]") {
  for (const bool fallback : {false, true}) {
    INFO((fallback ? "two renames (no RENAME_EXCHANGE)" : "RENAME_EXCHANGE"));
    if (fallback) ::setenv("CUBEMONO_NO_EXCHANGE", "1", 1);
    const fs::path root = scratch("kill"), dir = root / "out";
    const fs::path pristine = root / "pristine";
    make_old(pristine);
    auto restore = [&] {
      fs::remove_all(dir);
      for (const std::string& l : test::write_leftovers(dir)) fs::remove_all(root / l);
      fs::copy(pristine, dir, fs::copy_options::recursive | fs::copy_options::copy_symlinks);
    };
    restore();
    const auto before = test::folder_snapshot(dir);
    auto after = before;
    after["a.txt"] = "new a";
    after["sub/b.txt"] = "new b";
    after["sub/deeper"] = "<folder>";
    after["sub/deeper/d.txt"] = "new d";
    after["z.txt"] = "new z";
    const int steps = kill_at_every_step(dir, before, after, restore, [&] { write_into_folder(dir.string(), kNew); }, fallback);
    // 4 files, 5 entries carried (README, link, sub/kept.txt, theirs/ and its file), the switch (and
    // the fallback's second rename), the removal of the old content, the end; then the run that ends.
    CHECK(steps == (fallback ? 14 : 13));
    // From nothing: the folder appears whole or not at all.
    auto none = [&] {
      fs::remove_all(dir);
      for (const std::string& l : test::write_leftovers(dir)) fs::remove_all(root / l);
    };
    std::map<std::string, std::string> fresh = {{"a.txt", "new a"}, {"sub", "<folder>"}, {"sub/b.txt", "new b"},
                                                {"sub/deeper", "<folder>"}, {"sub/deeper/d.txt", "new d"}, {"z.txt", "new z"}};
    CHECK(kill_at_every_step(dir, {{"<absent>", ""}}, fresh, none, [&] { write_into_folder(dir.string(), kNew); }) == 8);
    fs::remove_all(root);
    ::unsetenv("CUBEMONO_NO_EXCHANGE");
  }
}

TEST_CASE("replace_folder killed at every step leaves the old folder or the new one, never a mixture", "[folder_write]") {
  const fs::path root = scratch("replace"), dir = root / "figure";
  auto restore = [&] {
    fs::remove_all(dir);
    for (const std::string& l : test::write_leftovers(dir)) fs::remove_all(root / l);
    fs::create_directories(dir);
    std::ofstream(dir / "figure.json") << "old";
    std::ofstream(dir / "stale.csv") << "old only";
  };
  restore();
  const auto before = test::folder_snapshot(dir);
  const std::map<std::string, std::string> after = {{"figure.json", "new"}, {"figure.png", "drawn"}};
  const int steps = kill_at_every_step(dir, before, after, restore, [&] {
    replace_folder(dir.string(), [](const std::string& stage) {
      write_new_files(stage, {{"figure.json", "new"}});
      std::ofstream(fs::path(stage) / "figure.png") << "drawn";  // what the plotting script adds
    });
  });
  CHECK(steps == 5);
  // A fill that throws leaves the old folder and no staging folder.
  restore();
  CHECK_THROWS_WITH(replace_folder(dir.string(), [](const std::string&) { throw WriteError("could not be drawn"); }),
                    "could not be drawn");
  CHECK(test::folder_snapshot(dir) == before);
  CHECK(test::write_leftovers(dir).empty());
  fs::remove_all(root);
}

TEST_CASE("write_into_folder failing at every step leaves the folder as it was and nothing beside it", "[folder_write]") {
  const fs::path root = scratch("fail"), dir = root / "out";
  make_old(dir);
  const auto before = test::folder_snapshot(dir);
  for (int step = 1; step <= 10; ++step) {
    INFO("failure at step " << step);
    const int status = in_child(std::to_string(step) + ":fail", [&] {
      try {
        write_into_folder(dir.string(), kNew);
      } catch (const WriteError& e) {
        // The message names the output folder's file, never the staging folder.
        const std::string what = e.what();
        if (what.find(".cubemono-") != std::string::npos || what.find(dir.string()) == std::string::npos) ::_exit(5);
        throw;
      }
    });
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 3);
    CHECK(test::folder_snapshot(dir) == before);
    CHECK(test::write_leftovers(dir).empty());
  }
  // A failure into a folder that did not exist removes the parent folders it made.
  const fs::path deep = root / "x" / "y" / "out";
  const int status = in_child("2:fail", [&] { write_into_folder(deep.string(), kNew); });
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 3);
  CHECK(!fs::exists(root / "x"));
  fs::remove_all(root);
}

TEST_CASE("write_into_folder refuses what it cannot switch whole, changing nothing", "[folder_write]") {
  const fs::path root = scratch("refuse"), dir = root / "out";
  make_old(dir);
  const auto before = test::folder_snapshot(dir);
  // A folder where a file goes, a file where a folder goes.
  CHECK_THROWS_WITH(write_into_folder(dir.string(), {{"theirs", "x"}}), Catch::Contains("a folder of that name is in the way"));
  CHECK_THROWS_WITH(write_into_folder(dir.string(), {{"README/x", "x"}}), Catch::Contains("a file of that name is in the way"));
  // A special file cannot be carried into the new content.
  REQUIRE(::mkfifo((dir / "pipe").c_str(), 0600) == 0);
  const auto with_pipe = test::folder_snapshot(dir);
  CHECK_THROWS_WITH(write_into_folder(dir.string(), kNew), Catch::Contains("device, socket or pipe"));
  CHECK(test::folder_snapshot(dir) == with_pipe);
  fs::remove(dir / "pipe");
  // The current directory, or a folder holding it, would be replaced under the shell.
  const fs::path cwd = fs::current_path();
  fs::current_path(dir / "sub");
  CHECK_THROWS_WITH(write_into_folder(".", kNew), Catch::Contains("holds the current directory"));
  CHECK_THROWS_WITH(write_into_folder(dir.string(), kNew), Catch::Contains("holds the current directory"));
  fs::current_path(cwd);
  CHECK_THROWS_WITH(write_into_folder("/", kNew), Catch::Contains("root folder"));
  CHECK_THROWS_WITH(write_into_folder((dir / "README").string(), kNew), Catch::Contains("not a folder"));
  CHECK(test::folder_snapshot(dir) == before);
  CHECK(test::write_leftovers(dir).empty());
  // A symbolic link to the folder: the folder it names is written, the link stays a link.
  fs::create_directory_symlink(dir, root / "alias");
  write_into_folder((root / "alias").string(), {{"z.txt", "via the link"}});
  CHECK(fs::is_symlink(root / "alias"));
  CHECK(test::read_file((dir / "z.txt").string()) == "via the link");
  CHECK(test::read_file((dir / "README").string()) == "not ours");
  fs::remove_all(root);
}

TEST_CASE("two writers into one folder at once never mix or lose a file", "[folder_write]") {
  const fs::path root = scratch("concurrent"), dir = root / "out";
  make_old(dir);
  auto content = [](int writer, int round) {
    FileContents files;
    for (int f = 0; f < 12; ++f)
      files.emplace_back("f" + std::to_string(f) + ".txt", "writer " + std::to_string(writer) + " round " + std::to_string(round));
    return files;
  };
  const int rounds = 15;
  pid_t pids[2];
  for (int w = 0; w < 2; ++w) {
    pids[w] = ::fork();
    if (pids[w] == 0) {
      try {
        for (int r = 0; r < rounds; ++r) write_into_folder(dir.string(), content(w, r));
      } catch (...) {
        ::_exit(3);
      }
      ::_exit(0);
    }
  }
  for (pid_t p : pids) {
    int status = 0;
    ::waitpid(p, &status, 0);
    CHECK(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 0);
  }
  // The last write wins whole: every file from one writer's last round, the old foreign entries kept.
  const auto seen = test::folder_snapshot(dir);
  const std::string first = seen.at("f0.txt");
  CHECK((first == "writer 0 round 14" || first == "writer 1 round 14"));
  for (int f = 0; f < 12; ++f) CHECK(seen.at("f" + std::to_string(f) + ".txt") == first);
  CHECK(seen.at("README") == "not ours");
  CHECK(seen.at("theirs/c.txt") == "theirs");
  CHECK(seen.at("a.txt") == "old a");
  CHECK(test::write_leftovers(dir).empty());
  fs::remove_all(root);
}

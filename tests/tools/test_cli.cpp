// The exit contract of every executable, run as a user would: bad input (exit 2, one line), --help,
// bounded readers, memory limits, output that cannot be written. Each command family's own tests
// are in tests/tools/commands/.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iomanip>
#include <sstream>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include <gmp.h>

#include "numdiff.h"
#include "cli/process_tuning.h"
#include "test_support.h"
#include "tools/cli_runner.h"


TEST_CASE("bad input exits 2 with one line naming the bad value", "[tools]") {
  expect_usage_error("verify-branching --Mmax -1", "-1");
  expect_usage_error("verify-branching --Mmax abc", "'abc'");
  expect_usage_error("verify-branching --Mmax 100001", "100001");
  expect_usage_error("verify-branching --Mmax 99999999999999999999", "99999999999999999999");
  expect_usage_error("verify-branching --Mmax 3 --frobnicate", "--frobnicate");
  expect_usage_error("verify-branching", "--Mmax");
  expect_usage_error("verify-branching --Mmax 3 --format xml", "'xml'");
  expect_usage_error("cubemono character-table --group D4", "'D4'");
  expect_usage_error("cubemono branching --M 1.5", "'1.5'");
  expect_usage_error("cubemono frobnicate", "'frobnicate'");
  expect_usage_error("cubemono lattice-check --Nd 1 --M 2", "got 1");
  expect_usage_error("cubemono lattice-check --Nd 100000 --M 2", "100000");
  expect_usage_error("cubemono lattice-check --Nd 4 --M x/2", "'x/2'");
  expect_usage_error("cubemono lattice-check --Nd 4 --M 1/0", "'1/0'");
  expect_usage_error("cubemono lattice --Nd 4 --M 1/2 --export /tmp/cubemono_never", "'1/2'");
  expect_usage_error("cubemono dirac --Nd two", "'two'");
  expect_usage_error("cubemono spectrum --M 1/2 --Nd 4 --manifolds 2", "'1/2'");
  expect_usage_error("cubemono spectrum --M 1 --Nd 3 --manifolds 27", "27");
  expect_usage_error("cubemono spectrum --M 1 --Nd 3 --manifolds 0", "got 0");
  expect_usage_error("cubemono spectrum --M 1 --Nd 5 --manifolds 2 --hofstadter --onsite", "--onsite");
  expect_usage_error("cubemono spectrum --M 1 --Nd 1024 --manifolds 2", "refused before allocating");
}

TEST_CASE("every command answers --help", "[tools]") {
  for (const char* c : {"verify-branching --help", "cubemono --help", "cubemono character-table --help", "cubemono branching --help",
                        "cubemono make-tables --help", "cubemono make-certificates --help", "cubemono check-certificate --help",
                        "cubemono lattice-check --help", "cubemono lattice-sweep --help", "cubemono dirac --help",
                        "cubemono lattice --help", "cubemono spectrum --help", "cubemono continuum --help",
                        "cubemono figures --help"}) {
    INFO(c);
    Result r = run(c);
    CHECK(r.status == 0);
    CHECK(r.out.find("usage:") != std::string::npos);
  }
}

TEST_CASE("a failed command leaves no output file behind", "[tools]") {
  namespace fs = std::filesystem;
  fs::path out = fresh_dir("bad_tables");
  Result r = run("cubemono make-tables --out " + out.string() + " --Mmax abc");
  CHECK(r.status == 2);
  CHECK(!fs::exists(out));
}

TEST_CASE("strict command lines: the cases of issue 13 are refused with exit 2", "[tools]") {
  // A side beyond int once wrapped to 3 and ran a 3 x 5 torus.
  expect_usage_error("cubemono butterfly --torus 4294967299x5 --Mmax 1", "'4294967299x5'");
  // Integers with a leading newline, vertical tab or a trailing carriage return once ran as 5.
  expect_usage_error("cubemono branching --M \"$(printf '\\n5')\"", "must be an integer");
  expect_usage_error("cubemono branching --M \"$(printf '\\v5')\"", "must be an integer");
  expect_usage_error("cubemono branching --M \"$(printf '5\\r')\"", "must be an integer");
  expect_usage_error("cubemono branching --M ' 5'", "must be an integer");
  // Stray positional arguments, and options that do not apply to the chosen mode.
  expect_usage_error("cubemono branching --M 5 extra", "extra");
  expect_usage_error("cubemono lattice --sites csv --M abc", "'abc'");
  expect_usage_error("cubemono lattice --sites csv --Nd 3 --export /tmp/cubemono_never", "--export");
  // A branching certificate's Mmax far beyond the budget is malformed before anything is allocated.
  namespace fs = std::filesystem;
  fs::path dir = fresh_dir("strict");
  fs::create_directories(dir);
  auto c = nlohmann::ordered_json::parse(cubemono::test::read_file(std::string(CUBEMONO_SOURCE_DIR) + "/proofs/branching.json"));
  c["data"]["Mmax"] = 1000000000;
  std::ofstream(dir / "huge.json") << c.dump();
  expect_usage_error("cubemono check-certificate " + (dir / "huge.json").string(), "/data/Mmax: expected an integer in 0..100000");
  fs::remove_all(dir);
}

TEST_CASE("inputs that are not bounded regular files, or repeat a JSON key, exit 2 at once", "[tools]") {
  const std::string dir = made_dir("hostile");
  auto write_text = [](const std::string& path, const std::string& text) { std::ofstream(path) << text; };
  // Devices and folders: once read for 42 s to 16.9 GB, or an internal error.
  expect_usage_error("cubemono oracle --M 2 --Nd 9 --eigenvalues /dev/zero", "not a regular file");
  expect_usage_error("cubemono oracle --claims " + dir, "is a directory");
  expect_usage_error("cubemono check-certificate " + dir, "is a directory");
  expect_usage_error("cubemono check-certificate /dev/zero", "not a regular file");
  std::filesystem::create_symlink("/dev/zero", dir + "/zero.npy");
  expect_usage_error("cubemono oracle --M 2 --Nd 9 --eigenvalues " + dir + "/zero.npy", "not a regular file");
  write_text(dir + "/vectors.json", R"({"M": 2, "Nd": 9, "hamiltonian": "continuum", "manifolds": [)"
                                    R"({"energy": 1.0, "degeneracy": 1, "label": "A1", "vectors": "zero.npy"}]})");
  expect_usage_error("cubemono oracle --claims " + dir + "/vectors.json", "not a regular file");
  // A key given twice: last-wins would claim G1.
  write_text(dir + "/twice.json", R"({"M": 1, "Nd": 9, "hamiltonian": "continuum", "manifolds": [)"
                                  R"({"energy": 1.0, "degeneracy": 2, "label": "H", "label": "G1"}]})");
  expect_usage_error("cubemono oracle --claims " + dir + "/twice.json", "\"label\" appears twice");
  std::string certificate = cubemono::test::read_file(std::string(CUBEMONO_SOURCE_DIR) + "/proofs/branching.json");
  REQUIRE(certificate.find("{") == 0);
  REQUIRE(certificate.find("\"kind\"") != std::string::npos);
  write_text(dir + "/twice_cert.json", "{\"kind\": \"x\", " + certificate.substr(1));
  expect_usage_error("cubemono check-certificate " + dir + "/twice_cert.json", "\"kind\" appears twice");
  // Over the certificates' limit of 8 MiB, and
  // more manifolds claimed than the lattice has states (152 at N_d = 6): refused before storing any.
  write_text(dir + "/large_cert.json", "{\"kind\": \"branching\", \"pad\": \"" + std::string(9u << 20, 'x') + "\"}");
  expect_usage_error("cubemono check-certificate " + dir + "/large_cert.json", "above the limit of 8 MiB");
  std::string many = R"({"M": 0, "Nd": 6, "hamiltonian": "continuum", "manifolds": [)";
  for (int i = 0; i < 153; ++i) many += std::string(i ? "," : "") + R"({"energy": 1.0, "degeneracy": 1, "label": "A1"})";
  write_text(dir + "/many.json", many + "]}");
  expect_usage_error("cubemono oracle --claims " + dir + "/many.json", "153 claimed, more than the 152 states");
  std::filesystem::remove_all(dir);
}

namespace {

// The peak resident memory (bytes) of `cubemono ARGS...` run as a child, and its exit status.
std::pair<long, int> peak_memory(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    std::vector<char*> argv;
    const std::string program = std::string(CUBEMONO_BIN_DIR) + "/cubemono";
    argv.push_back(const_cast<char*>(program.c_str()));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    std::freopen("/dev/null", "w", stderr);
    std::freopen("/dev/null", "w", stdout);
    execv(program.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  struct rusage usage {};
  REQUIRE(wait4(pid, &status, 0, &usage) == pid);
  return {usage.ru_maxrss * 1024L, WIFEXITED(status) ? WEXITSTATUS(status) : -1};
}

// That `cubemono ARGS...`, which reads `file`, exits with `expected` and peaks at most twice the
// file's size above `base_peak` (the peak of the same command on a short file), with 8 MB for
// allocator slack.
void expect_within_twice(const std::vector<std::string>& args, const std::string& file, long base_peak, int expected) {
  const long size = static_cast<long>(std::filesystem::file_size(file));
  const auto [peak, status] = peak_memory(args);
  INFO(file << ": peak " << peak << " bytes against " << base_peak << " for a short file; the file is " << size << " bytes");
  CHECK(status == expected);
  CHECK(peak - base_peak <= 2 * size + (8L << 20));
}

}  // namespace

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CUBEMONO_TEST_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define CUBEMONO_TEST_ASAN 1
#endif

TEST_CASE("reading a claim's vectors takes at most twice the file's size in memory", "[tools]") {
#ifdef CUBEMONO_TEST_ASAN
  return;  // AddressSanitizer's shadow memory and redzones are part of the peak: measured elsewhere
#endif
  // N_d = 9 has 386 sites; a 386 x 10866 complex128 array is 67 MB. It is read in full, then
  // refused for its width (one claimed state): exit 2 either way, and the peak is measured.
  const std::string dir = made_dir("memory");
  auto npy = [&](const std::string& name, long cols) {
    std::string dict = "{'descr': '<c16', 'fortran_order': False, 'shape': (386, " + std::to_string(cols) + "), }";
    dict.append((64 - (10 + dict.size() + 1) % 64) % 64, ' ');
    dict += '\n';
    std::ofstream out(dir + "/" + name, std::ios::binary);
    out << std::string("\x93NUMPY", 6) << '\x01' << '\x00' << static_cast<char>(dict.size() & 0xff)
        << static_cast<char>(dict.size() >> 8) << dict;
    const std::vector<char> row(static_cast<std::size_t>(cols) * 16, '\0');
    for (int i = 0; i < 386; ++i) out.write(row.data(), static_cast<std::streamsize>(row.size()));
    return static_cast<long>(std::filesystem::file_size(dir + "/" + name));
  };
  auto claims = [&](const std::string& name, const std::string& vectors) {
    std::ofstream(dir + "/" + name) << R"({"M": 2, "Nd": 9, "hamiltonian": "continuum", "manifolds": [)"
                                    << R"({"energy": 1.0, "degeneracy": 1, "label": "A1", "vectors": ")" << vectors << "\"}]}";
    return dir + "/" + name;
  };
  npy("small.npy", 2);
  npy("large.npy", 10866);
  const auto [base_peak, base_status] = peak_memory({"oracle", "--claims", claims("small.json", "small.npy")});
  CHECK(base_status == 2);
  expect_within_twice({"oracle", "--claims", claims("large.json", "large.npy")}, dir + "/large.npy", base_peak, 2);
  std::filesystem::remove_all(dir);
}

TEST_CASE("a long claims file or eigenvalue list takes at most twice its size in memory", "[tools]") {
#ifdef CUBEMONO_TEST_ASAN
  return;  // AddressSanitizer's shadow memory and redzones are part of the peak
#endif
  // 400000 claims (26 MB) and 3 million eigenvalues (27 MB) for N_d = 1024: read in full, then
  // refused by the solver's memory estimate (exit 2); the peak is measured against a short file's.
  // The claims are read as a stream of JSON events into 80-byte claims (a JSON document tree took
  // 13 times the text).
  const std::string dir = made_dir("json_memory");
  auto claims = [&](const std::string& name, int count) {
    std::ofstream out(dir + "/" + name);
    out << R"({"M": 0, "Nd": 1024, "hamiltonian": "continuum", "manifolds": [)";
    for (int i = 0; i < count; ++i) out << (i ? "," : "") << R"({"energy": )" << 0.5 + i * 1e-6 << R"(, "degeneracy": 1, "label": "A1"})";
    out << "]}";
    return dir + "/" + name;
  };
  auto values = [&](const std::string& name, int count) {
    std::ofstream out(dir + "/" + name);
    for (int i = 0; i < count; ++i) out << 0.5 + i * 1e-6 << "\n";
    return dir + "/" + name;
  };
  struct Case {
    std::vector<std::string> small, large;
    std::string file;
  };
  const std::string big_claims = claims("large.json", 400000), big_values = values("large.txt", 3000000);
  for (const Case& c : {Case{{"oracle", "--claims", claims("small.json", 10)}, {"oracle", "--claims", big_claims}, big_claims},
                        Case{{"oracle", "--M", "0", "--Nd", "1024", "--eigenvalues", values("small.txt", 10)},
                             {"oracle", "--M", "0", "--Nd", "1024", "--eigenvalues", big_values}, big_values}}) {
    const auto [base_peak, base_status] = peak_memory(c.small);
    CHECK(base_status == 2);
    expect_within_twice(c.large, c.file, base_peak, 2);
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("a certificate takes at most twice its size in memory, whatever it holds", "[tools]") {
#ifdef CUBEMONO_TEST_ASAN
  return;  // AddressSanitizer's shadow memory and redzones are part of the peak
#endif
  // Read in parts (io/certificate_file.h): the skeleton, then one entry at a time. A document tree
  // took 14 times the text. Each case is well formed as JSON and is answered (1: a claim fails,
  // 2: malformed); the peak is measured against a short certificate's.
  const std::string dir = made_dir("certificate_memory");
  using nlohmann::ordered_json;
  auto write = [&](const std::string& name, const ordered_json& j) {
    std::ofstream(dir + "/" + name) << j.dump();
    return dir + "/" + name;
  };
  // 100001 rows, each well formed and wrong (5 MB); 16 lattices of the schema's largest sizes,
  // all zeros (5.5 MB); a row of 2^18 short values in arrays of 4000 (2 MB, refused as an entry
  // larger than any certificate's, after it was read).
  auto branching = ordered_json::parse(cubemono::test::read_file(std::string(CUBEMONO_SOURCE_DIR) + "/proofs/branching.json"));
  branching["data"]["Mmax"] = 100000;
  branching["data"]["rows"] = ordered_json::array();
  for (int m = 0; m <= 100000; ++m)
    branching["data"]["rows"].push_back({{"M", m}, {"group", m % 2 ? "2O" : "O"}, {"decomposition", {{m % 2 ? "G1" : "A1", 1}}}});
  const std::string rows = write("rows.json", branching);
  ordered_json field = {{"M", 0}, {"D", 1}, {"theta", std::vector<int>(3072, 0)}};
  for (const char* g : {"C4", "C3"}) field[g] = {{"image", std::vector<int>(1536, 0)}, {"phase", std::vector<int>(1536, 0)}};
  const ordered_json lattice = {{"Nd", 16},
                                {"sites", std::vector<std::array<int, 3>>(1536, {0, 0, 0})},
                                {"links", std::vector<std::array<int, 2>>(3072, {0, 0})},
                                {"plaquettes", std::vector<std::array<int, 4>>(1536, {0, 0, 0, 0})},
                                {"fields", std::vector<ordered_json>(16, field)}};
  auto lattices = ordered_json::parse(cubemono::test::read_file(std::string(CUBEMONO_SOURCE_DIR) + "/proofs/lattice.json"));
  lattices["data"]["lattices"] = std::vector<ordered_json>(16, lattice);
  const std::string zeros = write("lattices.json", lattices);
  branching["data"]["rows"] = {std::vector<std::vector<std::array<int, 3>>>(16, std::vector<std::array<int, 3>>(4000, {0, 0, 0}))};
  const std::string entry = write("entry.json", branching);
  const std::string small = std::string(CUBEMONO_SOURCE_DIR) + "/proofs/character_table_O.json";
  const auto [base_peak, base_status] = peak_memory({"check-certificate", small});
  CHECK(base_status == 0);
  for (const auto& [file, expected] : {std::pair{rows, 1}, std::pair{zeros, 1}, std::pair{entry, 2}})
    expect_within_twice({"check-certificate", file}, file, base_peak, expected);
  std::filesystem::remove_all(dir);
}

TEST_CASE("an eigenvalue file's numbers: a subnormal is one, an embedded NUL is refused", "[tools]") {
  const std::string dir = made_dir("numbers");
  std::ofstream(dir + "/tiny.txt") << "4.9e-324\n";
  const Result tiny = run("cubemono oracle --M 2 --Nd 9 --eigenvalues " + dir + "/tiny.txt");
  CHECK(tiny.status == 1);  // read, and answered: no eigenvalue is that small
  {
    std::ofstream nul(dir + "/nul.txt", std::ios::binary);
    nul << "1.5" << '\0' << "garbage\n";
  }
  expect_usage_error("cubemono oracle --M 2 --Nd 9 --eigenvalues " + dir + "/nul.txt", "'1.5\\0garbage' is not a number");
  std::filesystem::remove_all(dir);
}

TEST_CASE("an empty path, list or name is refused, naming the option", "[tools]") {
  expect_usage_error("cubemono spectrum --M 4 --Nd 8 --manifolds 2 --vectors ''", "--vectors");
  expect_usage_error("cubemono continuum --M 4 --Nd ''", "--Nd");
  expect_usage_error("cubemono continuum --Mmax 2 --tables ''", "--tables");
  expect_usage_error("cubemono figures --out /tmp/cubemono_never --only ''", "--only");
  expect_usage_error("cubemono figures --out /tmp/cubemono_never --only link_variables,", "empty figure name");
  expect_usage_error("cubemono figures --out ''", "--out");
  expect_usage_error("cubemono oracle --M 2 --Nd 9 --eigenvalues ''", "--eigenvalues");
  expect_usage_error("cubemono oracle --claims ''", "--claims");
  expect_usage_error("cubemono lattice --Nd 4 --M 1 --export ''", "--export");
  expect_usage_error("cubemono make-tables --out ''", "--out");
  expect_usage_error("cubemono check-certificate ''", "FILE");
  expect_usage_error("cubemono butterfly --torus '' --Mmax 2", "--torus");
  CHECK_FALSE(std::filesystem::exists("/tmp/cubemono_never"));
}

TEST_CASE("output that cannot be written exits 2 and says so", "[tools]") {
  if (!std::filesystem::exists("/dev/full")) return;
  for (const char* command : {"cubemono branching --M 3", "verify-branching --Mmax 3 --exact-only", "cubemono character-table --group O"}) {
    INFO(command);
    Result r = run(std::string(command) + " >/dev/full");
    CHECK(r.status == 2);
    CHECK(r.err.find("cannot write the output") != std::string::npos);
  }
}

namespace {

// A command run under an address-space limit, with its status and its merged output.
std::pair<int, std::string> run_limited(const std::string& args, long kilobytes) {
  const std::string cmd = "bash -c 'ulimit -v " + std::to_string(kilobytes) + "; exec " + std::string(CUBEMONO_BIN_DIR) +
                          "/cubemono " + args + "' 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return {-1, "popen failed"};
  std::string out;
  std::array<char, 4096> buf;
  for (std::size_t n; (n = fread(buf.data(), 1, buf.size(), p)) > 0;) out.append(buf.data(), n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace

TEST_CASE("spectrum, butterfly and dirac respect the process's own memory limit (ulimit -v)", "[tools]") {
  // AddressSanitizer maps terabytes of shadow memory and cannot start under ulimit -v.
  if (std::getenv("ASAN_OPTIONS")) return;
  // Each is estimated above the limit and must be refused up front with exit 2, not die allocating:
  // N_d = 160 at about 3 GB; the 120 x 120 torus at about 6.6 GB per dense solve (its measured
  // peak at 50 x 50 is the estimate's 200 MB); dirac at N_d = 1024 at about 2.5 GB (it aborted in
  // GMP's allocator before it had an estimate).
  for (const std::string args : {"spectrum --M 4 --Nd 160 --manifolds 5", "butterfly --torus 120x120 --Mmax 0",
                                 "butterfly --Nd 24 --Mmax 3000", "dirac --Nd 1024"}) {
    const auto [status, out] = run_limited(args, 400000);
    INFO(args << "\n" << out);
    CHECK(status == 2);
    CHECK(out.find("refused before allocating") != std::string::npos);
    CHECK(out.find("needs about") != std::string::npos);
  }
}

TEST_CASE("GMP running out of memory is an exception the command line answers, not an abort", "[tools]") {
  if (std::getenv("ASAN_OPTIONS")) return;  // AddressSanitizer cannot run under an address-space limit
  // In a child limited to 256 MB: 3^(2^32) needs 850 MB of limbs. With GMP's own allocation
  // functions this aborts (SIGABRT); with the tools' it throws std::bad_alloc.
  auto outcome = [](bool throwing) {
    const pid_t pid = ::fork();
    if (pid == 0) {
      rlimit limit{256L << 20, 256L << 20};
      ::setrlimit(RLIMIT_AS, &limit);
      if (throwing) cubemono::cli::throw_when_gmp_runs_out();
      try {
        mpz_t x;
        mpz_init(x);
        mpz_ui_pow_ui(x, 3, 1UL << 32);
      } catch (const std::bad_alloc&) {
        ::_exit(7);
      }
      ::_exit(0);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    return status;
  };
  const int with = outcome(true), without = outcome(false);
  CHECK(WIFEXITED(with));
  CHECK(WEXITSTATUS(with) == 7);
  CHECK(WIFSIGNALED(without));  // the failure the throwing functions replace
}

TEST_CASE("one rule for blanks in numbers, control characters escaped, unknown options named", "[tools]") {
  const std::string ev = (std::filesystem::temp_directory_path() / ("cubemono_blank_" + std::to_string(::getpid()) + ".txt")).string();
  std::ofstream(ev) << "1.0\n";
  // Blanks around a number are refused for every kind of number, integer, fraction or real.
  expect_usage_error("cubemono spectrum --M ' 4' --Nd 6 --manifolds 2", "' 4'");
  expect_usage_error("cubemono lattice-check --Nd 4 --M ' 1/2'", "' 1/2'");
  expect_usage_error("cubemono oracle --M 1 --Nd 6 --eigenvalues " + ev + " --tolerance ' 1e-3'", "' 1e-3'");
  expect_usage_error("cubemono oracle --M 1 --Nd 6 --eigenvalues " + ev + " --tolerance '1e-3 '", "'1e-3 '");
  expect_usage_error("cubemono continuum --M 1 --Nd ' 6,8,10,12,14'", "' 6'");
  // A newline, a tab or an escape character in a value is spelled out, on one line.
  expect_usage_error("cubemono spectrum --M \"$(printf '4\\n5')\" --Nd 6 --manifolds 2", "'4\\n5'");
  expect_usage_error("cubemono oracle --M 1 --Nd 6 --eigenvalues \"$(printf 'a\\tb\\033[31m')\"", "'a\\tb\\x1b[31m'");
  // An unknown option is named, even where a required one is missing too.
  expect_usage_error("cubemono --bogus", "'--bogus'");
  expect_usage_error("cubemono spectrum --bogus --M 2", "'--bogus'");
  std::filesystem::remove(ev);
}

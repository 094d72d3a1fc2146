// cubemono: the toolkit's command-line front end. Each subcommand parses its options and calls
// the library; nothing here computes.
#include <fstream>
#include <iostream>
#include <sstream>

#include "branching/branching.h"
#include "certificate/certificate.h"
#include "cli.h"
#include "latex/latex.h"
#include "report/report.h"

using namespace cubemono;

namespace {

const char* kUsage =
    "usage: cubemono <command> [options]   (cubemono <command> --help for each)\n"
    "\n"
    "commands:\n"
    "  chartable --group O|2O [--format text|json|latex]   derived character table\n"
    "  branching --M m [--format text|json]                 D^(m/2) into irreps of O or 2O\n"
    "  make-tables [--out DIR] [--Mmax N]                   regenerate Tables I, II, IV (LaTeX)\n"
    "  make-proofs [--out DIR] [--Mmax N]                   write the certificates\n"
    "  check-certificate FILE... [--format text|json]       re-check certificates independently\n";

const CubeGroup& group_named(const std::string& name) {
  return name == "O" ? cached_octahedral() : cached_binary_octahedral();
}

int chartable(const cli::Args& a) {
  if (a.help) {
    std::cout << "usage: cubemono chartable --group O|2O [--format text|json|latex]\n"
                 "Prints the character table derived from the group (Burnside's algorithm) with its checks.\n";
    return 0;
  }
  if (!a.values.count("--group")) throw cli::UsageError("option --group is required");
  std::string group = cli::choice(a, "--group", {"O", "2O"}, "");
  std::string format = cli::choice(a, "--format", {"text", "json", "latex"}, "text");
  const CharacterTable& t = cached_character_table(group_named(group));
  if (format == "json") std::cout << json_character_table(t).dump(1) << "\n";
  else if (format == "latex") std::cout << latex_character_table(t);
  else std::cout << text_character_table(t);
  return is_internally_consistent(t) ? 0 : 1;
}

int branching_command(const cli::Args& a) {
  if (a.help) {
    std::cout << "usage: cubemono branching --M m [--format text|json]\n"
                 "Decomposes D^(m/2) into irreps of O (m even) or 2O (m odd), 0 <= m <= "
              << kMaxMonopole << ".\n";
    return 0;
  }
  long m = cli::integer(a, "--M", 0, kMaxMonopole, 0, true);
  std::string format = cli::choice(a, "--format", {"text", "json"}, "text");
  Branching b = branching(m);
  if (format == "json") std::cout << json_branching(b).dump(1) << "\n";
  else std::cout << text_branching_row(b) << "\n";
  return 0;
}

int make_tables(const cli::Args& a) {
  if (a.help) {
    std::cout << "usage: cubemono make-tables [--out DIR] [--Mmax N]\n"
                 "Writes table1_O_character_table.tex, table2_2O_character_table.tex and\n"
                 "table4_lll_branching.tex (M = 0..N, default 12 as in the paper) into DIR (default tables).\n";
    return 0;
  }
  std::string out = a.values.count("--out") ? a.values.at("--out") : "tables";
  long mmax = cli::integer(a, "--Mmax", 0, 1000, 12, false);
  std::vector<std::pair<std::string, std::string>> files = {
      {"table1_O_character_table.tex", latex_character_table(cached_character_table(cached_octahedral()))},
      {"table2_2O_character_table.tex", latex_character_table(cached_character_table(cached_binary_octahedral()))},
      {"table4_lll_branching.tex", latex_branching_table(branching_table(mmax))}};
  cli::write_files(out, files);
  for (const auto& f : files) std::cout << "wrote " << out << "/" << f.first << "\n";
  return 0;
}

int make_proofs(const cli::Args& a) {
  if (a.help) {
    std::cout << "usage: cubemono make-proofs [--out DIR] [--Mmax N]\n"
                 "Writes one certificate per exact claim into DIR (default proofs); the branching\n"
                 "certificate covers M = 0..N (default "
              << kCertificateBranchingMmax << ").\n";
    return 0;
  }
  std::string out = a.values.count("--out") ? a.values.at("--out") : "proofs";
  long mmax = cli::integer(a, "--Mmax", 0, 10000, kCertificateBranchingMmax, false);
  std::cerr << "make-proofs: building certificates (a few seconds)\n";
  std::vector<std::pair<std::string, std::string>> files;
  for (const auto& [name, c] : make_certificates(mmax)) files.emplace_back(name, serialize_certificate(c));
  cli::write_files(out, files);
  for (const auto& f : files) std::cout << "wrote " << out << "/" << f.first << "\n";
  return 0;
}

int check_certificates(const cli::Args& a) {
  if (a.help || a.positional.empty()) {
    std::cout << "usage: cubemono check-certificate FILE... [--format text|json]\n"
                 "Re-checks each certificate from its stored data through an independent code path.\n"
                 "Exit status: 0 all hold, 1 one fails, 2 a file cannot be read.\n";
    return a.help ? 0 : 2;
  }
  std::string format = cli::choice(a, "--format", {"text", "json"}, "text");
  bool all = true;
  Json report = Json::array();
  for (const std::string& path : a.positional) {
    std::ifstream in(path);
    if (!in) throw cli::UsageError("cannot read certificate '" + path + "'");
    CertificateJson c;
    CertificateVerdict v;
    try {
      c = CertificateJson::parse(in);
      v = check_certificate(c);
    } catch (const std::exception& e) {
      v.passed = false;
      v.lines = {std::string("FAIL not valid JSON: ") + e.what()};
    }
    all = all && v.passed;
    if (format == "json") {
      report.push_back({{"file", path}, {"passed", v.passed}, {"checks", v.lines}});
    } else {
      std::cout << path << ": " << (v.passed ? "PASS" : "FAIL") << "\n";
      for (const std::string& line : v.lines) std::cout << "  " << line << "\n";
    }
  }
  if (format == "json") std::cout << report.dump(1) << "\n";
  return all ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  return cli::run("cubemono", [&]() -> int {
    if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
      std::cout << kUsage;
      return argc < 2 ? 2 : 0;
    }
    std::string cmd = argv[1];
    if (cmd == "chartable") return chartable(cli::parse(argc, argv, 2, {"--group", "--format"}, {}));
    if (cmd == "branching") return branching_command(cli::parse(argc, argv, 2, {"--M", "--format"}, {}));
    if (cmd == "make-tables") return make_tables(cli::parse(argc, argv, 2, {"--out", "--Mmax"}, {}));
    if (cmd == "make-proofs") return make_proofs(cli::parse(argc, argv, 2, {"--out", "--Mmax"}, {}));
    if (cmd == "check-certificate") return check_certificates(cli::parse(argc, argv, 2, {"--format"}, {}));
    throw cli::UsageError("unknown command '" + cmd + "'");
  });
}

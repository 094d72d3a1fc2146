// cubemono: the toolkit's command-line front end. Each subcommand parses its options and calls
// the library; nothing here computes.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include <chrono>

#include "cubemono/group/branching.h"
#include "cubemono/lattice/gauge_rotation.h"
#include "cubemono/output/lattice_export.h"
#include "cubemono/analysis/butterfly.h"
#include "cubemono/analysis/corner_states.h"
#include "cubemono/analysis/oracle.h"
#include "cubemono/spectrum/cross_check.h"
#include "cubemono/output/spectrum_report.h"
#include "cubemono/certify/certificates.h"
#include "cli.h"
#include "cubemono/output/latex.h"
#include "cubemono/output/report.h"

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
    "  check-certificate FILE... [--format text|json]       re-check certificates independently\n"
    "  lattice-check --Nd n --M m [--format text|json]      exact checks of lattice, flux, symmetries\n"
    "  lattice-sweep [--Ndmin a] --Ndmax b --Mmax m          lattice-check over a range\n"
    "  dirac --Nd n [--format text|json]                    the allowed B, derived on the lattice\n"
    "  lattice --Nd n --M m (--export DIR | --sites csv|json) export H, phases, sites, operators\n"
    "  spectrum --M m --Nd n --manifolds k [--hofstadter|--onsite] [--format text|json|csv]\n"
    "           [--cross-check BITS]                        lowest manifolds with irrep labels\n"
    "  oracle --M m --Nd n --eigenvalues FILE [--hofstadter|--onsite] [--tolerance T] [--format text|json]\n"
    "                                                       check another solver's eigenvalues\n"
    "  corners --M m --Nd n --manifolds k [--hofstadter|--onsite] [--radius r] [--format text|json]\n"
    "                                                       corner-localized states against their exact irreps\n"
    "  butterfly (--Nd n [--onsite] | --torus LXxLY) [--Mmin a] --Mmax b [--format csv|json]\n"
    "                                                       whole spectra of the hopping matrix against the flux\n";

// lattice-check and the sweep run the full group law (48^2 operator products): quadratic in
// the work per site, so they stop at a smaller N_d than the lattice itself.
constexpr int kMaxNdChecks = 256;
constexpr long kMaxLatticeM = 1000;
// Table III of the paper: N_d = 18, M = 0..9, the lowest ten manifolds.
constexpr int kTableThreeNd = 18;
constexpr long kTableThreeMmax = 9;
constexpr std::size_t kTableThreeManifolds = 10;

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
                 "Writes table1_O_character_table.tex, table2_2O_character_table.tex, table3_spectrum.tex\n"
                 "(N_d = 18, M = 0..9, ten manifolds, as in the paper) and table4_lll_branching.tex (M = 0..N,\n"
                 "default 12 as in the paper) into DIR (default tables).\n";
    return 0;
  }
  std::string out = a.values.count("--out") ? a.values.at("--out") : "tables";
  long mmax = cli::integer(a, "--Mmax", 0, 1000, 12, false);
  std::vector<long> table_three_M;
  for (long M = 0; M <= kTableThreeMmax; ++M) table_three_M.push_back(M);
  SpectrumOptions table_options;
  table_options.keep_vectors = false;
  std::vector<SpectrumResult> columns =
      lowest_manifolds_for_each(kTableThreeNd, table_three_M, kTableThreeManifolds, table_options);
  for (const SpectrumResult& c : columns)
    if (c.solver.status != SolverStatus::Converged)
      throw std::runtime_error("Table III: the solver did not converge at M = " + std::to_string(c.M));
  std::vector<std::pair<std::string, std::string>> files = {
      {"table1_O_character_table.tex", latex_character_table(cached_character_table(cached_octahedral()))},
      {"table2_2O_character_table.tex", latex_character_table(cached_character_table(cached_binary_octahedral()))},
      {"table3_spectrum.tex", latex_spectrum_table(columns)},
      {"table4_lll_branching.tex", latex_branching_table(branching_table(mmax))}};
  cli::write_files_and_report(out, files);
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
  cli::write_files_and_report(out, files);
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

int lattice_check_command(const cli::Args& a) {
  if (a.help) {
    std::cout << "usage: cubemono lattice-check --Nd n --M m [--format text|json]\n"
                 "Exact checks for the N_d lattice at monopole number m (an integer, or p/q to see the Dirac\n"
                 "condition fail): counts, Euler characteristic, coordination, every plaquette flux,\n"
                 "Hermiticity, total flux, and for integer m the 48 gauge-modified rotations (commutation with\n"
                 "H link by link, relations, group law, fixed-point rule). 2 <= n <= "
              << kMaxNdChecks << ", 0 <= m <= " << kMaxLatticeM << ".\n"
                 "Exit status: 0 all checks hold, 1 one fails, 2 bad input.\n";
    return 0;
  }
  int nd = static_cast<int>(cli::integer(a, "--Nd", 2, kMaxNdChecks, 0, true));
  Rational M = parse_rational(cli::rational_text(a, "--M", 0, kMaxLatticeM, 1000));
  std::string format = cli::choice(a, "--format", {"text", "json"}, "text");
  LatticeCheckReport r = lattice_checks(nd, M);
  if (format == "json") {
    std::cout << Json({{"N_d", nd}, {"M", to_string(M)}, {"checks", r.lines}, {"verdict", r.passed ? "pass" : "fail"}}).dump(1)
              << "\n";
  } else {
    std::cout << "lattice-check N_d = " << nd << ", M = " << to_string(M) << " (B = " << pi_multiple_text(M / 3) << ")\n";
    for (const std::string& line : r.lines) std::cout << line << "\n";
    std::cout << "verdict: " << (r.passed ? "PASS" : "FAIL") << "\n";
  }
  return r.passed ? 0 : 1;
}

int lattice_sweep_command(const cli::Args& a) {
  if (a.help) {
    std::cout << "usage: cubemono lattice-sweep [--Ndmin a] --Ndmax b --Mmax m\n"
                 "Runs lattice-check for every N_d in a..b (default a = 2) and M in 0..m; one line per N_d,\n"
                 "progress on stderr, the total time at the end. Exit 0 only if every check passes.\n";
    return 0;
  }
  int ndmax = static_cast<int>(cli::integer(a, "--Ndmax", 2, kMaxNdChecks, 0, true));
  int ndmin = static_cast<int>(cli::integer(a, "--Ndmin", 2, ndmax, 2, false));
  long mmax = cli::integer(a, "--Mmax", 0, kMaxLatticeM, 0, true);
  auto start = std::chrono::steady_clock::now();
  bool all = true;
  for (int nd = ndmin; nd <= ndmax; ++nd) {
    auto t0 = std::chrono::steady_clock::now();
    std::string failures;
    for (long M = 0; M <= mmax; ++M) {
      LatticeCheckReport r = lattice_checks(nd, Rational(M));
      if (!r.passed) failures += " " + std::to_string(M);
    }
    double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    all = all && failures.empty();
    std::cout << "N_d = " << nd << ": M = 0.." << mmax << (failures.empty() ? " all PASS" : " FAIL at M =" + failures) << " ("
              << dt << " s)\n";
    std::cerr << "lattice-sweep: N_d = " << nd << " done\n";
  }
  double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "verdict: " << (all ? "PASS" : "FAIL") << " (" << total << " s)\n";
  return all ? 0 : 1;
}

int dirac_command(const cli::Args& a) {
  if (a.help) {
    std::cout << "usage: cubemono dirac --Nd n [--format text|json]\n"
                 "Derives the allowed field strengths B on the N_d lattice: with B a free rational multiple of\n"
                 "pi, every plaquette and the belt transition impose d B in 2 pi Z; prints the constraints and\n"
                 "the resulting set.\n";
    return 0;
  }
  int nd = static_cast<int>(cli::integer(a, "--Nd", 2, kMaxNd, 0, true));
  std::string format = cli::choice(a, "--format", {"text", "json"}, "text");
  CubeLattice l = cube_lattice(nd);
  DiracCondition d = derive_dirac_condition(l);
  Rational m_quantum = d.quantum_over_pi * 3;  // B = M pi/3: the allowed M are multiples of this
  if (format == "json") {
    Json constraints = Json::array();
    for (std::size_t k = 0; k < d.constraints.size(); ++k)
      constraints.push_back({{"plaquette", d.constraining_plaquettes[k]},
                             {"where", plaquette_description(l, d.constraining_plaquettes[k])},
                             {"d", to_string(d.constraints[k])}});
    std::cout << Json({{"N_d", nd},
                       {"plaquette_constraints", constraints},
                       {"belt_winding", to_string(d.belt_winding)},
                       {"unconstrained_plaquettes", l.plaquettes.size() - d.constraints.size()},
                       {"allowed_B_over_pi_multiples_of", to_string(d.quantum_over_pi)},
                       {"allowed_M_multiples_of", to_string(m_quantum)}})
                     .dump(1)
              << "\n";
    return 0;
  }
  std::cout << "Dirac quantization on the N_d = " << nd << " lattice, with B a free rational multiple of pi:\n";
  for (std::size_t k = 0; k < d.constraints.size(); ++k)
    std::cout << "  " << plaquette_description(l, d.constraining_plaquettes[k]) << ": sum of phases - B/(N_d-1)^2 = "
              << to_string(d.constraints[k]) << " B, must lie in 2 pi Z\n";
  std::cout << "  belt: Lambda(s=4) - Lambda(s=0) = " << to_string(d.belt_winding) << " B, must lie in 2 pi Z\n";
  std::cout << "  the other " << l.plaquettes.size() - d.constraints.size()
            << " plaquettes carry B/(N_d-1)^2 for every B\n";
  std::cout << "allowed: B in (" << pi_multiple_text(d.quantum_over_pi) << ") Z, i.e. B = M pi/3 with M in "
            << (m_quantum == 1 ? std::string("Z") : "(" + to_string(m_quantum) + ") Z") << "\n";
  return 0;
}

int lattice_command(const cli::Args& a) {
  if (a.help) {
    std::cout << "usage: cubemono lattice --Nd n --M m --export DIR\n"
                 "       cubemono lattice --Nd n --sites csv|json\n"
                 "--export writes hamiltonian.mtx (H = (N_d-1)^2 (D - A_U), Matrix Market, double),\n"
                 "hamiltonian_phases.csv (every entry's phase as an exact rational multiple of pi), sites.csv,\n"
                 "sites.json, symmetry_operators.json (the 48 gauge-modified rotations, exact phases) and\n"
                 "manifest.json into DIR. --sites prints the site table. 2 <= n <= "
              << kMaxNd << "; m an integer in 0.." << kMaxLatticeM << ".\n";
    return 0;
  }
  int nd = static_cast<int>(cli::integer(a, "--Nd", 2, kMaxNd, 0, true));
  if (a.values.count("--sites")) {
    std::string format = cli::choice(a, "--sites", {"csv", "json"}, "csv");
    CubeLattice l = cube_lattice(nd);
    std::cout << (format == "csv" ? site_table_csv(l) : site_table_json(l));
    return 0;
  }
  if (!a.values.count("--export")) throw cli::UsageError("give --export DIR or --sites csv|json");
  long M = cli::integer(a, "--M", 0, kMaxLatticeM, 0, true);
  CubeLattice l = cube_lattice(nd);
  GaugeField f = gauge_field(l, Rational(M));
  std::vector<GaugeRotation> ops = gauge_rotations(f);
  std::string dir = a.values.at("--export");
  std::vector<std::pair<std::string, std::string>> files = lattice_export_files(f, ops);
  cli::write_files_and_report(dir, files);
  return 0;
}

// --hofstadter, --onsite or neither (the continuum H).
HamiltonianKind hamiltonian_option(const cli::Args& a) {
  if (a.flags.count("--hofstadter") && a.flags.count("--onsite"))
    throw cli::UsageError("--hofstadter and --onsite exclude each other");
  if (a.flags.count("--hofstadter")) return HamiltonianKind::Hofstadter;
  if (a.flags.count("--onsite")) return HamiltonianKind::Onsite;
  return HamiltonianKind::Continuum;
}

// --M, --Nd, --manifolds and the Hamiltonian flags of the commands that solve a spectrum.
struct SpectrumRequest {
  long M = 0;
  int nd = 0;
  std::size_t count = 0;
  SpectrumOptions options;
};

SpectrumRequest spectrum_request(const cli::Args& a) {
  SpectrumRequest r;
  r.M = cli::integer(a, "--M", 0, kMaxLatticeM, 0, true);
  r.nd = static_cast<int>(cli::integer(a, "--Nd", 2, kMaxNd, 0, true));
  r.count = static_cast<std::size_t>(cli::integer(a, "--manifolds", 1, 1000000, 0, true));
  r.options.kind = hamiltonian_option(a);
  return r;
}

// The exact field of a request, for the analyses that read the operators after the solve.
GaugeField field_of(int nd, long M) { return gauge_field(std::make_shared<const CubeLattice>(cube_lattice(nd)), Rational(M)); }

int spectrum_command(const cli::Args& a) {
  if (a.help) {
    std::cout << "usage: cubemono spectrum --M m --Nd n --manifolds k [--hofstadter | --onsite]\n"
                 "                         [--format text|json|csv] [--method sectors|full] [--max-basis B]\n"
                 "                         [--cross-check BITS]\n"
                 "The k lowest manifolds of H = (N_d-1)^2 (D - A_U) (or the Hofstadter hopping -A_U, or D - A_U\n"
                 "with --onsite), each with its energy, degeneracy, irrep label of O (m even) or 2O (m odd) from\n"
                 "the traces of the gauge-modified rotations, the bound on those traces, and the residuals.\n"
                 "A manifold whose traces do not decompose into non-negative integers within the bound is\n"
                 "reported as unresolved with its traces. --method full solves the whole matrix instead of the C4\n"
                 "sectors; --max-basis caps the Lanczos basis (memory) per solve.\n"
                 "--cross-check BITS (64..4096) refines every manifold in MPFR at that precision (subspace\n"
                 "inverse iteration, mixed-precision solves) and labels it again there, with its bound, the\n"
                 "energy to 30 digits and the spread of its eigenvalues (about 2^-BITS for a true degeneracy);\n"
                 "it takes seconds per manifold at N_d = 18 (progress on stderr).\n"
                 "0 <= m <= "
              << kMaxLatticeM << ", 2 <= n <= " << kMaxNd
              << ".\n"
                 "Exit status: 0 converged (and every cross-checked label agrees), 1 the solver did not converge\n"
                 "(residuals reached are printed) or a cross-check disagrees, 2 bad\n"
                 "input (including a problem too large for the available memory).\n";
    return 0;
  }
  auto [M, nd, count, options] = spectrum_request(a);
  std::string format = cli::choice(a, "--format", {"text", "json", "csv"}, "text");
  std::string method = cli::choice(a, "--method", {"sectors", "full"}, "sectors");
  options.method = method == "full" ? SolverMethod::Full : SolverMethod::Sectors;
  options.eigen.max_basis = static_cast<std::size_t>(cli::integer(a, "--max-basis", 4, 100000, 0, false));
  const int bits = static_cast<int>(cli::integer(a, "--cross-check", 64, 4096, 0, false));
  // The reports print energies, labels, traces and residuals; only the cross-check reads vectors.
  options.keep_vectors = bits > 0;
  check_spectrum_request(nd, count, options);
  if (nd >= 40)
    std::cerr << "spectrum: N_d = " << nd << ", " << cube_site_count(nd) << " sites: factorizing and iterating\n";
  SpectrumResult s = lowest_manifolds(nd, M, count, options);
  std::vector<CrossCheck> checks;
  if (bits > 0 && s.solver.status == SolverStatus::Converged) {
    GaugeField f = field_of(nd, M);
    CrossCheckOptions cc;
    cc.bits = bits;
    checks = cross_check_labels(s, f, gauge_rotations(f), options.kind, cc, [](std::size_t done, std::size_t total) {
      std::cerr << "spectrum: cross-check " << done << "/" << total << " manifolds\n";
    });
  }
  if (format == "json") {
    nlohmann::ordered_json j = json_spectrum(s);
    if (!checks.empty()) j["cross_check"] = json_cross_check(checks, bits);
    std::cout << j.dump(1) << "\n";
  } else if (format == "csv") {
    std::cout << (checks.empty() ? csv_spectrum(s) : csv_with_cross_check(s, checks));
  } else {
    std::cout << text_spectrum(s);
    if (!checks.empty()) std::cout << text_cross_check(s, checks, bits);
  }
  if (s.solver.status != SolverStatus::Converged) {
    std::cerr << "spectrum: " << solver_status_name(s.solver.status) << ": " << s.solver.message << "\n";
    return 1;
  }
  for (std::size_t i = 0; i < checks.size(); ++i)
    if (!checks[i].agrees) {
      std::cerr << "spectrum: manifold " << i + 1 << ": the cross-check gives " << checks[i].label << ", double precision "
                << s.manifolds[i].label << (checks[i].note.empty() ? "" : " (" + checks[i].note + ")") << "\n";
      return 1;
    }
  return 0;
}

// Numbers separated by blanks, commas or newlines; '#' starts a comment.
std::vector<double> read_eigenvalues(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw cli::UsageError("cannot read eigenvalue file '" + path + "'");
  std::vector<double> values;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    line = line.substr(0, line.find('#'));
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream words(line);
    for (std::string word; words >> word;) {
      char* end = nullptr;
      errno = 0;
      double v = std::strtod(word.c_str(), &end);
      if (end == word.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
        throw cli::UsageError(path + ":" + std::to_string(number) + ": '" + word + "' is not a number");
      values.push_back(v);
    }
  }
  if (values.empty()) throw cli::UsageError("'" + path + "' holds no eigenvalues");
  return values;
}

int oracle_command(const cli::Args& a) {
  if (a.help) {
    std::cout << "usage: cubemono oracle --M m --Nd n --eigenvalues FILE [--hofstadter | --onsite] [--tolerance T]\n"
                 "                       [--format text|json]\n"
                 "Checks the lowest eigenvalues another solver found for the same lattice Hamiltonian (FILE: numbers\n"
                 "separated by blanks, commas or newlines, '#' comments) against cubemono's certified spectrum:\n"
                 "each value is matched to the nearest manifold within T (default 1e-8 ||H||), and every manifold\n"
                 "up to the largest value must be complete. Reports partners missing, ghost copies (extra),\n"
                 "a multiplet cut by the list's end, and values that match no eigenvalue.\n"
                 "Exit status: 0 consistent, 1 inconsistent, 2 bad input (including an ambiguous tolerance).\n";
    return 0;
  }
  long M = cli::integer(a, "--M", 0, kMaxLatticeM, 0, true);
  int nd = static_cast<int>(cli::integer(a, "--Nd", 2, kMaxNd, 0, true));
  std::string format = cli::choice(a, "--format", {"text", "json"}, "text");
  if (!a.values.count("--eigenvalues")) throw cli::UsageError("--eigenvalues FILE is required");
  const HamiltonianKind kind = hamiltonian_option(a);
  double tolerance = 0;
  if (a.values.count("--tolerance")) {
    const std::string& text = a.values.at("--tolerance");
    char* end = nullptr;
    tolerance = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || !(tolerance > 0) || !std::isfinite(tolerance))
      throw cli::UsageError("--tolerance must be a positive number, got '" + text + "'");
  }
  std::vector<double> values = read_eigenvalues(a.values.at("--eigenvalues"));
  OracleReport r = compare_with_spectrum(values, nd, M, kind, tolerance);
  if (format == "json") {
    nlohmann::ordered_json j = json_oracle(r);
    j["M"] = M;
    j["Nd"] = nd;
    j["hamiltonian"] = hamiltonian_kind_name(kind);
    std::cout << j.dump(1) << "\n";
  } else {
    std::cout << "oracle: " << values.size() << " eigenvalues against cubemono's certified spectrum (N_d = " << nd
              << ", M = " << M << ", " << hamiltonian_kind_name(kind) << ")\n"
              << text_oracle(r);
  }
  return r.consistent ? 0 : 1;
}

int corners_command(const cli::Args& a) {
  if (a.help) {
    std::cout << "usage: cubemono corners --M m --Nd n --manifolds k [--hofstadter | --onsite] [--radius r]\n"
                 "                        [--format text|json]\n"
                 "The corner states of Sec. VI. Prints the representation that states localized at the eight\n"
                 "corners must carry, derived exactly from the gauge phases of the rotations at the corners, and\n"
                 "for each of the k lowest manifolds its corner weight (probability within r links of a corner;\n"
                 "default r = round((N_d-1)/5)). Manifolds with at least twice the weight of an even spread are\n"
                 "corner-localized; together they must hold eight states with exactly the predicted irreps.\n"
                 "Example: cubemono corners --Nd 16 --M 24 --manifolds 12 --hofstadter.\n"
                 "Exit status: 0 they match, 1 they do not (or the solver did not converge), 2 bad input.\n";
    return 0;
  }
  auto [M, nd, count, options] = spectrum_request(a);
  std::string format = cli::choice(a, "--format", {"text", "json"}, "text");
  CornerOptions corner;
  corner.radius = static_cast<int>(cli::integer(a, "--radius", 1, kMaxNd, 0, false));
  SpectrumResult s = lowest_manifolds(nd, M, count, options);  // it checks the request first
  if (s.solver.status != SolverStatus::Converged) {
    std::cerr << "corners: " << solver_status_name(s.solver.status) << ": " << s.solver.message << "\n";
    return 1;
  }
  GaugeField f = field_of(nd, M);
  CornerReport r = corner_states(s, f, gauge_rotations(f), corner);
  if (format == "json") {
    std::cout << json_corner_states(s, r).dump(1) << "\n";
  } else {
    std::cout << "corner states, N_d = " << nd << ", M = " << M << ", " << hamiltonian_kind_name(options.kind)
              << " Hamiltonian\n"
              << text_corner_states(s, r);
  }
  return r.matches ? 0 : 1;
}

int butterfly_command(const cli::Args& a) {
  if (a.help) {
    std::cout << "usage: cubemono butterfly (--Nd n [--onsite] | --torus LXxLY) [--Mmin a] --Mmax b [--format csv|json]\n"
                 "The Hofstadter butterfly of the cube (Sec. VI): every eigenvalue of the pure hopping matrix -A_U\n"
                 "(or of D - A_U with --onsite) for M = a..b, i.e. a flux per plaquette of M pi / (3 (N_d-1)^2);\n"
                 "one period is M = 0..6 (N_d-1)^2. Each spectrum is the union of the dense spectra of the\n"
                 "symmetry sectors. --torus LXxLY: the square-lattice torus the paper compares with (22x33 has\n"
                 "the 726 plaquettes of the N_d = 12 cube), flux 2 pi M / (LX LY) per plaquette, dense; one\n"
                 "period is M = 0..LX LY. CSV rows M,flux,energy (flux per plaquette over 2 pi). 2 <= n <= "
              << kMaxButterflyNd << ". Progress on stderr.\n";
    return 0;
  }
  const std::string format = cli::choice(a, "--format", {"csv", "json"}, "csv");
  const bool torus = a.values.count("--torus") > 0;
  if (torus && (a.values.count("--Nd") || a.flags.count("--onsite")))
    throw cli::UsageError("--torus takes neither --Nd nor --onsite");
  int nd = 0, lx = 0, ly = 0;
  long period = 0;
  if (torus) {
    const std::string& text = a.values.at("--torus");
    char* end = nullptr;
    lx = static_cast<int>(std::strtol(text.c_str(), &end, 10));
    if (end == text.c_str() || *end != 'x') throw cli::UsageError("--torus must look like 22x33, got '" + text + "'");
    const char* second = end + 1;
    ly = static_cast<int>(std::strtol(second, &end, 10));
    if (end == second || *end != '\0' || lx < 3 || ly < 3 || lx > 200 || ly > 200)
      throw cli::UsageError("--torus must be LXxLY with sides in 3..200, got '" + text + "'");
    period = static_cast<long>(lx) * ly;
  } else {
    nd = static_cast<int>(cli::integer(a, "--Nd", 2, kMaxButterflyNd, 0, true));
    period = 6L * (nd - 1) * (nd - 1);
  }
  const long mmax = cli::integer(a, "--Mmax", 0, period, 0, true);
  const long mmin = cli::integer(a, "--Mmin", 0, mmax, 0, false);
  const HamiltonianKind kind = a.flags.count("--onsite") ? HamiltonianKind::Onsite : HamiltonianKind::Hofstadter;
  const std::size_t total = static_cast<std::size_t>(mmax - mmin + 1);
  auto progress = [total](std::size_t done, std::size_t) {
    if (total >= 50 && (done % 50 == 0 || done == total)) std::cerr << "butterfly: " << done << "/" << total << " values of M\n";
  };
  std::vector<ButterflyColumn> columns =
      torus ? torus_butterfly(lx, ly, mmin, mmax, progress) : hofstadter_butterfly(nd, mmin, mmax, kind, progress);
  if (format == "json") {
    nlohmann::ordered_json j = json_butterfly(nd, kind, columns);
    if (torus) {
      j.erase("Nd");
      j["torus"] = {lx, ly};
      j["hamiltonian"] = "hofstadter";
    }
    std::cout << j.dump(1) << "\n";
  } else {
    std::cout << csv_butterfly(columns);
  }
  return 0;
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
    if (cmd == "lattice-check") return lattice_check_command(cli::parse(argc, argv, 2, {"--Nd", "--M", "--format"}, {}));
    if (cmd == "lattice-sweep") return lattice_sweep_command(cli::parse(argc, argv, 2, {"--Ndmin", "--Ndmax", "--Mmax"}, {}));
    if (cmd == "dirac") return dirac_command(cli::parse(argc, argv, 2, {"--Nd", "--format"}, {}));
    if (cmd == "lattice") return lattice_command(cli::parse(argc, argv, 2, {"--Nd", "--M", "--export", "--sites"}, {}));
    if (cmd == "spectrum")
      return spectrum_command(cli::parse(argc, argv, 2, {"--M", "--Nd", "--manifolds", "--format", "--method", "--max-basis", "--cross-check"},
                                         {"--hofstadter", "--onsite"}));
    if (cmd == "oracle")
      return oracle_command(cli::parse(argc, argv, 2, {"--M", "--Nd", "--eigenvalues", "--tolerance", "--format"},
                                       {"--hofstadter", "--onsite"}));
    if (cmd == "corners")
      return corners_command(cli::parse(argc, argv, 2, {"--M", "--Nd", "--manifolds", "--radius", "--format"},
                                        {"--hofstadter", "--onsite"}));
    if (cmd == "butterfly")
      return butterfly_command(cli::parse(argc, argv, 2, {"--Nd", "--torus", "--Mmin", "--Mmax", "--format"}, {"--onsite"}));
    throw cli::UsageError("unknown command '" + cmd + "'");
  });
}

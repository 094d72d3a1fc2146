// cubemono: the toolkit's command-line front end. Each subcommand declares its options once
// (name, range or choices, what it excludes; the help is generated from the same declarations),
// calls the library and prints what the output layer rendered. Nothing here computes or formats.
#include <chrono>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>

#include "cli.h"
#include "cubemono/numeric/memory_estimate.h"
#include "cubemono/analysis/butterfly.h"
#include "cubemono/analysis/continuum.h"
#include "cubemono/analysis/corner_states.h"
#include "cubemono/analysis/oracle.h"
#include "cubemono/certify/certificates.h"
#include "cubemono/certify/lll_certificates.h"
#include "cubemono/core/bounded_file.h"
#include "cubemono/core/json_input.h"
#include "cubemono/group/branching.h"
#include "cubemono/lattice/gauge_rotation.h"
#include "cubemono/lattice/lattice_checks.h"
#include "cubemono/output/analysis_report.h"
#include "cubemono/output/claims_file.h"
#include "cubemono/output/command_reports.h"
#include "cubemono/output/continuum_report.h"
#include "cubemono/output/lattice_export.h"
#include "cubemono/output/lattice_report.h"
#include "cubemono/output/latex.h"
#include "cubemono/output/report.h"
#include "cubemono/output/spectrum_report.h"
#include "cubemono/output/vectors_export.h"
#include "cubemono/spectrum/cross_check.h"
#include "eigenvalue_file.h"
#include "figures_command.h"
#include "verify_branching_command.h"

using namespace cubemono;

namespace {

// lattice-check and the sweep run the full group law (48^2 operator products): quadratic in
// the work per site, so they stop at a smaller N_d than the lattice itself.
constexpr int kMaxNdChecks = 256;
constexpr long kMaxLatticeM = 1000;
// Table III of the paper: N_d = 18, M = 0..9, the lowest ten manifolds.
constexpr int kTableThreeNd = 18;
constexpr long kTableThreeMmax = 9;
constexpr std::size_t kTableThreeManifolds = 10;

using Command = std::function<int()>;

void print(const std::string& s) { std::cout << s; }
void print_json(const nlohmann::ordered_json& j) { std::cout << j.dump(1) << "\n"; }

CLI::Option* format_option(CLI::App* sub, std::string& format, const std::vector<std::string>& choices) {
  format = choices.front();
  return sub->add_option("--format", format, "output format")->check(cli::one_of(choices));
}

// --M, --Nd, --manifolds and --hofstadter | --onsite, declared once for the commands that solve.
struct SpectrumRequest {
  long M = 0;
  int nd = 0;
  long count = 0;
  bool hofstadter = false, onsite = false;
  HamiltonianKind kind() const {
    return hofstadter ? HamiltonianKind::Hofstadter : onsite ? HamiltonianKind::Onsite : HamiltonianKind::Continuum;
  }
};
// The options of a request (M, N_d, Hamiltonian), for commands that make them optional.
struct RequestOptions {
  CLI::Option *M = nullptr, *nd = nullptr, *hofstadter = nullptr, *onsite = nullptr;
};
RequestOptions add_spectrum_request(CLI::App* sub, SpectrumRequest& r, bool manifolds = true, bool required = true) {
  RequestOptions o;
  o.M = sub->add_option("--M", r.M, "monopole number m (flux B = m pi/3 per face)")->required(required)->check(cli::integer_in(0, kMaxLatticeM));
  o.nd = sub->add_option("--Nd", r.nd, "grid points per face edge")->required(required)->check(cli::integer_in(2, kMaxNd));
  if (manifolds)
    sub->add_option("--manifolds", r.count, "how many of the lowest manifolds")->required()->check(cli::integer_in(1, 1000000));
  o.hofstadter = sub->add_flag("--hofstadter", r.hofstadter, "the pure hopping matrix -A_U (Sec. VI)");
  o.onsite = sub->add_flag("--onsite", r.onsite, "the hopping matrix with the diagonal restored, D - A_U");
  o.hofstadter->excludes(o.onsite);
  return o;
}

// The exact field of a request, for the analyses that read the operators after the solve.
GaugeField field_of(int nd, long M) { return gauge_field(nd, Rational(M)); }

Command add_verify_branching(CLI::App& app) {
  return cli::verify_branching_command(
      app.add_subcommand("verify-branching", "the exact branching of D^(M/2) for M = 0..N, with every check"));
}

const CubeGroup& group_named(const std::string& name) { return name == "O" ? cached_octahedral() : cached_binary_octahedral(); }

Command add_character_table(CLI::App& app) {
  auto* sub = app.add_subcommand("character-table", "the character table of O or 2O, derived by Burnside's algorithm");
  sub->alias("chartable");
  auto group = std::make_shared<std::string>();
  auto format = std::make_shared<std::string>();
  sub->add_option("--group", *group, "the group")->required()->check(cli::one_of({"O", "2O"}));
  format_option(sub, *format, {"text", "json", "latex"});
  sub->footer("Exit status: 0 the table passes its consistency checks, 1 not, 2 bad input.");
  return [=] {
    const CharacterTable& t = cached_character_table(group_named(*group));
    if (*format == "json") print_json(json_character_table(t));
    else if (*format == "latex") print(latex_character_table(t));
    else print(text_character_table(t));
    return is_internally_consistent(t) ? 0 : 1;
  };
}

Command add_branching(CLI::App& app) {
  auto* sub = app.add_subcommand("branching", "D^(m/2) into irreps of O (m even) or 2O (m odd)");
  auto M = std::make_shared<long>();
  auto format = std::make_shared<std::string>();
  sub->add_option("--M", *M, "monopole number m")->required()->check(cli::integer_in(0, kMaxMonopole));
  format_option(sub, *format, {"text", "json"});
  return [=] {
    Branching b = branching(*M);
    if (*format == "json") print_json(json_branching(b));
    else print(text_branching_row(b) + "\n");
    return 0;
  };
}

Command add_make_tables(CLI::App& app) {
  auto* sub = app.add_subcommand("make-tables", "regenerate the paper's Tables I-IV (LaTeX) into DIR");
  auto out = std::make_shared<std::string>("tables");
  auto mmax = std::make_shared<long>(12);
  sub->add_option("--out", *out, "output directory")->check(cli::non_empty());
  sub->add_option("--Mmax", *mmax, "Table IV covers M = 0..N (12 in the paper)")->check(cli::integer_in(0, 1000));
  sub->footer("Writes table1_O_character_table.tex, table2_2O_character_table.tex, table3_spectrum.tex (N_d = 18,\n"
              "M = 0..9, ten manifolds, as in the paper) and table4_lll_branching.tex, all or none.");
  return [=] {
    std::vector<long> table_three_M;
    for (long M = 0; M <= kTableThreeMmax; ++M) table_three_M.push_back(M);
    SpectrumOptions options;
    options.keep_vectors = false;
    std::vector<SpectrumResult> columns = lowest_manifolds_for_each(kTableThreeNd, table_three_M, kTableThreeManifolds, options);
    for (const SpectrumResult& c : columns)
      if (c.solver.status != SolverStatus::Converged)
        throw std::runtime_error("Table III: the solver did not converge at M = " + std::to_string(c.M));
    const std::vector<std::pair<std::string, std::string>> files = {
        {"table1_O_character_table.tex", latex_character_table(cached_character_table(cached_octahedral()))},
        {"table2_2O_character_table.tex", latex_character_table(cached_character_table(cached_binary_octahedral()))},
        {"table3_spectrum.tex", latex_spectrum_table(columns)},
        {"table4_lll_branching.tex", latex_branching_table(branching_table(*mmax))}};
    cli::write_files(*out, files);
    print(text_wrote(*out, files));
    return 0;
  };
}

Command add_make_certificates(CLI::App& app) {
  auto* sub = app.add_subcommand("make-certificates", "write one certificate per exact claim into DIR");
  sub->alias("make-proofs");
  auto out = std::make_shared<std::string>("proofs");
  auto mmax = std::make_shared<long>(kCertificateBranchingMmax);
  auto lll_mmax = std::make_shared<long>(kLllCertificateMmax);
  sub->add_option("--out", *out, "output directory")->check(cli::non_empty());
  sub->add_option("--Mmax", *mmax, "the branching certificate covers M = 0..N")->check(cli::integer_in(0, 10000));
  sub->add_option("--lll-Mmax", *lll_mmax, "DIR/lowest_landau_level/ covers M = 0..N (default " +
                                               std::to_string(kLllCertificateMmax) + ")")
      ->check(cli::integer_in(0, 200));
  sub->footer("Writes the exact certificates into DIR and the numerical lowest-Landau-level ones (one per M, at the\n"
              "N_d of verify-branching's ladder rule) into DIR/lowest_landau_level/.");
  return [=] {
    std::cerr << "make-certificates: building certificates (a few seconds)\n";
    std::vector<std::pair<std::string, std::string>> files, levels;
    for (const auto& [name, c] : make_certificates(*mmax)) files.emplace_back(name, serialize_certificate(c));
    for (const auto& [name, c] : make_lll_certificates(*lll_mmax)) levels.emplace_back(name, serialize_certificate(c));
    // One write for both folders, so that a failure leaves neither changed.
    std::vector<std::pair<std::string, std::string>> all = files;
    for (const auto& [name, content] : levels) all.emplace_back("lowest_landau_level/" + name, content);
    cli::write_files(*out, all);
    print(text_wrote(*out, files) + text_wrote(*out + "/lowest_landau_level", levels));
    return 0;
  };
}

Command add_check_certificate(CLI::App& app) {
  auto* sub = app.add_subcommand("check-certificate", "re-check certificates through the independent checker");
  auto files = std::make_shared<std::vector<std::string>>();
  auto format = std::make_shared<std::string>();
  auto schema = std::make_shared<std::string>();
  std::string kinds;
  for (const std::string& k : certificate_kinds()) kinds += (kinds.empty() ? "" : ", ") + k;
  sub->add_option("FILE", *files, "certificate files (JSON, regular files of at most 8 MiB, no key twice in an object)")->check(cli::non_empty());
  sub->add_option("--schema", *schema, "print the JSON Schema of a certificate kind and exit (" + kinds + ")")
      ->check(CLI::IsMember(certificate_kinds()));
  format_option(sub, *format, {"text", "json"});
  sub->footer("Each file is first validated against its kind's schema (fields, types, lengths, ranges, indices),\n"
              "then every claim is recomputed. Exit status: 0 all hold, 1 a well-formed certificate's claim fails,\n"
              "2 a file cannot be read, is not JSON or is not a well-formed certificate (the message names the\n"
              "file, the JSON pointer of the first bad value and what was expected there).");
  return [=] {
    if (!schema->empty()) {
      if (!files->empty()) throw cli::UsageError("--schema takes no certificate files");
      print(certificate_schema(*schema).dump(2) + "\n");
      return 0;
    }
    if (files->empty()) throw cli::UsageError("no certificate files given (FILE is required)");
    CertificateResults results;
    for (const std::string& path : *files) {
      const std::string text = read_bounded_file(path, kMaxCertificateBytes, "certificate");
      CertificateJson c;
      try {
        c = parse_json_unique_keys<CertificateJson>(text);
        validate_certificate(c);
      } catch (const MalformedCertificate& e) {
        // Unreadable input is bad input (exit 2), not a refuted claim (exit 1).
        throw cli::UsageError("certificate '" + path + "' is malformed at " + e.what());
      } catch (const std::exception& e) {
        throw cli::UsageError("certificate '" + path + "' is not valid JSON: " + e.what());
      }
      // The numerical certificates are re-derived by the full-matrix path; the exact ones by the
      // independent exact checker. Neither throws.
      results.emplace_back(path, check_certificate(c));
    }
    if (*format == "json") print_json(json_certificate_checks(results));
    else print(text_certificate_checks(results));
    for (const auto& r : results)
      if (!r.second.holds()) return 1;
    return 0;
  };
}

Command add_lattice_check(CLI::App& app) {
  auto* sub = app.add_subcommand("lattice-check", "exact checks of lattice, fluxes and symmetries for one (N_d, m)");
  auto nd = std::make_shared<int>();
  auto M = std::make_shared<std::string>();
  auto format = std::make_shared<std::string>();
  sub->add_option("--Nd", *nd, "grid points per face edge")->required()->check(cli::integer_in(2, kMaxNdChecks));
  sub->add_option("--M", *M, "monopole number: an integer, or p/q to see the Dirac condition fail")
      ->required()
      ->check(cli::rational_in(0, kMaxLatticeM, 1000));
  format_option(sub, *format, {"text", "json"});
  sub->footer("Counts, Euler characteristic, coordination, every plaquette flux, Hermiticity, total flux, and for\n"
              "integer m the 48 gauge-modified rotations (commutation with H link by link, relations, group law,\n"
              "fixed-point rule). Exit status: 0 all checks hold, 1 one fails, 2 bad input.");
  return [=] {
    const Rational m = parse_rational(*M);
    CheckList r = lattice_checks(*nd, m);
    if (*format == "json") print_json(json_lattice_check(*nd, m, r));
    else print(text_lattice_check(*nd, m, r));
    return r.holds() ? 0 : 1;
  };
}

Command add_lattice_sweep(CLI::App& app) {
  auto* sub = app.add_subcommand("lattice-sweep", "lattice-check for every N_d in a..b and M in 0..m");
  auto ndmin = std::make_shared<int>(2);
  auto ndmax = std::make_shared<int>();
  auto mmax = std::make_shared<long>();
  sub->add_option("--Ndmin", *ndmin, "smallest N_d")->check(cli::integer_in(2, kMaxNdChecks));
  sub->add_option("--Ndmax", *ndmax, "largest N_d")->required()->check(cli::integer_in(2, kMaxNdChecks));
  sub->add_option("--Mmax", *mmax, "largest M")->required()->check(cli::integer_in(0, kMaxLatticeM));
  sub->footer("One line per N_d, progress on stderr. Exit 0 only if every check passes.");
  return [=] {
    if (*ndmin > *ndmax)
      throw cli::UsageError("--Ndmin must be at most --Ndmax = " + std::to_string(*ndmax) + ", got " + std::to_string(*ndmin));
    auto start = std::chrono::steady_clock::now();
    bool all = true;
    for (int nd = *ndmin; nd <= *ndmax; ++nd) {
      auto t0 = std::chrono::steady_clock::now();
      std::vector<long> failing;
      for (long M = 0; M <= *mmax; ++M)
        if (!lattice_checks(nd, Rational(M)).holds()) failing.push_back(M);
      all = all && failing.empty();
      print(text_sweep_line(nd, *mmax, failing, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()));
      std::cerr << "lattice-sweep: N_d = " << nd << " done\n";
    }
    print(text_sweep_verdict(all, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()));
    return all ? 0 : 1;
  };
}

Command add_dirac(CLI::App& app) {
  auto* sub = app.add_subcommand("dirac", "the allowed field strengths B, derived on the lattice");
  auto nd = std::make_shared<int>();
  auto format = std::make_shared<std::string>();
  sub->add_option("--Nd", *nd, "grid points per face edge")->required()->check(cli::integer_in(2, kMaxNd));
  format_option(sub, *format, {"text", "json"});
  sub->footer("With B a free rational multiple of pi, every plaquette and the belt transition impose d B in 2 pi Z.");
  return [=] {
    require_memory(estimated_dirac_bytes(*nd), "dirac at N_d = " + std::to_string(*nd));
    CubeLattice l = cube_lattice(*nd);
    DiracCondition d = derive_dirac_condition(l);
    if (*format == "json") print_json(json_dirac(l, d));
    else print(text_dirac(l, d));
    return 0;
  };
}

Command add_lattice(CLI::App& app) {
  auto* sub = app.add_subcommand("lattice", "export H, exact phases, sites and operators, or print the site table");
  auto nd = std::make_shared<int>();
  auto M = std::make_shared<long>(-1);
  auto dir = std::make_shared<std::string>();
  auto sites = std::make_shared<std::string>();
  sub->add_option("--Nd", *nd, "grid points per face edge")->required()->check(cli::integer_in(2, kMaxNd));
  CLI::Option* m = sub->add_option("--M", *M, "monopole number (with --export)")->check(cli::integer_in(0, kMaxLatticeM));
  CLI::Option* e = sub->add_option("--export", *dir, "write hamiltonian.mtx, hamiltonian_phases.csv, sites.csv, sites.json,\n"
                                                      "symmetry_operators.json and manifest.json into DIR")->check(cli::non_empty());
  CLI::Option* s = sub->add_option("--sites", *sites, "print the site table")->check(cli::one_of({"csv", "json"}));
  e->needs(m);
  e->excludes(s);
  s->excludes(m);
  return [=] {
    if (!sites->empty()) {
      CubeLattice l = cube_lattice(*nd);
      print(*sites == "csv" ? site_table_csv(l) : site_table_json(l));
      return 0;
    }
    if (dir->empty()) throw cli::UsageError("give --export DIR or --sites csv|json");
    GaugeField f = field_of(*nd, *M);
    const auto files = lattice_export_files(f, gauge_rotations(f));
    cli::write_files(*dir, files);
    print(text_wrote(*dir, files));
    return 0;
  };
}

Command add_spectrum(CLI::App& app) {
  auto* sub = app.add_subcommand("spectrum", "the lowest manifolds with their irrep labels");
  auto r = std::make_shared<SpectrumRequest>();
  auto format = std::make_shared<std::string>();
  auto method = std::make_shared<std::string>("sectors");
  auto max_basis = std::make_shared<long>(0);
  auto bits = std::make_shared<long>(0);
  add_spectrum_request(sub, *r);
  format_option(sub, *format, {"text", "json", "csv"});
  sub->add_option("--method", *method, "per symmetry sector, or the full matrix")->check(cli::one_of({"sectors", "full"}));
  sub->add_option("--max-basis", *max_basis, "cap on the Lanczos basis per solve (memory)")->check(cli::integer_in(4, 100000));
  sub->add_option("--cross-check", *bits, "refine and relabel every manifold in MPFR at BITS")->check(cli::integer_in(64, 4096));
  auto vectors = std::make_shared<std::string>();
  sub->add_option("--vectors", *vectors, "write each manifold's C4 eigenbasis as .npy, with index.json and sites.csv, into DIR")->check(cli::non_empty());
  sub->footer(
      "The k lowest manifolds of H = (N_d-1)^2 (D - A_U) (or -A_U, or D - A_U), each with its energy, degeneracy,\n"
      "irrep label of O (m even) or 2O (m odd) from the traces of the gauge-modified rotations, the bound on those\n"
      "traces, and the residuals; a manifold whose traces do not decide is reported as unresolved with its traces.\n"
      "--cross-check refines each manifold by subspace inverse iteration in MPFR and labels it again there, with\n"
      "its bound, the energy to 30 digits and the spread of its eigenvalues (progress on stderr).\n"
      "Exit status: 0 converged (and every cross-checked label agrees), 1 the solver did not converge or a\n"
      "cross-check disagrees, 2 bad input (including a problem too large for the available memory).");
  return [=] {
    SpectrumOptions options;
    options.kind = r->kind();
    options.method = *method == "full" ? SolverMethod::Full : SolverMethod::Sectors;
    options.eigen.max_basis = static_cast<std::size_t>(*max_basis);
    // The reports print energies, labels, traces and residuals; only the cross-check reads vectors.
    options.keep_vectors = *bits > 0 || !vectors->empty();
    const std::size_t count = static_cast<std::size_t>(r->count);
    check_spectrum_request(r->nd, count, options);
    if (r->nd >= 40)
      std::cerr << "spectrum: N_d = " << r->nd << ", " << cube_site_count(r->nd) << " sites: factorizing and iterating\n";
    SpectrumResult s = lowest_manifolds(r->nd, r->M, count, options);
    std::vector<CrossCheck> checks;
    if (*bits > 0 && s.solver.status == SolverStatus::Converged) {
      GaugeField f = field_of(r->nd, r->M);
      CrossCheckOptions cc;
      cc.bits = static_cast<int>(*bits);
      checks = cross_check_labels(s, f, gauge_rotations(f), options.kind, cc, [](std::size_t done, std::size_t total) {
        std::cerr << "spectrum: cross-check " << done << "/" << total << " manifolds\n";
      });
    }
    if (!vectors->empty() && s.solver.status == SolverStatus::Converged) {
      const auto files = vectors_export_files(s, field_of(r->nd, r->M));
      cli::write_files(*vectors, files);
      std::cerr << text_wrote(*vectors, files);
    }
    if (*format == "json") print_json(json_spectrum_report(s, checks, static_cast<int>(*bits)));
    else if (*format == "csv") print(csv_spectrum_report(s, checks));
    else print(text_spectrum_report(s, checks, static_cast<int>(*bits)));
    if (s.solver.status != SolverStatus::Converged) {
      std::cerr << "spectrum: " << solver_status_name(s.solver.status) << ": " << s.solver.message << "\n";
      return 1;
    }
    for (std::size_t i = 0; i < checks.size(); ++i)
      if (checks[i].agreement != Verdict::Holds) {
        std::cerr << "spectrum: manifold " << i + 1 << ": the cross-check gives " << label_text(checks[i].label)
                  << ", double precision " << label_text(s.manifolds[i].label) << (checks[i].note.empty() ? "" : " (" + checks[i].note + ")") << "\n";
        return 1;
      }
    return 0;
  };
}

Command add_oracle(CLI::App& app) {
  auto* sub = app.add_subcommand("oracle", "check another solver's eigenvalues, or labelled claims, against the certified spectrum");
  auto r = std::make_shared<SpectrumRequest>();
  auto file = std::make_shared<std::string>();
  auto claims = std::make_shared<std::string>();
  auto tolerance = std::make_shared<double>(0);
  auto format = std::make_shared<std::string>();
  const RequestOptions request = add_spectrum_request(sub, *r, false, false);
  auto* values = sub->add_option("--eigenvalues", *file, "numbers separated by blanks, commas or newlines ('#' comments; at most 64 MiB), or a .npy float64 vector (at most 4 GiB)")->check(cli::non_empty());
  auto* labelled = sub->add_option("--claims", *claims, "labelled manifolds as JSON (M, Nd, hamiltonian, manifolds; README; at most 64 MiB, no key twice in an object, vectors .npy files at most 4 GiB)")->check(cli::non_empty());
  values->excludes(labelled);
  for (CLI::Option* o : {request.M, request.nd, request.hofstadter, request.onsite}) labelled->excludes(o);
  sub->add_option("--tolerance", *tolerance, "matching tolerance (default 1e-8 ||H||)")->check(cli::positive_number());
  format_option(sub, *format, {"text", "json"});
  sub->footer("--eigenvalues (with --Nd, --M): each value is matched to the nearest manifold within the tolerance, and\n"
              "every manifold up to the largest value must be complete. Reports partners missing, ghost copies, a\n"
              "multiplet cut by the list's end, and values that match no eigenvalue.\n"
              "--claims: each claimed manifold's energy, degeneracy and label against the certified ones (and, with\n"
              "its vectors, the label recomputed from them), manifolds claimed by none, and the lowest Landau level\n"
              "against the branching rule.\n"
              "Exit status: 0 consistent, 1 inconsistent or undecided, 2 bad input (including an ambiguous tolerance).");
  return [=] {
    if (!claims->empty()) {
      const ClaimsReport rep = judge_claims(read_claims(*claims), *tolerance);
      if (*format == "json") print_json(json_claims(rep));
      else print(text_claims(rep));
      return rep.verdict() == Verdict::Holds ? 0 : 1;
    }
    if (file->empty()) throw cli::UsageError("oracle: give --eigenvalues FILE (with --Nd and --M) or --claims FILE");
    if (request.M->count() == 0 || request.nd->count() == 0) throw cli::UsageError("oracle: --eigenvalues needs --Nd and --M");
    const std::vector<double> list = cli::read_eigenvalues(*file);
    OracleReport rep = compare_with_spectrum(list, r->nd, r->M, r->kind(), *tolerance);
    if (*format == "json") print_json(json_oracle_report(rep));
    else print(text_oracle_report(rep));
    return rep.consistent() ? 0 : 1;
  };
}

Command add_corners(CLI::App& app) {
  auto* sub = app.add_subcommand("corners", "corner-localized states against their exact irreps (Sec. VI)");
  auto r = std::make_shared<SpectrumRequest>();
  auto radius = std::make_shared<long>(0);
  auto format = std::make_shared<std::string>();
  add_spectrum_request(sub, *r);
  sub->add_option("--radius", *radius, "corner weight within r links (default round((N_d-1)/5))")->check(cli::integer_in(1, kMaxNd));
  format_option(sub, *format, {"text", "json"});
  sub->footer("Manifolds with at least twice the corner weight of an even spread are corner-localized; together\n"
              "they must hold eight states with exactly the predicted irreps.\n"
              "Example: cubemono corners --Nd 16 --M 24 --manifolds 12 --hofstadter.\n"
              "Exit status: 0 they match, 1 they do not (or the solver did not converge), 2 bad input.");
  return [=] {
    SpectrumOptions options;
    options.kind = r->kind();
    SpectrumResult s = lowest_manifolds(r->nd, r->M, static_cast<std::size_t>(r->count), options);
    if (s.solver.status != SolverStatus::Converged) {
      std::cerr << "corners: " << solver_status_name(s.solver.status) << ": " << s.solver.message << "\n";
      return 1;
    }
    GaugeField f = field_of(r->nd, r->M);
    CornerOptions corner;
    corner.radius = static_cast<int>(*radius);
    CornerReport rep = corner_states(s, f, gauge_rotations(f), corner);
    if (*format == "json") print_json(json_corner_states(s, rep));
    else print(text_corners_report(s, rep));
    return rep.verdict == Verdict::Holds ? 0 : 1;
  };
}

Command add_butterfly(CLI::App& app) {
  auto* sub = app.add_subcommand("butterfly", "whole spectra of the hopping matrix against the flux");
  auto nd = std::make_shared<int>(0);
  auto torus = std::make_shared<std::string>();
  auto mmin = std::make_shared<long>(0);
  auto mmax = std::make_shared<long>();
  auto onsite = std::make_shared<bool>(false);
  auto format = std::make_shared<std::string>();
  CLI::Option* n = sub->add_option("--Nd", *nd, "the cube's grid points per face edge")->check(cli::integer_in(2, kMaxButterflyNd));
  CLI::Option* t = sub->add_option("--torus", *torus, "LXxLY: the square-lattice torus instead (sides 3..200)")->check(cli::non_empty());
  CLI::Option* o = sub->add_flag("--onsite", *onsite, "D - A_U instead of -A_U (the cube only)");
  sub->add_option("--Mmin", *mmin, "first M")->check(cli::integer_in(0, LONG_MAX));
  sub->add_option("--Mmax", *mmax, "last M (one period: 6 (N_d-1)^2 on the cube, LX LY on the torus)")
      ->required()
      ->check(cli::integer_in(0, LONG_MAX));
  format_option(sub, *format, {"csv", "json"});
  t->excludes(n)->excludes(o);
  sub->footer("Every eigenvalue for M = a..b, i.e. a flux per plaquette of M pi / (3 (N_d-1)^2) on the cube (the union of\n"
              "the dense spectra of its symmetry sectors) or 2 pi M / (LX LY) on the torus (22x33 has the 726 plaquettes\n"
              "of the N_d = 12 cube). CSV rows M,flux,energy (flux per plaquette over 2 pi). Progress on stderr.");
  return [=] {
    int lx = 0, ly = 0;
    long period = 0;
    if (!torus->empty()) {
      const std::size_t x = torus->find('x');
      std::string a = torus->substr(0, x), b = x == std::string::npos ? "" : torus->substr(x + 1);
      if (x == std::string::npos || !cli::integer_in(3, 200)(a).empty() || !cli::integer_in(3, 200)(b).empty())
        throw cli::UsageError("--torus must be LXxLY with sides in 3..200, got '" + *torus + "'");
      lx = std::stoi(a);
      ly = std::stoi(b);
      period = static_cast<long>(lx) * ly;
    } else {
      if (*nd == 0) throw cli::UsageError("give --Nd n or --torus LXxLY");
      period = 6L * (*nd - 1) * (*nd - 1);
    }
    if (*mmax > period) throw cli::UsageError("--Mmax must be in 0.." + std::to_string(period) + ", got " + std::to_string(*mmax));
    if (*mmin > *mmax) throw cli::UsageError("--Mmin must be in 0.." + std::to_string(*mmax) + ", got " + std::to_string(*mmin));
    const HamiltonianKind kind = *onsite ? HamiltonianKind::Onsite : HamiltonianKind::Hofstadter;
    const std::size_t total = static_cast<std::size_t>(*mmax - *mmin + 1);
    auto progress = [total](std::size_t done, std::size_t) {
      if (total >= 50 && (done % 50 == 0 || done == total)) std::cerr << "butterfly: " << done << "/" << total << " values of M\n";
    };
    const std::vector<ButterflyColumn> columns =
        lx ? torus_butterfly(lx, ly, *mmin, *mmax, progress) : hofstadter_butterfly(*nd, *mmin, *mmax, kind, progress);
    if (*format == "json") print_json(lx ? json_torus_butterfly(lx, ly, columns) : json_butterfly(*nd, kind, columns));
    else print(csv_butterfly(columns));
    return 0;
  };
}

// "17,21,25": strictly ascending N_d values, each checked like --Nd.
std::vector<int> parse_ladder(const std::string& list) {
  std::vector<int> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = list.find(',', start);
    std::string item = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const std::string bad = cli::integer_in(3, kMaxNd)(item);
    if (!bad.empty()) throw cli::UsageError("--Nd: each N_d " + bad);
    out.push_back(std::stoi(item));
    if (out.size() > 1 && out.back() <= out[out.size() - 2])
      throw cli::UsageError("--Nd must be strictly ascending, got '" + list + "'");
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (out.size() < kMinExtrapolationPoints)
    throw cli::UsageError("--Nd needs at least " + std::to_string(kMinExtrapolationPoints) + " values to extrapolate, got '" + list + "'");
  return out;
}

Command add_figures(CLI::App& app) {
  return cli::figures_command(app.add_subcommand("figures", "every figure of the paper (and new ones), data and PNG/PDF, into DIR"));
}

Command add_continuum(CLI::App& app) {
  auto* sub = app.add_subcommand("continuum", "the lowest levels at a ladder of N_d, extrapolated to the continuum");
  auto M = std::make_shared<long>(0);
  auto mmax = std::make_shared<long>(0);
  auto count = std::make_shared<long>(0);
  auto ladder = std::make_shared<std::string>();
  auto tables = std::make_shared<std::string>();
  auto format = std::make_shared<std::string>();
  CLI::Option* one = sub->add_option("--M", *M, "monopole number m")->check(cli::integer_in(0, kMaxLatticeM));
  CLI::Option* many = sub->add_option("--Mmax", *mmax, "every M = 0..N (with --tables: the table of the lowest Landau level)")
                          ->check(cli::integer_in(0, 100));
  one->excludes(many);
  sub->add_option("--manifolds", *count, "levels to follow (default: the lowest Landau level's manifolds and four more)")
      ->check(cli::integer_in(1, 1000));
  sub->add_option("--Nd", *ladder, "comma-separated ascending N_d ladder (default 17,21,25,33,41,49,65,81)")->check(cli::non_empty());
  sub->add_option("--tables", *tables, "with --Mmax: write continuum_lll.tex and continuum_lll.csv into DIR")->check(cli::non_empty());
  format_option(sub, *format, {"text", "json"});
  sub->footer(
      "For each level: its energy at every N_d of the ladder (matched by label and order), the continuum value\n"
      "from least-squares fits in powers of h = 1/(N_d - 1) (h^2 + h^3 + h^4, h^2 log h + ..., or the observed\n"
      "order; the family with the smallest residual), the observed order (from the three finest N_d), and an error\n"
      "bar from the fit and its stability (dropping the coarsest N_d, one term more, the other models the data\n"
      "allows). The same for each splitting inside the lowest Landau level and for its mean minus pi M/3, with a\n"
      "verdict: split, degenerate, or undecided. Error bars are estimates, not bounds. Progress on stderr.\n"
      "Exit status: 0 every quantity extrapolated and a verdict reached, 1 undecided, 2 bad input.");
  return [=] {
    if (one->count() == 0 && many->count() == 0) throw cli::UsageError("continuum: give --M m or --Mmax N");
    if (!tables->empty() && many->count() == 0) throw cli::UsageError("continuum: --tables needs --Mmax");
    ContinuumOptions options;
    if (!ladder->empty()) options.ladder = parse_ladder(*ladder);
    options.manifolds = static_cast<std::size_t>(*count);
    std::vector<long> Ms;
    if (one->count()) Ms.push_back(*M);
    else
      for (long m = 0; m <= *mmax; ++m) Ms.push_back(m);
    std::vector<ContinuumStudy> studies;
    for (long m : Ms) {
      studies.push_back(continuum_limit(m, options, [m](std::size_t done, std::size_t total) {
        std::cerr << "continuum: M = " << m << ": N_d " << done << "/" << total << "\n";
      }));
    }
    if (!tables->empty()) {
      const std::vector<std::pair<std::string, std::string>> files = {{"continuum_lll.tex", latex_continuum_table(studies)},
                                                                      {"continuum_lll.csv", csv_continuum_table(studies)}};
      cli::write_files(*tables, files);
      std::cerr << text_wrote(*tables, files);
    }
    if (*format == "json") {
      if (studies.size() == 1) print_json(json_continuum(studies.front()));
      else {
        nlohmann::ordered_json all = nlohmann::ordered_json::array();
        for (const ContinuumStudy& s : studies) all.push_back(json_continuum(s));
        print_json(all);
      }
    } else {
      for (const ContinuumStudy& s : studies) print(text_continuum(s));
    }
    for (const ContinuumStudy& s : studies) {
      if (s.lll.verdict == "undecided") return 1;
      for (const ContinuumLevel& l : s.levels)
        if (!l.fit.ok) return 1;
    }
    return 0;
  };
}

}  // namespace

// The whole command line; with execute false, only parsed and validated (the option fuzzer,
// tests/fuzz/fuzz_options.cpp, drives it that way).
int cubemono_main(int argc, char** argv, bool execute) {
  CLI::App app("cubemono: exact group theory, lattice gauge fields and certified spectra for Landau levels on the\n"
               "surface of a cube (cubemono <command> --help for each)",
               "cubemono");
  cli::configure(app);
  app.require_subcommand(1);
  app.footer("Exit status: 0 every check holds, 1 a check was refuted, 2 bad input (one line naming the value).");
  std::vector<std::pair<CLI::App*, Command>> commands;
  auto add = [&](Command (*adder)(CLI::App&)) {
    Command c = adder(app);
    commands.emplace_back(app.get_subcommands({}).back(), std::move(c));
  };
  add(add_verify_branching);
  add(add_character_table);
  add(add_branching);
  add(add_make_tables);
  add(add_make_certificates);
  add(add_check_certificate);
  add(add_lattice_check);
  add(add_lattice_sweep);
  add(add_dirac);
  add(add_lattice);
  add(add_spectrum);
  add(add_oracle);
  add(add_corners);
  add(add_butterfly);
  add(add_continuum);
  add(add_figures);
  if (argc < 2) {
    std::cout << app.help();
    return 2;
  }
  const std::string first = argv[1];
  if (!first.empty() && first[0] != '-') {
    bool known = false;
    for (auto& c : commands) known = known || c.first->check_name(first);
    if (!known) {
      std::cerr << "cubemono: unknown command '" << first << "' (see cubemono --help)\n";
      return 2;
    }
  }
  return cli::run(app, argc, argv, [&]() -> int {
    for (auto& [sub, command] : commands)
      if (sub->parsed()) return execute ? command() : 0;
    throw cli::UsageError("no command given");
  });
}

// butterfly and continuum: whole spectra against the flux, and the continuum limit of the lowest levels.
#include "commands/commands.h"

#include <climits>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/run.h"
#include "cubemono/surface/surface_mesh.h"
#include "cubemono/analysis/butterfly.h"
#include "cubemono/analysis/continuum.h"
#include "cubemono/analysis/shards.h"
#include "cubemono/io/shard_file.h"
#include "cubemono/output/analysis_report.h"
#include "cubemono/output/command_reports.h"
#include "cubemono/output/continuum_report.h"
#include "cubemono/output/shard_report.h"

namespace cubemono::cli {

namespace {

// The columns M = a..b, progress on stderr.
std::vector<ButterflyColumn> columns_with_progress(const ButterflyRequest& r, long a, long b) {
  const std::size_t total = static_cast<std::size_t>(b - a + 1);
  return butterfly_columns(r, a, b, [total](std::size_t done, std::size_t) {
    if (total >= 50 && (done % 50 == 0 || done == total)) std::cerr << "butterfly: " << done << "/" << total << " values of M\n";
  });
}

void print_butterfly(const ButterflyRequest& r, const std::string& format, const std::vector<ButterflyColumn>& columns) {
  if (format != "json") return print(csv_butterfly(columns));
  if (r.surface != "cube") print_json(json_surface_butterfly(r.surface, r.nd, columns));
  else if (r.torus.lx) print_json(json_torus_butterfly(r.torus.lx, r.torus.ly, columns));
  else print_json(json_butterfly(r.nd, r.kind, columns));
}

// The continuum's reports of its studies (and, with `tables`, the table files); the exit status.
int print_continuum(const std::vector<ContinuumStudy>& studies, const std::string& format, const std::string& tables) {
  if (!tables.empty()) {
    const std::vector<std::pair<std::string, std::string>> files = {{"continuum_lll.tex", latex_continuum_table(studies)},
                                                                    {"continuum_lll.csv", csv_continuum_table(studies)}};
    write_files(tables, files);
    std::cerr << text_wrote(tables, files);
  }
  if (format == "json") print_json(json_continuum(studies));
  else
    for (const ContinuumStudy& s : studies) print(text_continuum(s));
  return all_decided(studies) ? 0 : 1;
}

// --shard's value as the library's, a usage error naming it otherwise.
Shard shard_option(const std::string& text) {
  try {
    return parse_shard(text);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--shard: ") + e.what());
  }
}

constexpr const char* kShardHelp = "K/N: compute only task K's share of N (0 <= K < N) and print it as a shard file (JSON) for merge-shards";

}  // namespace

Command declare_butterfly(CLI::App& app) {
  auto* sub = app.add_subcommand("butterfly", "whole spectra of the hopping matrix against the flux");
  auto nd = std::make_shared<int>(0);
  auto torus = std::make_shared<std::string>();
  auto mmin = std::make_shared<long>(0);
  auto mmax = std::make_shared<long>();
  auto onsite = std::make_shared<bool>(false);
  auto format = std::make_shared<std::string>();
  // The cube's limit and a surface's site count are check_butterfly_request's (one message for every front end).
  CLI::Option* n = sub->add_option("--Nd", *nd, "grid points per edge (the cube: up to 24; a surface: up to 2500 sites)")->check(integer_in(2, kMaxNd));
  CLI::Option* t = sub->add_option("--torus", *torus, "LXxLY: the square-lattice torus instead (sides 3..200)")->check(non_empty());
  CLI::Option* o = sub->add_flag("--onsite", *onsite, "D - A_U instead of -A_U (the cube only)");
  sub->add_option("--Mmin", *mmin, "first M")->check(integer_in(0, LONG_MAX));
  sub->add_option("--Mmax", *mmax, "last M (one period: 6 (N_d-1)^2 on the cube, LX LY on the torus)")
      ->required()
      ->check(integer_in(0, LONG_MAX));
  auto surface = std::make_shared<std::string>("cube");
  CLI::Option* sf = sub->add_option("--surface", *surface, "cube (default), tetrahedron, octahedron or icosahedron: its triangle mesh's -A_U")
                        ->check(one_of({"cube", "tetrahedron", "octahedron", "icosahedron"}));
  auto shard = std::make_shared<std::string>();
  CLI::Option* fo = format_option(sub, *format, {"csv", "json"});
  CLI::Option* so = sub->add_option("--shard", *shard, kShardHelp)->check(non_empty());
  so->excludes(fo);
  t->excludes(n)->excludes(o);
  sf->excludes(t)->excludes(o);
  sub->footer("Every eigenvalue for M = a..b, i.e. a flux per plaquette of M pi / (3 (N_d-1)^2) on the cube (the union of\n"
              "the dense spectra of its symmetry sectors) or 2 pi M / (LX LY) on the torus (22x33 has the 726 plaquettes\n"
              "of the N_d = 12 cube). CSV rows M,flux,energy (flux per plaquette over 2 pi). Progress on stderr.\n"
              "--surface S: the triangle mesh's pure hopping -A_U, flux 2 pi M / P per small triangle (one period M = 0..P),\n"
              "dense full-matrix spectra up to 2500 sites.\n"
              "--shard K/N: the K-th of N contiguous blocks of a..b only, as a shard file; `cubemono merge-shards` of the N\n"
              "files prints what the whole run prints (README: sweeps over tasks).");
  return [=] {
    ButterflyRequest r;
    r.surface = *surface;
    r.nd = *nd;
    r.kind = *onsite ? HamiltonianKind::Onsite : HamiltonianKind::Hofstadter;
    if (*surface != "cube") {
      if (*nd == 0) throw UsageError("give --Nd n with --surface " + *surface);
      check_butterfly_request(*surface, *nd, *mmin, *mmax);
    } else if (!torus->empty()) {
      r.torus = parse_torus_size(*torus);
      const long period = r.torus.plaquettes();
      if (*mmax > period) throw UsageError("--Mmax: " + range_message(0, period, std::to_string(*mmax)));
      if (*mmin > *mmax) throw UsageError("--Mmin: " + range_message(0, *mmax, std::to_string(*mmin)));
    } else {
      if (*nd == 0) throw UsageError("give --Nd n or --torus LXxLY");
      check_butterfly_request("cube", *nd, *mmin, *mmax);
    }
    if (shard->empty()) {
      print_butterfly(r, *format, columns_with_progress(r, *mmin, *mmax));
      return 0;
    }
    const Shard k = shard_option(*shard);
    const auto block = shard_block(*mmin, *mmax, k);
    const std::vector<ButterflyColumn> columns = block ? columns_with_progress(r, block->first, block->second) : std::vector<ButterflyColumn>();
    print_json(json_butterfly_shard(butterfly_shard_request(r, *mmin, *mmax), k, columns));
    return 0;
  };
}

Command declare_continuum(CLI::App& app) {
  auto* sub = app.add_subcommand("continuum", "the lowest levels at a ladder of N_d, extrapolated to the continuum");
  auto M = std::make_shared<long>(0);
  auto mmax = std::make_shared<long>(0);
  auto count = std::make_shared<long>(0);
  auto ladder = std::make_shared<std::string>();
  auto tables = std::make_shared<std::string>();
  auto format = std::make_shared<std::string>();
  CLI::Option* one = sub->add_option("--M", *M, "monopole number m")->check(integer_in(0, kMaxLatticeM));
  CLI::Option* many = sub->add_option("--Mmax", *mmax, "every M = 0..N (with --tables: the table of the lowest Landau level)")
                          ->check(integer_in(0, 100));
  one->excludes(many);
  sub->add_option("--manifolds", *count, "levels to follow (default: the lowest Landau level's manifolds and four more)")
      ->check(integer_in(1, 1000));
  sub->add_option("--Nd", *ladder, "comma-separated ascending N_d ladder (default 17,21,25,33,41,49,65,81)")->check(non_empty());
  sub->add_option("--tables", *tables, "with --Mmax: write continuum_lll.tex and continuum_lll.csv into DIR")->check(non_empty());
  auto surface = std::make_shared<std::string>("cube");
  sub->add_option("--surface", *surface, "cube (default), tetrahedron, octahedron or icosahedron (its triangle mesh, N_d <= 256)")
      ->check(one_of({"cube", "tetrahedron", "octahedron", "icosahedron"}));
  CLI::Option* fo = format_option(sub, *format, {"text", "json"});
  auto shard = std::make_shared<std::string>();
  CLI::Option* so = sub->add_option("--shard", *shard, kShardHelp)->check(non_empty());
  so->excludes(fo);
  sub->footer(
      "For each level: its energy at every N_d of the ladder (matched by label and order), the continuum value\n"
      "from least-squares fits in powers of h = 1/(N_d - 1) (h^2 + h^3 + h^4, h^2 log h + ..., or the observed\n"
      "order; the family with the smallest residual), the observed order (from the three finest N_d), and an error\n"
      "bar from the fit and its stability (dropping the coarsest N_d, one term more, the other models the data\n"
      "allows). The same for each splitting inside the lowest Landau level and for its mean minus pi M/3, with a\n"
      "conclusion: split, degenerate, or undecided. Error bars are estimates, not bounds. Progress on stderr.\n"
      "--surface: the same on a Platonic surface's triangle mesh (mean minus b = 2 pi M / area, unit edge).\n"
      "Exit status: 0 every quantity extrapolated and a conclusion reached, 1 undecided (also when the solver did not\n"
      "converge at some N_d: the study stops there and says so), 2 bad input.\n"
      "--shard K/N: task K's share of the solves, the (M, N_d) points of the request dealt out by cost (largest\n"
      "first, each to the least loaded task), printed as a shard file; `cubemono merge-shards` of the N files\n"
      "extrapolates and prints what the whole run prints (with --tables there). A shard exits 1 if one of its\n"
      "solves did not converge (the file still has it).");
  return [=] {
    if (one->count() == 0 && many->count() == 0) throw UsageError("continuum: give --M m or --Mmax N");
    if (!tables->empty() && many->count() == 0) throw UsageError("continuum: --tables needs --Mmax");
    ContinuumOptions options;
    if (!ladder->empty()) {
      try {
        options.ladder = parse_nd_ladder(*ladder);
      } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("--Nd: ") + e.what());
      }
    }
    options.manifolds = static_cast<std::size_t>(*count);
    options.surface = *surface;
    if (*surface != "cube" && !tables->empty()) throw UsageError("--tables: the continuum table is the cube's");
    std::vector<long> Ms;
    if (one->count()) Ms.push_back(*M);
    else
      for (long m = 0; m <= *mmax; ++m) Ms.push_back(m);
    if (shard->empty()) {
      const std::vector<ContinuumStudy> studies = continuum_limits(Ms, options, [](long m, std::size_t done, std::size_t total) {
        std::cerr << "continuum: M = " << m << ": N_d " << done << "/" << total << "\n";
      });
      return print_continuum(studies, *format, *tables);
    }
    if (!tables->empty()) throw UsageError("--tables: give it to merge-shards, which has the whole study");
    const Shard k = shard_option(*shard);
    const std::vector<std::pair<long, int>> mine = continuum_shard_points(Ms, options, k);
    std::vector<ContinuumPoint> points;
    bool converged = true;
    for (std::size_t i = 0; i < mine.size(); ++i) {
      const auto [m, nd] = mine[i];
      std::cerr << "continuum: shard " << k.index << "/" << k.count << ": M = " << m << ", N_d = " << nd << " (" << i + 1 << "/"
                << mine.size() << ")\n";
      points.push_back(continuum_point(m, nd, options));
      converged = converged && points.back().spectrum.solver.status == SolverStatus::Converged;
    }
    print_json(json_continuum_shard(continuum_shard_request(options, Ms), k, points));
    return converged ? 0 : 1;
  };
}

namespace {

// The merged sweep's report, as the unsharded command prints it; its exit status.
int merged_report(const ShardedSweep& sweep, const std::string& format, const std::string& tables) {
  if (sweep.command == "butterfly") {
    if (format == "text") throw UsageError("--format text: a butterfly is csv or json");
    if (!tables.empty()) throw UsageError("--tables: the continuum's, not the butterfly's");
    print_butterfly(sweep.butterfly, format.empty() ? "csv" : format, sweep.columns);
    return 0;
  }
  if (format == "csv") throw UsageError("--format csv: a continuum study is text or json");
  const ContinuumOptions& options = sweep.continuum;
  const std::vector<long>& Ms = sweep.Ms;
  if (!tables.empty())
    for (std::size_t i = 0; i < Ms.size(); ++i)
      if (Ms[i] != static_cast<long>(i) || options.surface != "cube")
        throw UsageError("--tables: the shards are not of a cube's study of every M = 0..Mmax");
  std::vector<ContinuumStudy> studies;
  for (std::size_t i = 0; i < Ms.size(); ++i) {
    const std::vector<ContinuumPoint> points(sweep.points.begin() + static_cast<long>(i * options.ladder.size()),
                                             sweep.points.begin() + static_cast<long>((i + 1) * options.ladder.size()));
    studies.push_back(continuum_study(Ms[i], options, points));
  }
  return print_continuum(studies, format.empty() ? "text" : format, tables);
}

}  // namespace

Command declare_merge_shards(CLI::App& app) {
  auto* sub = app.add_subcommand("merge-shards", "merge the shard files of a butterfly or continuum run with --shard");
  auto files = std::make_shared<std::vector<std::string>>();
  auto format = std::make_shared<std::string>();
  auto tables = std::make_shared<std::string>();
  sub->add_option("files", *files, "the N shard files (each at most 1 GiB), in any order")->required()->check(non_empty());
  sub->add_option("--format", *format, "output format: the sweep's (butterfly: csv or json; continuum: text or json)")
      ->check(one_of({"text", "csv", "json"}));
  sub->add_option("--tables", *tables, "continuum with --Mmax: write continuum_lll.tex and continuum_lll.csv into DIR")->check(non_empty());
  sub->footer("Checks that the files are the N shards of one request (the same command and options), each once, and\n"
              "that together they hold every column (butterfly) or every (M, N_d) solve (continuum) exactly once; then\n"
              "prints what the unsharded command prints (the continuum's extrapolations are made here), with its exit\n"
              "status. A missing, repeated or foreign shard is bad input (exit 2), named.");
  return [=] {
    return merged_report(read_shards(*files), *format, *tables);
  };
}

}  // namespace cubemono::cli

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
#include "cubemono/output/analysis_report.h"
#include "cubemono/output/command_reports.h"
#include "cubemono/output/continuum_report.h"

namespace cubemono::cli {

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
  format_option(sub, *format, {"csv", "json"});
  t->excludes(n)->excludes(o);
  sf->excludes(t)->excludes(o);
  sub->footer("Every eigenvalue for M = a..b, i.e. a flux per plaquette of M pi / (3 (N_d-1)^2) on the cube (the union of\n"
              "the dense spectra of its symmetry sectors) or 2 pi M / (LX LY) on the torus (22x33 has the 726 plaquettes\n"
              "of the N_d = 12 cube). CSV rows M,flux,energy (flux per plaquette over 2 pi). Progress on stderr.\n"
              "--surface S: the triangle mesh's pure hopping -A_U, flux 2 pi M / P per small triangle (one period M = 0..P),\n"
              "dense full-matrix spectra up to 2500 sites.");
  return [=] {
    if (*surface != "cube") {
      if (*nd == 0) throw UsageError("give --Nd n with --surface " + *surface);
      check_butterfly_request(*surface, *nd, *mmin, *mmax);
      const std::size_t total = static_cast<std::size_t>(*mmax - *mmin + 1);
      const std::vector<ButterflyColumn> columns = surface_butterfly(*surface, *nd, *mmin, *mmax, [total](std::size_t done, std::size_t) {
        if (total >= 50 && (done % 50 == 0 || done == total)) std::cerr << "butterfly: " << done << "/" << total << " values of M\n";
      });
      if (*format == "json") print_json(json_surface_butterfly(*surface, *nd, columns));
      else print(csv_butterfly(columns));
      return 0;
    }
    TorusSize torus_size;
    long period = 0;
    if (!torus->empty()) {
      torus_size = parse_torus_size(*torus);
      period = torus_size.plaquettes();
      if (*mmax > period) throw UsageError("--Mmax: " + range_message(0, period, std::to_string(*mmax)));
      if (*mmin > *mmax) throw UsageError("--Mmin: " + range_message(0, *mmax, std::to_string(*mmin)));
    } else {
      if (*nd == 0) throw UsageError("give --Nd n or --torus LXxLY");
      check_butterfly_request("cube", *nd, *mmin, *mmax);
    }
    const HamiltonianKind kind = *onsite ? HamiltonianKind::Onsite : HamiltonianKind::Hofstadter;
    const std::size_t total = static_cast<std::size_t>(*mmax - *mmin + 1);
    auto progress = [total](std::size_t done, std::size_t) {
      if (total >= 50 && (done % 50 == 0 || done == total)) std::cerr << "butterfly: " << done << "/" << total << " values of M\n";
    };
    const std::vector<ButterflyColumn> columns =
        torus_size.lx ? torus_butterfly(torus_size.lx, torus_size.ly, *mmin, *mmax, progress) : hofstadter_butterfly(*nd, *mmin, *mmax, kind, progress);
    if (*format == "json") print_json(torus_size.lx ? json_torus_butterfly(torus_size.lx, torus_size.ly, columns) : json_butterfly(*nd, kind, columns));
    else print(csv_butterfly(columns));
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
  format_option(sub, *format, {"text", "json"});
  sub->footer(
      "For each level: its energy at every N_d of the ladder (matched by label and order), the continuum value\n"
      "from least-squares fits in powers of h = 1/(N_d - 1) (h^2 + h^3 + h^4, h^2 log h + ..., or the observed\n"
      "order; the family with the smallest residual), the observed order (from the three finest N_d), and an error\n"
      "bar from the fit and its stability (dropping the coarsest N_d, one term more, the other models the data\n"
      "allows). The same for each splitting inside the lowest Landau level and for its mean minus pi M/3, with a\n"
      "conclusion: split, degenerate, or undecided. Error bars are estimates, not bounds. Progress on stderr.\n"
      "--surface: the same on a Platonic surface's triangle mesh (mean minus b = 2 pi M / area, unit edge).\n"
      "Exit status: 0 every quantity extrapolated and a conclusion reached, 1 undecided (also when the solver did not\n"
      "converge at some N_d: the study stops there and says so), 2 bad input.");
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
    const std::vector<ContinuumStudy> studies = continuum_limits(Ms, options, [](long m, std::size_t done, std::size_t total) {
      std::cerr << "continuum: M = " << m << ": N_d " << done << "/" << total << "\n";
    });
    if (!tables->empty()) {
      const std::vector<std::pair<std::string, std::string>> files = {{"continuum_lll.tex", latex_continuum_table(studies)},
                                                                      {"continuum_lll.csv", csv_continuum_table(studies)}};
      write_files(*tables, files);
      std::cerr << text_wrote(*tables, files);
    }
    if (*format == "json") print_json(json_continuum(studies));
    else
      for (const ContinuumStudy& s : studies) print(text_continuum(s));
    return all_decided(studies) ? 0 : 1;
  };
}

}  // namespace cubemono::cli

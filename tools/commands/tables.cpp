// make-tables: the paper's Tables I-IV as LaTeX, written all or none.
#include "commands/commands.h"

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/run.h"
#include "cubemono/output/command_reports.h"
#include "cubemono/output/latex.h"
#include "cubemono/output/latex_polyhedral.h"
#include "cubemono/spectrum/spectrum.h"
#include "cubemono/spectrum/surface_spectrum.h"

namespace cubemono::cli {

Command declare_make_tables(CLI::App& app) {
  auto* sub = app.add_subcommand("make-tables", "regenerate the paper's Tables I-IV (LaTeX) into DIR");
  auto out = std::make_shared<std::string>("tables");
  auto mmax = std::make_shared<long>(12);
  sub->add_option("--out", *out, "output directory")->check(non_empty());
  sub->add_option("--Mmax", *mmax, "Table IV covers M = 0..N (12 in the paper)")->check(integer_in(0, 1000));
  auto surfaces_flag = std::make_shared<bool>(false);
  sub->add_flag("--surfaces", *surfaces_flag, "also the analogue of Table III on the tetrahedron, octahedron and icosahedron (about 10 s)");
  sub->footer("Writes table1_O_character_table.tex, table2_2O_character_table.tex, table3_spectrum.tex (N_d = 18,\n"
              "M = 0..9, ten manifolds, as in the paper) and table4_lll_branching.tex, and the tables of the other\n"
              "polyhedral groups: polyhedral_{T,2T,I,2I}_character_table.tex and polyhedral_{T,I}_branching.tex\n"
              "(M = 0..30), all or none. --surfaces adds surface_{tetrahedron,octahedron,icosahedron}_spectrum.tex\n"
              "(N_d = 19 points per edge, M = 0..9, ten manifolds each), in the same all-or-none write.\n"
              "Exit status: 0 written, 1 the solver did not converge for Table III (nothing written), 2 bad input.");
  return [=] {
    const std::vector<SpectrumResult> table_three = table_three_spectra();
    const Check converged = spectra_converged(table_three);
    if (!converged.holds()) {
      std::cerr << "make-tables: Table III: " << converged.detail << "; nothing was written\n";
      return 1;
    }
    auto files = paper_table_files(table_three, *mmax);
    for (auto& f : polyhedral_table_files()) files.push_back(std::move(f));
    std::vector<std::vector<SurfaceSpectrum>> surfaces;
    for (const char* surface : {"tetrahedron", "octahedron", "icosahedron"}) {
      if (!*surfaces_flag) break;
      std::cerr << "make-tables: the " << surface << "'s spectrum table (N_d = " << kSurfaceTableNd << ", M = 0..9)\n";
      surfaces.push_back(surface_table_spectra(surface));
      for (const SurfaceSpectrum& s : surfaces.back())
        if (s.solver.status != SolverStatus::Converged || !s.checks.holds()) {
          std::cerr << "make-tables: the " << surface << " at M = " << s.M << " did not converge or failed a check; nothing was written\n";
          return 1;
        }
    }
    for (auto& f : surface_table_files(surfaces)) files.push_back(std::move(f));
    write_files(*out, files);
    print(text_wrote(*out, files));
    return 0;
  };
}

}  // namespace cubemono::cli

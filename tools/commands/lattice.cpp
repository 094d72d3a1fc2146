// lattice-check, lattice-sweep, dirac and lattice: the exact lattice, its fluxes and symmetries.
#include "commands/commands.h"

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/run.h"
#include "cubemono/lattice/gauge_field.h"
#include "cubemono/lattice/gauge_rotation.h"
#include "cubemono/lattice/lattice_checks.h"
#include "cubemono/numeric/memory_estimate.h"
#include "cubemono/output/command_reports.h"
#include "cubemono/output/lattice_export.h"
#include "cubemono/output/lattice_report.h"
#include "cubemono/output/surface_export.h"
#include "cubemono/surface/surface_group.h"
#include "cubemono/surface/surface_rotation.h"
#include "cubemono/surface/surface_gauge_field.h"
#include "cubemono/surface/surface_lattice_checks.h"
#include "cubemono/surface/surface_mesh.h"

namespace cubemono::cli {

// lattice-check and the sweep run the full group law (48^2 operator products): quadratic in
// the work per site, so they stop at a smaller N_d than the lattice itself.
constexpr int kMaxNdChecks = 256;

Command declare_lattice_check(CLI::App& app) {
  auto* sub = app.add_subcommand("lattice-check", "exact checks of lattice, fluxes and symmetries for one (N_d, m)");
  auto nd = std::make_shared<int>();
  auto M = std::make_shared<std::string>();
  auto format = std::make_shared<std::string>();
  sub->add_option("--Nd", *nd, "grid points per face edge")->required()->check(integer_in(2, kMaxNdChecks));
  sub->add_option("--M", *M, "monopole number: an integer, or p/q to see the Dirac condition fail")
      ->required()
      ->check(rational_in(0, kMaxLatticeM, 1000));
  auto surface = std::make_shared<std::string>("cube");
  sub->add_option("--surface", *surface, "cube (default), tetrahedron, octahedron or icosahedron (its triangle mesh)")
      ->check(one_of({"cube", "tetrahedron", "octahedron", "icosahedron"}));
  format_option(sub, *format, {"text", "json"});
  sub->footer("Counts, Euler characteristic, coordination, every plaquette flux, Hermiticity, total flux, and for\n"
              "integer m the 48 gauge-modified rotations (commutation with H link by link, relations, group law,\n"
              "fixed-point rule). --surface S: the mesh, every small triangle's flux 2 pi m / P (a fractional m fails at\n"
              "the root plaquette), the spanning tree, and for integer m the operators of 2T, 2O or 2I (commutation, group\n"
              "law, U(-1) = (-1)^m, the vertex rule). Exit status: 0 all checks hold, 1 one fails, 2 bad input.");
  return [=] {
    const Rational m = parse_rational(*M);
    if (*surface != "cube") {
      const CheckList r = surface_lattice_checks(*surface, m, *nd);
      if (*format == "json") print_json(json_surface_lattice_check(*surface, m, *nd, r));
      else print(text_surface_lattice_check(*surface, m, *nd, r));
      return r.holds() ? 0 : 1;
    }
    CheckList r = lattice_checks(m, *nd);
    if (*format == "json") print_json(json_lattice_check(m, *nd, r));
    else print(text_lattice_check(m, *nd, r));
    return r.holds() ? 0 : 1;
  };
}

Command declare_lattice_sweep(CLI::App& app) {
  auto* sub = app.add_subcommand("lattice-sweep", "lattice-check for every N_d in a..b and M in 0..m");
  auto ndmin = std::make_shared<int>(2);
  auto ndmax = std::make_shared<int>();
  auto mmax = std::make_shared<long>();
  sub->add_option("--Ndmin", *ndmin, "smallest N_d")->check(integer_in(2, kMaxNdChecks));
  sub->add_option("--Ndmax", *ndmax, "largest N_d")->required()->check(integer_in(2, kMaxNdChecks));
  sub->add_option("--Mmax", *mmax, "largest M")->required()->check(integer_in(0, kMaxLatticeM));
  auto surface = std::make_shared<std::string>("cube");
  sub->add_option("--surface", *surface, "cube (default), tetrahedron, octahedron or icosahedron (lattice-check --surface for each)")
      ->check(one_of({"cube", "tetrahedron", "octahedron", "icosahedron"}));
  sub->footer("One line per N_d, progress on stderr. Exit 0 only if every check passes.");
  return [=] {
    if (*ndmin > *ndmax)
      throw UsageError("--Ndmin must be at most --Ndmax = " + std::to_string(*ndmax) + ", got " + std::to_string(*ndmin));
    const auto done = [&](const SweepRow& row) {
      print(text_sweep_line(row, *mmax));
      std::cout.flush();
      std::cerr << "lattice-sweep: N_d = " << row.nd << " done\n";
    };
    const std::string name = *surface;
    const std::vector<SweepRow> rows =
        name == "cube" ? lattice_sweep(*ndmin, *ndmax, *mmax, done)
                       : checks_sweep(*ndmin, *ndmax, *mmax, [&](int nd, const Rational& M) { return surface_lattice_checks(name, M, nd); }, done);
    print(text_sweep_verdict(rows));
    return sweep_verdict(rows) == Verdict::Holds ? 0 : 1;
  };
}

Command declare_dirac(CLI::App& app) {
  auto* sub = app.add_subcommand("dirac", "the allowed field strengths B, derived on the lattice");
  auto nd = std::make_shared<int>();
  auto format = std::make_shared<std::string>();
  sub->add_option("--Nd", *nd, "grid points per face edge")->required()->check(integer_in(2, kMaxNd));
  auto surface = std::make_shared<std::string>("cube");
  sub->add_option("--surface", *surface, "cube (default), tetrahedron, octahedron or icosahedron (its triangle mesh, N_d <= 256)")
      ->check(one_of({"cube", "tetrahedron", "octahedron", "icosahedron"}));
  format_option(sub, *format, {"text", "json"});
  sub->footer("With B a free rational multiple of pi, every plaquette and the belt transition impose d B in 2 pi Z.\n"
              "--surface S: the oriented sums of all small triangles cancel on every link, so P Phi = 2 pi M in 2 pi Z.");
  return [=] {
    if (*surface != "cube") {
      if (*nd > kMaxSurfaceNd) throw UsageError("--Nd " + std::to_string(*nd) + ": the surface meshes take N_d up to " + std::to_string(kMaxSurfaceNd));
      const SurfaceDiracCondition d = derive_surface_dirac_condition(surface_mesh(cached_platonic_solid(*surface), *nd));
      if (*format == "json") print_json(json_surface_dirac(*surface, *nd, d));
      else print(text_surface_dirac(*surface, *nd, d));
      return d.incidence_cancels ? 0 : 1;
    }
    require_memory(estimated_dirac_bytes(*nd), "dirac at N_d = " + std::to_string(*nd));
    CubeLattice l = cube_lattice(*nd);
    DiracCondition d = derive_dirac_condition(l);
    if (*format == "json") print_json(json_dirac(l, d));
    else print(text_dirac(l, d));
    return 0;
  };
}

Command declare_lattice(CLI::App& app) {
  auto* sub = app.add_subcommand("lattice", "export H, exact phases, sites and operators, or print the site table");
  auto nd = std::make_shared<int>();
  auto M = std::make_shared<long>(-1);
  auto dir = std::make_shared<std::string>();
  auto sites = std::make_shared<std::string>();
  sub->add_option("--Nd", *nd, "grid points per face edge")->required()->check(integer_in(2, kMaxNd));
  CLI::Option* m = sub->add_option("--M", *M, "monopole number (with --export)")->check(integer_in(0, kMaxLatticeM));
  CLI::Option* e = sub->add_option("--export", *dir, "write hamiltonian.mtx, hamiltonian_phases.csv, sites.csv, sites.json,\n"
                                                      "symmetry_operators.json and manifest.json into DIR")->check(non_empty());
  CLI::Option* s = sub->add_option("--sites", *sites, "print the site table")->check(one_of({"csv", "json"}));
  auto surface = std::make_shared<std::string>("cube");
  sub->add_option("--surface", *surface, "cube (default), tetrahedron, octahedron or icosahedron (its triangle mesh, N_d <= 256)")
      ->check(one_of({"cube", "tetrahedron", "octahedron", "icosahedron"}));
  e->needs(m);
  e->excludes(s);
  s->excludes(m);
  sub->footer("--surface S --export DIR writes hamiltonian.mtx (the cotangent Laplacian), hamiltonian_phases.csv (exact\n"
              "phases and the triangle counts of its weights), sites.csv (exact keys, positions), triangles.csv,\n"
              "symmetry_operators.json (2T, 2O or 2I) and manifest.json; --surface S --sites csv prints its site table.");
  return [=] {
    if (*surface != "cube") {
      if (*nd > kMaxSurfaceNd) throw UsageError("--Nd " + std::to_string(*nd) + ": the surface meshes take N_d up to " + std::to_string(kMaxSurfaceNd));
      const auto mesh = std::make_shared<const SurfaceMesh>(surface_mesh(cached_platonic_solid(*surface), *nd));
      if (!sites->empty()) {
        if (*sites != "csv") throw UsageError("--sites " + *sites + ": the surfaces' site table is csv");
        print(surface_site_table_csv(*mesh));
        return 0;
      }
      if (dir->empty()) throw UsageError("give --export DIR or --sites csv");
      const SurfaceGaugeField f = surface_gauge_field(mesh, make_rational(*M));
      const SurfaceGroup g = surface_group(*mesh->solid);
      const auto files = surface_lattice_export_files(f, g, surface_rotations(f, g));
      write_files(*dir, files);
      print(text_wrote(*dir, files));
      return 0;
    }
    if (!sites->empty()) {
      CubeLattice l = cube_lattice(*nd);
      print(*sites == "csv" ? site_table_csv(l) : site_table_json(l));
      return 0;
    }
    if (dir->empty()) throw UsageError("give --export DIR or --sites csv|json");
    GaugeField f = gauge_field(*M, *nd);
    const auto files = lattice_export_files(f, gauge_rotations(f));
    write_files(*dir, files);
    print(text_wrote(*dir, files));
    return 0;
  };
}

}  // namespace cubemono::cli

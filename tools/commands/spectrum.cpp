// spectrum, oracle and corners: the certified lowest manifolds, checked against others and against the exact irreps.
#include "commands/commands.h"

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/run.h"
#include "cubemono/io/npy.h"
#include "cubemono/analysis/claims.h"
#include "cubemono/analysis/corner_states.h"
#include "cubemono/analysis/oracle.h"
#include "cubemono/analysis/surface_figure_studies.h"
#include "cubemono/io/claims_file.h"
#include "cubemono/io/eigenvalue_file.h"
#include "cubemono/lattice/gauge_field.h"
#include "cubemono/output/analysis_report.h"
#include "cubemono/output/command_reports.h"
#include "cubemono/output/spectrum_report.h"
#include "cubemono/output/surface_report.h"
#include "cubemono/spectrum/surface_spectrum.h"
#include "cubemono/surface/surface_mesh.h"
#include "cubemono/output/vectors_export.h"
#include "cubemono/spectrum/cross_check.h"
#include "cubemono/spectrum/spectrum.h"
#if defined(CUBEMONO_HAVE_SLEPC)
#include <dlfcn.h>

#include <filesystem>
#include <stdexcept>

#include "cubemono/numeric/slepc_backend.h"
#endif

namespace cubemono::cli {

namespace {

// --method's value (checked by one_of) as the library's.
SolverMethod solver_method(const std::string& name) {
  return name == "full" ? SolverMethod::Full : name == "rows" ? SolverMethod::Rows : SolverMethod::Sectors;
}

// --backend slepc: the process's SLEPc session (MPI started), or the reason this build has none.
std::shared_ptr<const ExternalEigensolver> slepc_backend(int* rank) {
#if defined(CUBEMONO_HAVE_SLEPC)
  // The plug-in: $CUBEMONO_SLEPC_PLUGIN, else beside the installed executable, else the build
  // tree's. RTLD_GLOBAL: Open MPI's own components, which it opens in turn, resolve against libmpi.
  std::vector<std::filesystem::path> places;
  if (const char* env = std::getenv("CUBEMONO_SLEPC_PLUGIN"); env && *env) places.emplace_back(env);
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) places.push_back((self.parent_path() / CUBEMONO_SLEPC_PLUGIN_RELATIVE).lexically_normal());
  places.emplace_back(CUBEMONO_SLEPC_PLUGIN_BUILD);
  void* handle = nullptr;
  std::string why = "not found at";
  for (const auto& place : places) {
    if (!std::filesystem::exists(place, ec)) {
      why += " " + place.string();
      continue;
    }
    handle = dlopen(place.c_str(), RTLD_NOW | RTLD_GLOBAL);
    if (handle) break;
    why = place.string() + ": " + dlerror();
    break;
  }
  if (!handle) throw std::runtime_error("--backend slepc: cannot open the SLEPc plug-in libcubemono_slepc.so (" + why + ")");
  // Never closed: the session it makes lives until the process ends.
  const auto entry = reinterpret_cast<decltype(&cubemono_slepc_session)>(dlsym(handle, "cubemono_slepc_session"));
  if (!entry) throw std::runtime_error("--backend slepc: the plug-in has no cubemono_slepc_session");
  std::shared_ptr<const ExternalEigensolver> session;
  std::string error;
  if (entry(&session, rank, &error) != 0) throw std::runtime_error(error);
  return session;
#else
  (void)rank;
  throw UsageError("--backend slepc: this build has no SLEPc backend (tools/install-deps.sh installs "
                   "libslepc-complex3.18-dev; CMake finds it with -DCUBEMONO_SLEPC=AUTO or ON)");
#endif
}

}  // namespace

Command declare_spectrum(CLI::App& app) {
  auto* sub = app.add_subcommand("spectrum", "the lowest manifolds with their irrep labels");
  auto r = std::make_shared<SpectrumRequest>();
  auto format = std::make_shared<std::string>();
  auto method = std::make_shared<std::string>("sectors");
  auto max_basis = std::make_shared<long>(0);
  auto bits = std::make_shared<long>(0);
  auto surface = std::make_shared<std::string>("cube");
  add_spectrum_request(sub, *r);
  sub->add_option("--surface", *surface, "cube (default: the paper's lattice), tetrahedron, octahedron or icosahedron (triangle meshes)")
      ->check(one_of({"cube", "tetrahedron", "octahedron", "icosahedron"}));
  format_option(sub, *format, {"text", "json", "csv"});
  sub->add_option("--method", *method,
                  "sectors (the fastest): on the cube each irrep once, T1 and T2 in sectors of C4 and U_x and the others "
                  "in their irrep rows for even M (0.42 N states), by C4 and U_x for odd M; on a surface by a vertex "
                  "rotation. rows: one row of each irrep (denser factors). full: the whole matrix")
      ->check(one_of({"sectors", "rows", "full"}));
  auto backend = std::make_shared<std::string>("native");
  sub->add_option("--backend", *backend,
                  "native: cubemono's certified shift-invert Lanczos; slepc: SLEPc Krylov-Schur with MUMPS over the "
                  "MPI ranks of mpirun (its Sylvester count without a backward-error bound)")
      ->check(one_of({"native", "slepc"}));
  sub->add_option("--max-basis", *max_basis, "cap on the Lanczos basis per solve (memory)")->check(integer_in(4, 100000));
  sub->add_option("--cross-check", *bits, "refine and relabel every manifold in MPFR at BITS")->check(integer_in(kMinCrossCheckBits, kMaxCrossCheckBits));
  auto vectors = std::make_shared<std::string>();
  sub->add_option("--vectors", *vectors, "write each manifold's C4 eigenbasis as .npy, with index.json and sites.csv, into DIR")->check(non_empty());
  sub->footer(
      "The k lowest manifolds of H = (N_d-1)^2 (D - A_U) (or -A_U, or D - A_U), each with its energy, degeneracy,\n"
      "irrep label of O (m even) or 2O (m odd) from the traces of the gauge-modified rotations, the bound on those\n"
      "traces, and the residuals; a manifold whose traces do not decide is reported as unresolved with its traces.\n"
      "--cross-check refines each manifold by subspace inverse iteration in MPFR and labels it again there, with\n"
      "its bound, the energy to 30 digits and the spread of its eigenvalues (progress on stderr).\n"
      "--surface tetrahedron|octahedron|icosahedron: the unit-edge solid meshed with N_d points per edge into\n"
      "equilateral triangles, the cotangent Laplacian of an exact tree/co-tree field (b = 2 pi m / area), labels by\n"
      "T, O, I (m even) or 2T, 2O, 2I (m odd) from the exact gauge-modified rotations; N_d up to 256; solved per\n"
      "eigenspace of the rotation about a vertex (mirrored pairs once; --method full: the whole matrix), with\n"
      "--cross-check; no --vectors or hopping Hamiltonians yet.\n"
      "--backend slepc (the cube; run under mpirun -n R, or srun): each sector's solve is distributed over the\n"
      "ranks (SLEPc Krylov-Schur, shift-and-invert, MUMPS LU; PETSC_OPTIONS applies); every rank builds H and\n"
      "the sectors, rank 0 writes the report. Sylvester's count is made by MUMPS's real LDL^T of the 2N real\n"
      "embedding of H - tau, without the native solver's backward-error bound (the report says so).\n"
      "Exit status: 0 converged (and every cross-checked label agrees), 1 the solver did not converge or a\n"
      "cross-check disagrees, 2 bad input (including a problem too large for the available memory).");
  return [=] {
    if (*surface != "cube") {
      for (const char* o : {"--hofstadter", "--onsite", "--vectors", "--max-basis", "--backend"})
        if (sub->count(o) > 0) throw UsageError(std::string(o) + ": not available with --surface " + *surface + " (the cube's lattice only)");
      if (r->nd > kMaxSurfaceNd)
        throw UsageError("--Nd " + std::to_string(r->nd) + ": the surface meshes take N_d up to " + std::to_string(kMaxSurfaceNd));
      if (r->nd >= 60) std::cerr << "spectrum: the " << *surface << " at N_d = " << r->nd << ": factorizing and iterating\n";
      const CheckedSurfaceSpectrum c = cross_checked_surface_spectrum(
          *surface, r->M, r->nd, static_cast<std::size_t>(r->count), static_cast<int>(*bits),
          [](std::size_t done, std::size_t total) { std::cerr << "spectrum: cross-check " << done << "/" << total << " manifolds\n"; },
          solver_method(*method));
      const SurfaceSpectrum& s = c.spectrum;
      if (*format == "json") print_json(json_surface_spectrum(s, c.cross_checks, c.bits));
      else if (*format == "csv") print(csv_surface_spectrum(s, c.cross_checks));
      else print(text_surface_spectrum(s, c.cross_checks, c.bits));
      const Check outcome = c.outcome();
      if (!outcome.holds()) std::cerr << "spectrum: " << outcome.detail << "\n";
      return outcome.holds() ? 0 : 1;
    }
    SpectrumOptions options;
    options.kind = r->kind();
    options.method = solver_method(*method);
    options.eigen.max_basis = static_cast<std::size_t>(*max_basis);
    int rank = 0;  // only rank 0 of an MPI run reports and writes
    if (*backend == "slepc") options.eigen.external = slepc_backend(&rank);
    // The reports print energies, labels, traces and residuals; only the cross-check (which sets it
    // itself) and the export read vectors.
    options.keep_vectors = !vectors->empty();
    const std::size_t count = static_cast<std::size_t>(r->count);
    check_spectrum_request(r->nd, count, options);
    if (r->nd >= 40 && rank == 0)
      std::cerr << "spectrum: N_d = " << r->nd << ", " << cube_site_count(r->nd) << " sites: factorizing and iterating\n";
    const CheckedSpectrum c = cross_checked_spectrum(r->M, r->nd, count, options, static_cast<int>(*bits), [rank](std::size_t done, std::size_t total) {
      if (rank == 0) std::cerr << "spectrum: cross-check " << done << "/" << total << " manifolds\n";
    });
    const SpectrumResult& s = c.spectrum;
    if (rank != 0) return c.outcome().holds() ? 0 : 1;  // the same result as rank 0's, reported there
    if (!vectors->empty() && s.solver.status == SolverStatus::Converged) {
      const auto files = vectors_export_files(s, gauge_field(r->M, r->nd));
      write_files(*vectors, files);
      std::cerr << text_wrote(*vectors, files);
    }
    if (*format == "json") print_json(json_spectrum_report(s, c.cross_checks, c.bits));
    else if (*format == "csv") print(csv_spectrum_report(s, c.cross_checks));
    else print(text_spectrum_report(s, c.cross_checks, c.bits));
    const Check outcome = c.outcome();
    if (!outcome.holds()) std::cerr << "spectrum: " << outcome.detail << "\n";
    return outcome.holds() ? 0 : 1;
  };
}

Command declare_oracle(CLI::App& app) {
  auto* sub = app.add_subcommand("oracle", "check another solver's eigenvalues, or labelled claims, against the certified spectrum");
  auto r = std::make_shared<SpectrumRequest>();
  auto file = std::make_shared<std::string>();
  auto claims = std::make_shared<std::string>();
  auto tolerance = std::make_shared<double>(0);
  auto format = std::make_shared<std::string>();
  const RequestOptions request = add_spectrum_request(sub, *r, false, false);
  auto surface = std::make_shared<std::string>("cube");
  auto* surface_option = sub->add_option("--surface", *surface, "cube (default), tetrahedron, octahedron or icosahedron: whose spectrum the values are of")
                             ->check(one_of({"cube", "tetrahedron", "octahedron", "icosahedron"}));
  auto* values = sub->add_option("--eigenvalues", *file, "numbers separated by blanks, commas or newlines ('#' comments; at most 64 MiB), or a .npy float64 vector (at most 4 GiB)")->check(non_empty());
  auto vectors = std::make_shared<std::string>();
  auto* to_label = sub->add_option("--label-vectors", *vectors, "an N x d complex .npy array (at most 4 GiB): label its span without a claim (with --Nd, --M)")
                       ->check(non_empty());
  auto* labelled = sub->add_option("--claims", *claims, "labelled manifolds as JSON (M, Nd, hamiltonian, manifolds; README; at most 64 MiB, no key twice in an object, vectors .npy files at most 4 GiB)")->check(non_empty());
  values->excludes(labelled);
  to_label->excludes(values)->excludes(labelled);
  for (CLI::Option* o : {request.M, request.nd, request.hofstadter, request.onsite, surface_option}) labelled->excludes(o);
  surface_option->excludes(request.hofstadter)->excludes(request.onsite);
  sub->add_option("--tolerance", *tolerance, "matching tolerance (default 1e-8 ||H||)")->check(positive_number());
  format_option(sub, *format, {"text", "json"});
  sub->footer("--eigenvalues (with --Nd, --M): each value is matched to the nearest manifold within the tolerance, and\n"
              "every manifold up to the largest value must be complete. Reports partners missing, ghost copies, a\n"
              "multiplet cut by the list's end, and values that match no eigenvalue.\n"
              "--surface S: the values are of the triangle mesh's cotangent Laplacian (as spectrum --surface S).\n"
              "--claims: each claimed manifold's energy, degeneracy and label against the certified ones (and, with\n"
              "its vectors, the label recomputed from them), manifolds claimed by none, and the lowest Landau level\n"
              "against the branching rule.\n"
              "--label-vectors (with --Nd, --M; --surface, --hofstadter, --onsite as for --eigenvalues): the span's Ritz\n"
              "values and residuals, the certified manifold it lies in, its own label with the bound of the labels' rule,\n"
              "and the eigenvalues of the vertex (cube: C4 about +z) rotation on it.\n"
              "Exit status: 0 consistent (--label-vectors: the span lies in a certified manifold and is labelled), 1\n"
              "inconsistent or undecided, 2 bad input (including an ambiguous tolerance).");
  return [=] {
    if (!claims->empty()) {
      const ClaimsReport rep = judge_claims(read_claims(*claims), *tolerance);
      if (*format == "json") print_json(json_claims(rep));
      else print(text_claims(rep));
      return rep.verdict() == Verdict::Holds ? 0 : 1;
    }
    if (!vectors->empty()) {
      if (request.M->count() == 0 || request.nd->count() == 0) throw UsageError("oracle: --label-vectors needs --Nd and --M");
      ClaimSet where;
      where.surface = *surface;
      where.M = r->M;
      where.nd = r->nd;
      where.kind = r->kind();
      const VectorLabelReport rep = label_vectors(where, read_npy_complex(*vectors), *tolerance);
      if (*format == "json") print_json(json_vector_labels(rep));
      else print(text_vector_labels(rep));
      return rep.manifold && rep.own.label ? 0 : 1;
    }
    if (file->empty()) throw UsageError("oracle: give --eigenvalues FILE (with --Nd and --M), --claims FILE or --label-vectors FILE");
    if (request.M->count() == 0 || request.nd->count() == 0) throw UsageError("oracle: --eigenvalues needs --Nd and --M");
    const std::vector<double> list = read_eigenvalues(*file);
    if (*surface != "cube" && r->nd > kMaxSurfaceNd)
      throw UsageError("--Nd " + std::to_string(r->nd) + ": the surface meshes take N_d up to " + std::to_string(kMaxSurfaceNd));
    OracleReport rep = *surface == "cube" ? compare_with_spectrum(list, r->M, r->nd, r->kind(), *tolerance)
                                          : compare_with_surface_spectrum(list, *surface, r->M, r->nd, *tolerance);
    if (*format == "json") print_json(json_oracle_report(rep));
    else print(text_oracle_report(rep));
    return rep.consistent() ? 0 : 1;
  };
}

Command declare_corners(CLI::App& app) {
  auto* sub = app.add_subcommand("corners", "corner-localized states against their exact irreps (Sec. VI)");
  auto r = std::make_shared<SpectrumRequest>();
  auto radius = std::make_shared<long>(0);
  auto format = std::make_shared<std::string>();
  add_spectrum_request(sub, *r);
  sub->add_option("--radius", *radius, "corner weight within r links (default round((N_d-1)/5))")->check(integer_in(1, kMaxNd));
  auto surface = std::make_shared<std::string>("cube");
  sub->add_option("--surface", *surface, "cube (default), tetrahedron, octahedron or icosahedron: its vertex (cone) states")
      ->check(one_of({"cube", "tetrahedron", "octahedron", "icosahedron"}));
  format_option(sub, *format, {"text", "json"});
  sub->footer("Manifolds with at least twice the corner weight of an even spread are corner-localized; together\n"
              "they must hold eight states with exactly the predicted irreps.\n"
              "Example: cubemono corners --Nd 16 --M 24 --manifolds 12 --hofstadter.\n"
              "--surface S: the vertex states of the triangle mesh's cotangent Laplacian against the exact cone prediction\n"
              "(near a vertex the solid is a cone of angle 2 pi/nu; its m = -1 state sits at (1 + 2 nu) b, one per vertex):\n"
              "the states between the n = 1 and n = 2 levels counted on the whole spectrum (dense, at most 4000 sites),\n"
              "where they sit, and the lowest --manifolds labelled. Example: cubemono corners --surface octahedron --Nd 21\n"
              "--M 30 --manifolds 40.\n"
              "Exit status: 0 they match, 1 they do not (or the solver did not converge), 2 bad input.");
  return [=] {
    if (*surface != "cube") {
      for (const char* o : {"--hofstadter", "--onsite", "--radius"})
        if (sub->count(o) > 0) throw UsageError(std::string(o) + ": not available with --surface " + *surface + " (the cube's lattice only)");
      if (r->nd > kMaxSurfaceNd)
        throw UsageError("--Nd " + std::to_string(r->nd) + ": the surface meshes take N_d up to " + std::to_string(kMaxSurfaceNd));
      const std::size_t sites = surface_mesh_site_count(*cached_platonic_solid(*surface), r->nd);
      if (sites > 4000)
        throw UsageError("--Nd " + std::to_string(r->nd) + ": the " + *surface + " has " + std::to_string(sites) +
                         " sites, above the 4000 of the dense whole-spectrum count");
      std::cerr << "corners: the " << *surface << " at N_d = " << r->nd << ": the whole spectrum and the lowest manifolds\n";
      const VertexStateStudy v = vertex_state_study(*surface, r->M, r->nd, static_cast<std::size_t>(r->count));
      if (v.spectrum.solver.status != SolverStatus::Converged) {
        std::cerr << "corners: " << solver_status_name(v.spectrum.solver.status) << ": " << v.spectrum.solver.detail << "\n";
        return 1;
      }
      if (*format == "json") print_json(json_vertex_states(v));
      else print(text_vertex_states(v));
      return v.verdict == Verdict::Holds ? 0 : 1;
    }
    CornerOptions corner;
    corner.radius = static_cast<int>(*radius);
    const CornerStudy c = corner_study(r->M, r->nd, static_cast<std::size_t>(r->count), r->kind(), corner);
    if (!c.report) {
      std::cerr << "corners: " << solver_status_name(c.spectrum.solver.status) << ": " << c.spectrum.solver.detail << "\n";
      return 1;
    }
    if (*format == "json") print_json(json_corner_states(c.spectrum, *c.report));
    else print(text_corners_report(c.spectrum, *c.report));
    return c.report->verdict == Verdict::Holds ? 0 : 1;
  };
}

}  // namespace cubemono::cli

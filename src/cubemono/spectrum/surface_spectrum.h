#pragma once
/// \file surface_spectrum.h
/// The labelled spectrum of a triangle-faced Platonic surface (tetrahedron, octahedron,
/// icosahedron): the cotangent Laplacian of the tree/co-tree field (surface/), its lowest
/// eigenpairs by the certified solver per symmetry sector (surface_sectors.h: the eigenspaces of
/// the rotation about a vertex, mirrored and split as the cube's; numeric/sector_solver.h) or on
/// the full matrix, manifolds grouped by the residual rule of spectrum.h and labelled by
/// the traces of the exact gauge-modified rotations with the bound and rule of labels.h.
/// The irreps are those of G for even M and of 2G for odd M: O/2O as the cube's (the octahedron
/// shares the cube's group and names), and the tables of 2T and 2I (polyhedral_characters.h)
/// read with the parity rule for T and I.
#include <string>
#include <vector>

#include "cubemono/numeric/eigensolver.h"
#include "cubemono/spectrum/labels.h"
#include "cubemono/spectrum/spectrum.h"
#include "cubemono/surface/surface_group.h"

namespace cubemono {

/// The table labels are decided against on `surface` at monopole M.
const LabelTable& surface_label_table(const std::string& surface, long M);
/// One element of 2G per class of surface_label_table(surface, M), in its class order, as indices
/// into surface_rotations: O's classes through their lifts in 2O (the cube's choice), T's and I's
/// from 2G itself. The labels, the MPFR cross-check and the ball proof all read traces there.
std::vector<int> surface_class_representatives(const std::string& surface, const SurfaceGroup& g, long M);

/// D^(M/2) restricted to the surface's group, in the order of surface_label_table(surface, M)
/// (branching.h for O, polyhedral_branching_row for T and I: exact).
std::vector<long> surface_branching(const std::string& surface, long M);

struct SurfaceSpectrum {
  std::string surface;
  long M = 0;
  int nd = 0;
  std::size_t sites = 0;
  std::string group;                 // "T", "2T", "O", "2O", "I" or "2I"
  double field_strength = 0;         // b = 2 pi M / area, where the continuum's LLL sits
  std::vector<Manifold> manifolds;   // ascending
  EigenResult solver;                // its vectors only with keep_vectors (the manifolds' columns, in order)
  CheckList checks;                  // mesh, flux and operator checks of this run
  std::vector<std::string> irrep_names;
  std::vector<std::string> class_names;  // of the traces, in the label table's class order
};

/// The analogue of Table III on a surface: N_d, M = 0..9, the ten lowest manifolds. One N_d for
/// the three solids, the smallest at which the tetrahedron's M = 9 (the largest field strength,
/// b = 32.6) is resolved at l_B/h >= 3.
constexpr int kSurfaceTableNd = 19;
/// The ten columns of that table (vectors dropped).
std::vector<SurfaceSpectrum> surface_table_spectra(const std::string& surface);

/// The same as the cube's result type, so that the spectrum renderings serve both.
SpectrumResult as_spectrum_result(const SurfaceSpectrum& s);

/// The lowest `count` manifolds on `surface` (triangle-faced: tetrahedron, octahedron,
/// icosahedron) at N_d for monopole M, labelled; keep_vectors keeps the manifolds' eigenvectors
/// in solver.vectors (N x the manifolds' states), else they are dropped. `method` Sectors (the
/// default) solves sector by sector, Full the whole matrix; a small problem (N <= 400, or a
/// sixth of it asked for) is solved densely either way.
/// \throws std::invalid_argument naming a surface that is not triangle-faced, N_d outside
///         2..kMaxSurfaceNd, M outside 0..1000, or count 0.
SurfaceSpectrum surface_spectrum(const std::string& surface, long M, int nd, std::size_t count, const EigenOptions& options = {},
                                 bool keep_vectors = false, SolverMethod method = SolverMethod::Sectors);

}  // namespace cubemono

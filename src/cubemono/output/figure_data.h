#pragma once
/// \file figure_data.h
/// The data behind every figure of the paper that is computed from the model, and the toolkit's
/// own: computed by the library (analysis/figure_studies.h and the butterflies and spectra it
/// does not wrap), rendered here as CSV, JSON and .npy files for tools/plot_figures.py, which only
/// draws. Each figure is a folder of files: figure.json (name, the paper's figure,
/// parameters, the key numbers and the checks made on the data), caption.txt (the key numbers in
/// words), and the data files it lists.
///
/// The figures (the paper's names in brackets; `quick` uses small lattices and few M, for tests):
///   link_variables      the exact link phases of the N_d = 4 lattice, seam links marked [link variables]
///   low_energy_irreps   the ten lowest manifolds for M = 0..9 at N_d = 18 [low-energy irreps]
///   landau_levels       the spectrum up to M = 30 at N_d = 18 with E_n = (pi/3)(2n+1)M [Landau levels]
///   lll_splitting       the lowest Landau level for M = 0..12 at N_d = 28, minus pi M/3, with the
///                       continuum extrapolation and its error bars [LLL splitting]
///   cube_vs_torus       the Hofstadter spectra of the N_d = 12 cube and the 22 x 33 torus, corner
///                       states marked in the low-M window [cube vs torus]
///   corner_state        the density of the lambda = i state of the T2 corner multiplet, M = 24, at
///                       N_d = 12 and 16 [corner state]
///   onsite              the Hofstadter spectrum with the onsite terms restored [onsite]
///   gallery             M = 0, 1, 4, 5 at N_d = 16: the lowest manifold of each irrep in its C4
///                       eigenbasis [appendix gallery]
///   butterfly_corners   the cube's Hofstadter butterfly coloured by each state's corner weight (new)
///   surface_irreps      the ten lowest manifolds for M = 0..9 on the tetrahedron, cube, octahedron
///                       and icosahedron side by side, in units of 2 pi / A (the paper's outlook, new)
///   surface_landau_levels  each surface's whole spectrum for M = 0..30 with the lines (2n+1) M and
///                       its vertex-localized states counted (the cube's corner octet and the others')
///   surface_gallery     one page per triangle-faced surface: the lowest manifolds at M = 5, in the
///                       eigenbasis of a vertex rotation
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace cubemono {

struct FigureOptions {
  bool quick = false;  // small lattices and few M: seconds, for the test suite
};

/// A figure whose data could not be computed: the solver did not converge, or the states the figure
/// shows were not found. The figures command answers it as its --help says (exit 2, the figures
/// before it written, this one's folder unchanged); it is not a bug.
struct FigureNotComputed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct FigureData {
  std::string name;
  std::vector<std::pair<std::string, std::string>> files;  // (file name, content), figure.json first
  std::string caption;                                     // also files' caption.txt
};

/// The names above, in that order.
const std::vector<std::string>& figure_names();

/// What a figure typically takes, computing and drawing, in seconds: measured on the two-core
/// development machine (cubemono figures --out, 2026-12-24; --quick about a tenth). Only the
/// proportions matter: the progress estimate scales them by the speed observed so far.
double figure_typical_seconds(const std::string& name, bool quick);

/// The data of one figure.
/// \param name one of figure_names() (std::invalid_argument otherwise).
/// \param progress called with a short message as the work goes (never concurrently).
FigureData figure_data(const std::string& name, const FigureOptions& options = {},
                       const std::function<void(const std::string&)>& progress = {});

}  // namespace cubemono

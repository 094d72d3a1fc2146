#include "cubemono/core/json.h"
#include "cubemono/output/figure_data.h"

#include "cubemono/core/version.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "cubemono/analysis/butterfly.h"
#include "cubemono/analysis/corner_states.h"
#include "cubemono/analysis/figure_studies.h"
#include "cubemono/analysis/surface_figure_studies.h"
#include "cubemono/io/npy.h"
#include "cubemono/output/format.h"
#include "cubemono/output/lattice_report.h"
#include "cubemono/output/spectrum_report.h"
#include "cubemono/output/surface_export.h"
#include "cubemono/output/vectors_export.h"
#include "cubemono/spectrum/spectrum.h"
#include "cubemono/spectrum/surface_spectrum.h"
#include "cubemono/surface/surface_hamiltonian.h"
#include "cubemono/surface/surface_rotation.h"

namespace cubemono {
namespace {

using Files = std::vector<std::pair<std::string, std::string>>;
using Progress = std::function<void(const std::string&)>;

// Data files carry ten significant digits of each double (tools/plot_figures.py reads them).
std::string num(double x) { return general(x, 10); }

void say(const Progress& p, const std::string& message) {
  if (p) p(message);
}

// The figure's folder: figure.json first, then caption.txt, then the data files.
FigureData assemble(const std::string& name, const std::string& paper, Json parameters, Json numbers, Json checks,
                    const std::string& caption, Files data) {
  Json files = Json::array();
  for (const auto& f : data) files.push_back(f.first);
  Json figure = {{"name", name}, {"paper_figure", paper}, {"parameters", std::move(parameters)},
                 {"numbers", std::move(numbers)}, {"checks", std::move(checks)}, {"files", files}, {"cubemono", provenance()}};
  FigureData out;
  out.name = name;
  out.caption = caption;
  out.files.emplace_back("figure.json", figure.dump(1) + "\n");
  out.files.emplace_back("caption.txt", caption + "\n");
  for (auto& f : data) out.files.push_back(std::move(f));
  return out;
}

// "M,flux,energy" rows of butterfly columns.
std::string butterfly_csv(const std::vector<ButterflyColumn>& columns) {
  std::ostringstream out;
  out << "M,flux,energy\n";
  for (const ButterflyColumn& c : columns)
    for (double e : c.energies) out << c.M << "," << num(c.flux) << "," << num(e) << "\n";
  return out.str();
}

// ---- link variables -------------------------------------------------------------------------

FigureData link_variables(const FigureOptions&, const Progress& progress) {
  constexpr int nd = 4;
  constexpr long M = 1;
  say(progress, "exact gauge field, N_d = 4, M = 1");
  const LinkVariablesStudy study = link_variables_study(M, nd);
  const GaugeField& f = study.field;
  const CubeLattice& l = *f.lattice;
  std::ostringstream links;
  links << "from,to,axis,theta_over_pi,theta_over_pi_float,seam\n";
  for (const StudyLink& k : study.links)
    links << k.from << "," << k.to << "," << k.axis << "," << to_string(k.theta_over_pi) << "," << num(k.theta_over_pi.get_d()) << ","
          << (k.seam ? 1 : 0) << "\n";
  std::ostringstream plaquettes;
  plaquettes << "a,b,c,d,face,flux_over_pi,cut\n";
  for (const StudyPlaquette& q : study.plaquettes)
    plaquettes << q.sites[0] << "," << q.sites[1] << "," << q.sites[2] << "," << q.sites[3] << "," << q.face << ","
               << to_string(q.flux_over_pi) << "," << (q.cut ? 1 : 0) << "\n";
  const std::size_t seam = study.seam_links, cut_plaquettes = study.cut_plaquettes, wrong = study.wrong_flux;
  const std::string phi = pi_multiple_text(f.phase_over_pi(f.flux_per_plaquette()));
  std::ostringstream caption;
  caption << "Link variables and Wu-Yang patch stitching, N_d = 4, M = 1 (B = pi/3 per face): " << l.plaquettes.size()
          << " plaquettes, 9 per face, each with oriented phase sum phi = B/9 = " << phi << " (checked exactly; "
          << wrong << " differ); " << l.links.size() << " links, " << seam << " of them cross the cut z = 0 (red), "
          << cut_plaquettes << " plaquettes are cut. Colour: the link phase theta/pi; arrows: the direction i -> j "
          << "in which theta_ij is accumulated.";
  return assemble("link_variables", "link variables, N_d = 4", {{"Nd", nd}, {"M", M}},
                  {{"plaquettes", l.plaquettes.size()}, {"links", l.links.size()}, {"seam_links", seam},
                   {"cut_plaquettes", cut_plaquettes}, {"flux_per_plaquette", phi}},
                  {{"plaquettes_with_flux_phi", l.plaquettes.size() - wrong}}, caption.str(),
                  {{"sites.csv", site_table_csv(l)}, {"links.csv", links.str()}, {"plaquettes.csv", plaquettes.str()}});
}

// ---- spectra against M ----------------------------------------------------------------------

std::string manifolds_csv(const std::vector<SpectrumResult>& columns) {
  std::ostringstream out;
  out << "M,index,energy,degeneracy,label\n";
  for (const SpectrumResult& s : columns)
    for (std::size_t k = 0; k < s.manifolds.size(); ++k)
      out << s.M << "," << k + 1 << "," << num(s.manifolds[k].energy) << "," << s.manifolds[k].degeneracy << ","
          << label_text(s.manifolds[k].label) << "\n";
  return out.str();
}

std::vector<long> range_of_M(long first, long last) {
  std::vector<long> Ms(static_cast<std::size_t>(last - first + 1));
  std::iota(Ms.begin(), Ms.end(), first);
  return Ms;
}

void require_converged(const std::vector<SpectrumResult>& columns) {
  const Check converged = spectra_converged(columns);
  if (!converged.holds()) throw FigureNotComputed(converged.detail);
}

FigureData low_energy_irreps(const FigureOptions& o, const Progress& progress) {
  const int nd = o.quick ? 8 : 18;
  const long mmax = o.quick ? 5 : 9;
  const std::size_t count = o.quick ? 6 : 10;
  say(progress, "lowest " + std::to_string(count) + " manifolds, N_d = " + std::to_string(nd));
  SpectrumOptions so;
  so.keep_vectors = false;
  const auto columns = lowest_manifolds_for_each(nd, range_of_M(0, mmax), count, so);
  require_converged(columns);
  std::size_t labelled = 0, total = 0;
  for (const auto& c : columns)
    for (const Manifold& m : c.manifolds) {
      ++total;
      labelled += m.label ? 1 : 0;
    }
  std::ostringstream caption;
  caption << "The " << count << " lowest manifolds for M = 0.." << mmax << " at N_d = " << nd
          << ", one symbol per irrep of O (M even) or 2O (M odd); " << labelled << " of " << total
          << " manifolds labelled within their trace bounds (Table III).";
  return assemble("low_energy_irreps", "low-energy irreps", {{"Nd", nd}, {"Mmax", mmax}, {"manifolds", count}},
                  {{"manifolds", total}}, {{"labelled", labelled}}, caption.str(), {{"manifolds.csv", manifolds_csv(columns)}});
}

FigureData landau_levels(const FigureOptions& o, const Progress& progress) {
  const int nd = o.quick ? 10 : 18;
  const long mmax = o.quick ? 12 : 30;
  say(progress, "whole spectra, N_d = " + std::to_string(nd) + ", M = 0.." + std::to_string(mmax));
  const auto counted = landau_level_counts(nd, mmax);
  const double top = M_PI / 3 * 7 * static_cast<double>(std::max<long>(mmax, 1));  // E_3 at Mmax
  std::ostringstream spectrum, counts;
  spectrum << "M,energy,band\n";  // band: lll (counted in the broadened LLL), gap (between n = 1 and n = 2), or empty
  counts << "M,lll_states,expected,between_n1_n2,E0,E1,E2\n";
  Json rows = Json::array();
  std::size_t lll_ok = 0;
  for (const LandauLevelCount& c : counted) {
    for (std::size_t k = 0; k < c.energies.size(); ++k)
      if (c.energies[k] <= top)
        spectrum << c.M << "," << num(c.energies[k]) << "," << (c.in_lll[k] ? "lll" : c.in_gap[k] ? "gap" : "") << "\n";
    lll_ok += c.lll_states == c.M + 1 ? 1 : 0;
    counts << c.M << "," << c.lll_states << "," << c.M + 1 << "," << c.between_n1_n2 << "," << num(c.e0) << "," << num(c.e1) << ","
           << num(c.e2) << "\n";
    rows.push_back({{"M", c.M}, {"lll_states", c.lll_states}, {"between_n1_n2", c.between_n1_n2}});
  }
  // From which M on the in-gap count is eight at every M (the paper's corner octet).
  const long eight_from = eight_in_gap_from(counted);
  std::ostringstream caption;
  caption << "Spectrum up to M = " << mmax << " at N_d = " << nd << " with the continuum Landau levels E_n = (pi/3)(2n+1)M, "
          << "n = 0, 1, 2 (thin lines), the states between n = 1 and n = 2 in orange, and on the right the lowest level's "
          << "states over B = pi M/3 (its broadening). The broadened lowest level (states below (E_0 + E_1)/2) holds M + 1 states for "
          << lll_ok << " of " << counted.size() << " values of M; the states a quarter spacing or more away from both the "
          << "n = 1 and n = 2 lines are ";
  if (eight_from >= 0)
    caption << "eight, the corner octet of Sec. VI, for every M from " << eight_from << " to " << mmax
            << " (fewer below, where the levels are too close to leave that gap).";
  else
    caption << "counted per M in counts.csv (not eight at M = " << mmax << " on this lattice).";
  return assemble("landau_levels", "Landau levels", {{"Nd", nd}, {"Mmax", mmax}, {"energy_max", top}},
                  {{"counts", rows}, {"eight_in_gap_from_M", eight_from}},
                  {{"lll_is_M_plus_1", lll_ok}, {"of", counted.size()}}, caption.str(),
                  {{"spectrum.csv", spectrum.str()}, {"counts.csv", counts.str()}});
}

FigureData lll_splitting(const FigureOptions& o, const Progress& progress) {
  const int nd = o.quick ? 12 : 28;
  const long mmax = o.quick ? 6 : 12;
  // The continuum values from a short ladder in the quick run.
  const auto rows = lll_splitting_study(nd, mmax, o.quick ? std::vector<int>{9, 11, 13, 15, 17} : std::vector<int>{}, progress);
  std::ostringstream csv, cont;
  csv << "M,manifold,energy,minus_B,minus_mean,degeneracy,label\n";
  cont << "M,label,continuum_minus_B,error\n";
  Json agree = Json::array();
  std::size_t matching = 0;
  for (const LllSplittingRow& r : rows) {
    matching += r.matches_branching ? 1 : 0;
    agree.push_back({{"M", r.M}, {"matches_branching", r.matches_branching}});
    for (std::size_t j = 0; j < r.level.size(); ++j) {
      const Manifold& m = r.level[j];
      csv << r.M << "," << j + 1 << "," << num(m.energy) << "," << num(m.energy - r.B) << "," << num(m.energy - r.mean) << ","
          << m.degeneracy << "," << label_text(m.label) << "\n";
    }
    for (const ContinuumValue& c : r.continuum)
      cont << r.M << "," << label_text(c.label) << "," << num(c.value - r.B) << "," << num(c.error) << "\n";
  }
  std::ostringstream caption;
  caption << "The lowest Landau level for M = 0.." << mmax << " at N_d = " << nd << ": (a) E - pi M/3 per manifold and (b) "
          << "relative to the level's mean, one symbol per irrep; the labels add up to the branching of D^(M/2) for "
          << matching << " of " << mmax + 1 << " values of M. (c) The continuum extrapolation of each manifold "
          << "(cubemono continuum) minus pi M/3, with its error bar (an estimate, not a bound).";
  return assemble("lll_splitting", "LLL splitting", {{"Nd", nd}, {"Mmax", mmax}}, {{"rows", agree}},
                  {{"matches_branching", matching}, {"of", mmax + 1}}, caption.str(),
                  {{"lll.csv", csv.str()}, {"continuum.csv", cont.str()}});
}

// ---- Hofstadter spectra ---------------------------------------------------------------------

std::string weighted_csv(const std::vector<CornerWeightedColumn>& columns) {
  std::ostringstream out;
  out << "M,flux,energy,corner_weight\n";
  for (const CornerWeightedColumn& c : columns)
    for (std::size_t k = 0; k < c.energies.size(); ++k)
      out << c.M << "," << num(c.flux) << "," << num(c.energies[k]) << "," << fixed(c.corner_weight[k], 4) << "\n";
  return out.str();
}

// The corner-weighted butterfly of a whole period at N_d, computed once per process and shared by
// the figures that show it (cube_vs_torus's window and cube spectrum, butterfly_corners).
const std::vector<CornerWeightedColumn>& whole_period_corner_weights(int nd, const Progress& progress) {
  static std::mutex lock;
  static std::map<int, std::vector<CornerWeightedColumn>> cache;
  const std::lock_guard<std::mutex> hold(lock);
  auto it = cache.find(nd);
  if (it == cache.end()) it = cache.emplace(nd, corner_weighted_butterfly(nd, 0, 6L * (nd - 1) * (nd - 1), progress)).first;
  return it->second;
}

FigureData cube_vs_torus(const FigureOptions& o, const Progress& progress) {
  const int nd = o.quick ? 6 : 12;
  const int lx = o.quick ? 10 : 22, ly = o.quick ? 15 : 33;
  const long period = 6L * (nd - 1) * (nd - 1);  // = lx * ly plaquettes
  const long window = period / 6;                 // the low-M interval enlarged below
  say(progress, "cube butterfly with corner weights, N_d = " + std::to_string(nd));
  const std::vector<CornerWeightedColumn>& all = whole_period_corner_weights(nd, progress);
  std::vector<ButterflyColumn> cube;
  for (const CornerWeightedColumn& c : all) cube.push_back({c.M, c.flux, c.energies});
  say(progress, "torus butterfly, " + std::to_string(lx) + "x" + std::to_string(ly));
  const auto torus = torus_butterfly(lx, ly, 0, period, [&](std::size_t done, std::size_t total) {
    if (done % 100 == 0 || done == total) say(progress, "torus: " + std::to_string(done) + "/" + std::to_string(total));
  });
  const std::vector<CornerWeightedColumn> weighted(all.begin(), all.begin() + window + 1);
  // The corner octets are marked (the paper's circled states): eight nearly degenerate cube states
  // (within kOctetCluster of each other) with at least twice an even spread's corner weight on
  // average, in a gap of the torus (no torus level within kOctetCluster; the torus has no corners).
  // The boxed window at the other end of the period, M = P - window..P, is the same by symmetry:
  // H(P - M) is gauge-equivalent to the complex conjugate of H(M), with the same energies and |psi|^2,
  // so each octet at M is marked at P - M too.
  constexpr double kOctetCluster = 2e-3;
  const double share = even_corner_share(nd), threshold = 2 * share;
  const auto octets = corner_octets(weighted, torus, threshold, kOctetCluster);
  std::ostringstream marked;
  marked << "M,flux,energy,corner_weight,torus_distance\n";
  for (const InGapCornerState& c : octets)
    marked << c.M << "," << num(c.flux) << "," << num(c.energy) << "," << fixed(c.corner_weight, 4) << "," << num(c.torus_distance) << "\n";
  for (const InGapCornerState& c : octets)
    if (c.M > 0)
      marked << period - c.M << "," << num(static_cast<double>(period - c.M) / static_cast<double>(period)) << "," << num(c.energy) << ","
             << fixed(c.corner_weight, 4) << "," << num(c.torus_distance) << "\n";
  std::size_t with_octet = 0;
  for (std::size_t i = 0; i < octets.size(); i += 8) with_octet += i == 0 || octets[i].M != octets[i - 8].M;
  const std::size_t corner_states = octets.size();
  std::ostringstream caption;
  caption << "Hofstadter spectra of the N_d = " << nd << " cube (" << cube_site_count(nd) << " sites, " << period
          << " plaquettes; orange) and the " << lx << "x" << ly << " torus (" << lx * ly << " sites; blue), against the flux per "
          << "plaquette; pure hopping -A_U. Below: the two boxed windows M = 0.." << window << " and " << period - window << ".." << period
          << " enlarged (the same spectra by the symmetry M -> P - M), with the corner octets circled: eight nearly degenerate "
          << "cube states (within " << kOctetCluster << ") with at least twice an even spread's corner weight (" << fixed(threshold, 3)
          << ") in a gap of the torus, " << corner_states / 8 << " octets at " << with_octet << " values of M in the first window.";
  return assemble("cube_vs_torus", "cube vs torus", {{"Nd", nd}, {"torus", {lx, ly}}, {"period", period}, {"window", window}},
                  {{"corner_threshold", threshold}, {"octet_cluster", kOctetCluster}, {"marked_states", corner_states}},
                  {{"cube_states_per_M", cube_site_count(nd)}, {"torus_states_per_M", lx * ly}}, caption.str(),
                  {{"cube.csv", butterfly_csv(cube)}, {"torus.csv", butterfly_csv(torus)}, {"window.csv", weighted_csv(weighted)},
                   {"marked.csv", marked.str()}});
}

FigureData onsite(const FigureOptions& o, const Progress& progress) {
  const int nd = o.quick ? 6 : 12;
  const long period = 6L * (nd - 1) * (nd - 1);
  say(progress, "onsite butterfly, N_d = " + std::to_string(nd));
  const auto columns = hofstadter_butterfly(nd, 0, period, HamiltonianKind::Onsite);
  // The hopping part alone is bipartite (E -> -E); the onsite terms 4 and 3 break it: the largest
  // |E + E'| over mirrored pairs (sorted spectrum against its reverse, about 4) shows by how much.
  const double asymmetry = spectral_asymmetry(columns, 4);
  std::ostringstream caption;
  caption << "Hofstadter spectrum of the N_d = " << nd << " cube with the onsite terms of the graph Laplacian restored "
          << "(D - A_U: 4 at ordinary sites, 3 at the eight corners). Without the corners' 3 the spectrum would be symmetric "
          << "about E = 4; the largest |E_k + E_(N-1-k) - 8| is " << fixed(asymmetry, 4) << ".";
  // The broken symmetry itself: E_k + E_(N-1-k) - 8 for every mirrored pair (0 if E -> 8 - E held).
  std::ostringstream mirror;
  mirror << "M,flux,k,deviation\n";
  for (const auto& c : columns) {
    const std::size_t n = c.energies.size();
    for (std::size_t k = 0; k < n / 2; ++k) mirror << c.M << "," << num(c.flux) << "," << k << "," << num(c.energies[k] + c.energies[n - 1 - k] - 8) << "\n";
  }
  caption << " Below: that deviation E_k + E_(N-1-k) - 8 of every mirrored pair against the flux.";
  return assemble("onsite", "onsite", {{"Nd", nd}, {"period", period}}, {{"asymmetry_about_4", asymmetry}}, Json::object(),
                  caption.str(), {{"spectrum.csv", butterfly_csv(columns)}, {"mirror.csv", mirror.str()}});
}

FigureData butterfly_corners(const FigureOptions& o, const Progress& progress) {
  const int nd = o.quick ? 5 : 12;
  const long period = 6L * (nd - 1) * (nd - 1);
  say(progress, "corner-weighted butterfly, N_d = " + std::to_string(nd));
  const std::vector<CornerWeightedColumn>& columns = whole_period_corner_weights(nd, progress);
  const double share = even_corner_share(nd);
  std::size_t localized = 0, total = 0;
  for (const auto& c : columns)
    for (double w : c.corner_weight) {
      ++total;
      localized += w >= 2 * share ? 1 : 0;
    }
  std::ostringstream caption;
  caption << "The Hofstadter butterfly of the N_d = " << nd << " cube, each state coloured by its corner weight (probability "
          << "within " << default_corner_radius(nd) << " links of a corner; an even spread gives " << fixed(share, 3) << "). "
          << localized << " of " << total << " states carry at least twice that; the bright branches inside the gaps are the "
          << "corner states.";
  return assemble("butterfly_corners", "new: butterfly by corner weight", {{"Nd", nd}, {"period", period}},
                  {{"even_share", share}, {"localized", localized}, {"states", total}}, Json::object(), caption.str(),
                  {{"butterfly.csv", weighted_csv(columns)}});
}

// ---- states ---------------------------------------------------------------------------------

FigureData corner_state(const FigureOptions& o, const Progress& progress) {
  // Smaller lattices show no clean corner octet (N_d = 8, 10: groups of 1 to 3 states), so the
  // quick run keeps M = 24 at N_d = 12 alone.
  const long M = 24;
  const std::vector<int> nds = o.quick ? std::vector<int>{12} : std::vector<int>{12, 16};
  Files files;
  Json states = Json::array();
  std::ostringstream caption;
  caption << "Probability density |psi|^2 of the lambda = i state of the T2 corner multiplet, M = " << M
          << ", pure hopping -A_U:";
  std::size_t found = 0;
  for (int nd : nds) {
    say(progress, "corner states, N_d = " + std::to_string(nd) + ", M = " + std::to_string(M));
    const CornerStateStudy c = corner_state_study(M, nd);
    std::ostringstream density;
    density << "site,density\n";
    for (std::size_t i = 0; i < c.density.size(); ++i) density << i << "," << num(c.density[i]) << "\n";
    const std::string tag = "Nd" + std::to_string(nd);
    files.emplace_back("sites_" + tag + ".csv", site_table_csv(*c.field.lattice));
    files.emplace_back("density_" + tag + ".csv", density.str());
    states.push_back({{"Nd", nd}, {"energy", c.energy}, {"label", "T2"}, {"lambda", {c.lambda.real(), c.lambda.imag()}},
                      {"corner_weight", c.corner_weight}, {"even_share", c.even_share}, {"group_label", label_text(c.group_label)},
                      {"density", "density_" + tag + ".csv"}, {"sites", "sites_" + tag + ".csv"}});
    caption << " N_d = " << nd << ": E = " << fixed(c.energy, 4) << ", corner weight " << fixed(c.corner_weight, 3) << " (even spread "
            << fixed(c.even_share, 3) << "), group " << label_text(c.group_label) << ";";
    ++found;
  }
  if (!o.quick)
    caption << " the paper's caption says N_d = 16 and E = -3.77: the energy is that of N_d = 12 (the lattice of its Hofstadter "
               "figures); N_d = 16 gives -3.8754.";
  return assemble("corner_state", "corner state", {{"M", M}, {"Nd", nds}}, {{"states", states}}, {{"found", found}},
                  caption.str(), std::move(files));
}

FigureData gallery(const FigureOptions& o, const Progress& progress) {
  const int nd = o.quick ? 8 : 16;
  const std::vector<long> Ms = o.quick ? std::vector<long>{0, 1} : std::vector<long>{0, 1, 4, 5};
  Files files;
  bool have_sites = false;
  Json spectra = Json::array();
  std::ostringstream caption;
  caption << "Wavefunction gallery, N_d = " << nd << ": for each M the lowest manifold of each irrep, in the eigenbasis of "
          << "the gauge-modified C4 (lambda per state). Left: |psi|^2 on the closed cube (grayscale); right: the planar cross "
          << "unfolding, hue = arg psi from -pi to pi, brightness from |psi|.";
  for (long M : Ms) {
    say(progress, "gallery, N_d = " + std::to_string(nd) + ", M = " + std::to_string(M));
    const GalleryStudy g = gallery_study(M, nd, o.quick ? 12 : 20);
    char prefix[16];
    std::snprintf(prefix, sizeof prefix, "M%02ld_", M);
    for (auto& file : vectors_export_files(g.spectrum, g.field, prefix)) {
      if (file.first == "sites.csv" && have_sites) continue;  // one lattice for every M
      have_sites = have_sites || file.first == "sites.csv";
      files.push_back(std::move(file));
    }
    spectra.push_back({{"M", M}, {"index", std::string(prefix) + "index.json"}, {"irreps", g.irreps}});
    caption << " M = " << M << ":";
    for (const Manifold& m : g.spectrum.manifolds) caption << " " << label_text(m.label) << " " << fixed(m.energy, 3);
    caption << ";";
  }
  return assemble("gallery", "appendix gallery", {{"Nd", nd}, {"M", Ms}}, {{"spectra", spectra}}, Json::object(), caption.str(),
                  std::move(files));
}


// ---- the Platonic surfaces ------------------------------------------------------------------

// The cube first among the solids as the paper draws it, then by group: T, O, I.
const std::vector<std::string>& figure_surfaces() {
  static const std::vector<std::string> s = {"tetrahedron", "cube", "octahedron", "icosahedron"};
  return s;
}

// A manifold's content "A:1 T:2" (irrep names of the table and their multiplicities; the label
// text "2E" cannot say whether it is two E or the irrep 2E of T), "unresolved" without a label.
std::string content_text(const Manifold& m, const std::vector<std::string>& irreps) {
  if (!m.label || m.multiplicity.size() != irreps.size()) return "unresolved";
  std::string out;
  for (std::size_t i = 0; i < irreps.size(); ++i)
    if (m.multiplicity[i] > 0) out += (out.empty() ? "" : " ") + irreps[i] + ":" + std::to_string(m.multiplicity[i]);
  return out;
}

FigureData surface_irreps(const FigureOptions& o, const Progress& progress) {
  const long mmax = o.quick ? 3 : kTableThreeMmax;
  const std::size_t count = o.quick ? 4 : static_cast<std::size_t>(kTableThreeManifolds);
  std::ostringstream csv;
  csv << "surface,M,index,energy,scaled,degeneracy,label,content\n";
  Json surfaces = Json::array();
  std::ostringstream caption;
  caption << "The " << count << " lowest manifolds for M = 0.." << mmax << " on the four surfaces with triangle or square faces, side "
          << "by side, in units of 2 pi / A (unit edge, area A), where the continuum Landau levels sit near (2n + 1) M; one symbol "
          << "per irrep of T, O, I (M even) or 2T, 2O, 2I (M odd), a manifold holding several irreps drawn as their symbols side by side.";
  std::size_t labelled = 0, total = 0;
  for (const std::string& surface : figure_surfaces()) {
    const bool cube = surface == "cube";
    const int nd = o.quick ? 8 : (cube ? kTableThreeNd : kSurfaceTableNd);
    say(progress, surface + ": lowest " + std::to_string(count) + " manifolds, N_d = " + std::to_string(nd));
    std::vector<SpectrumResult> columns;
    if (cube) {
      SpectrumOptions so;
      so.keep_vectors = false;
      columns = lowest_manifolds_for_each(nd, range_of_M(0, mmax), count, so);
    } else {
      for (long M = 0; M <= mmax; ++M) columns.push_back(as_spectrum_result(surface_spectrum(surface, M, nd, count)));
    }
    require_converged(columns);
    const double unit = 2 * M_PI / surface_area(*cached_platonic_solid(surface));
    std::size_t here = 0;
    for (const SpectrumResult& s : columns)
      for (std::size_t k = 0; k < s.manifolds.size(); ++k) {
        const Manifold& m = s.manifolds[k];
        ++total;
        here += m.label ? 1 : 0;
        csv << surface << "," << s.M << "," << k + 1 << "," << num(m.energy) << "," << num(m.energy / unit) << "," << m.degeneracy << ","
            << label_text(m.label) << "," << content_text(m, s.irrep_names) << "\n";
      }
    labelled += here;
    surfaces.push_back({{"surface", surface}, {"Nd", nd}, {"group", cached_platonic_solid(surface)->group}, {"labelled", here}});
    caption << " " << surface << ": N_d = " << nd << ", " << here << " manifolds labelled;";
  }
  return assemble("surface_irreps", "outlook: other polyhedral surfaces (new)", {{"Mmax", mmax}, {"manifolds", count}, {"surfaces", surfaces}},
                  {{"manifolds", total}}, {{"labelled", labelled}, {"of", total}}, caption.str(), {{"manifolds.csv", csv.str()}});
}

FigureData surface_landau_levels(const FigureOptions& o, const Progress& progress) {
  const long mmax = o.quick ? 6 : 30;
  // About 1700 sites on each solid (dense whole spectra; the cube at the paper's N_d = 18), so that
  // l_B/h >= 2.8 at M = 30 on each.
  auto nd_of = [&](const std::string& s) {
    if (o.quick) return s == "tetrahedron" ? 9 : s == "cube" ? 6 : s == "octahedron" ? 7 : 5;
    return s == "tetrahedron" ? 30 : s == "cube" ? 18 : s == "octahedron" ? 21 : 14;
  };
  std::ostringstream spectrum, counts, profiles;
  spectrum << "surface,M,energy,vertex_weight\n";
  profiles << "surface,M,distance,sites_share,in_gap_profile\n";
  counts << "surface,M,lll_states,expected,in_gap,in_gap_at_vertices\n";
  Json surfaces = Json::array();
  std::ostringstream caption;
  caption << "Whole spectra for M = 0.." << mmax << " on each surface (about 1700 sites each), in units of 2 pi / A, with the "
          << "Landau levels (2n + 1) M, n = 0, 1, 2, and the first cone level (1 + 2 nu) M (nu = 2 pi / the vertices' cone angle: "
          << "the state with angular momentum m = -1 about each vertex, E = b (2 n_r + 1 + 2 nu |m|)); a state is circled when its "
          << "weight within graph distance r of a vertex is at least twice an even spread's. Middle: the states of the broadened "
          << "lowest level (below 2M) against M + 1, and the states between the n = 1 and n = 2 lines (a quarter spacing from both) "
          << "against the cone prediction (one per vertex when 7/2 < 1 + 2 nu < 9/2). Bottom: where those in-gap states are, their "
          << "mean probability at each graph distance from the nearest vertex over the share of sites there (1 for an even spread), "
          << "with the magnetic length; the m = -1 cone state is a ring of radius sqrt(2 nu) l_B.";
  for (const std::string& surface : figure_surfaces()) {
    const int nd = nd_of(surface);
    say(progress, surface + ": whole spectra, N_d = " + std::to_string(nd) + ", M = 0.." + std::to_string(mmax));
    const LandauFan fan = landau_fan(surface, nd, mmax, [&](const std::string& m) { say(progress, m); });
    std::size_t lll_ok = 0;
    Json rows = Json::array();
    for (const FanColumn& c : fan.columns) {
      for (std::size_t i = 0; i < c.energies.size(); ++i)
        if (c.energies[i] <= 7.0 * static_cast<double>(std::max<long>(mmax, 1)))
          spectrum << surface << "," << c.M << "," << num(c.energies[i]) << "," << num(c.vertex_weight[i]) << "\n";
      counts << surface << "," << c.M << "," << c.lll_states << "," << c.M + 1 << "," << c.in_gap << "," << c.in_gap_at_vertices << "\n";
      lll_ok += c.lll_states == c.M + 1 ? 1 : 0;
      rows.push_back({{"M", c.M}, {"lll_states", c.lll_states}, {"in_gap", c.in_gap}, {"in_gap_at_vertices", c.in_gap_at_vertices}});
      for (std::size_t d = 0; d < c.in_gap_profile.size(); ++d)
        profiles << surface << "," << c.M << "," << d << "," << num(fan.distance_share[d]) << "," << num(c.in_gap_profile[d]) << "\n";
    }
    const long from = in_gap_count_from(fan, fan.predicted_in_gap);
    const FanColumn& last = fan.columns.back();
    surfaces.push_back({{"surface", surface}, {"Nd", nd}, {"sites", fan.sites}, {"vertices", fan.vertices}, {"valence", fan.valence},
                        {"area", fan.area}, {"radius", fan.radius}, {"even_share", fan.even_share}, {"enrichment", fan.enrichment},
                        {"lll_is_M_plus_1", lll_ok}, {"one_per_vertex_from_M", from}, {"counts", rows},
                        {"cone_nu", fan.nu.get_str()}, {"first_cone_level", fan.first_cone_level.get_str()},
                        {"first_cone_level_value", fan.first_cone_level.get_d()}, {"predicted_in_gap", fan.predicted_in_gap},
                        {"in_gap_mean_at_Mmax", last.in_gap_mean}});
    caption << " " << surface << " (N_d = " << nd << ", " << fan.vertices << " vertices of valence " << fan.valence << ", nu = "
            << fan.nu.get_str() << ", first cone level (1 + 2 nu) M = " << fan.first_cone_level.get_str() << " M, predicting "
            << fan.predicted_in_gap << " states in the gap): LLL = M + 1 for " << lll_ok << " of " << fan.columns.size() << " M; "
            << last.in_gap << " states in the n = 1..2 gap at M = " << last.M;
    if (last.in_gap > 0) caption << " (mean " << fixed(last.in_gap_mean, 3) << " M)";
    if (from >= 0) caption << ", " << fan.predicted_in_gap << " for every M from " << from << " to " << last.M;
    caption << ";";
  }
  return assemble("surface_landau_levels", "outlook: other polyhedral surfaces (new)", {{"Mmax", mmax}, {"surfaces", surfaces}},
                  Json::object(), Json::object(), caption.str(), {{"spectrum.csv", spectrum.str()}, {"counts.csv", counts.str()}, {"profiles.csv", profiles.str()}});
}

FigureData surface_gallery(const FigureOptions& o, const Progress& progress) {
  const long M = o.quick ? 1 : 5;
  const std::size_t states = o.quick ? 4 : 12;
  Files files;
  Json pages = Json::array();
  std::ostringstream caption;
  caption << "Wavefunction gallery of each triangle-faced surface, M = " << M << ": the lowest manifolds (at least " << states
          << " states), each in the eigenbasis of the gauge-modified rotation by 2 pi/k about one vertex (the marked one; k its "
          << "valence), lambda per state. Left: |psi|^2 relative to its maximum; right: hue = arg psi (in this gauge), brightness "
          << "|psi|; the solid is seen from near the marked vertex.";
  for (const std::string surface : {"tetrahedron", "octahedron", "icosahedron"}) {
    const int nd = o.quick ? 5 : (surface == "tetrahedron" ? 19 : surface == "octahedron" ? 13 : 9);
    say(progress, surface + ": gallery, N_d = " + std::to_string(nd) + ", M = " + std::to_string(M));
    const SurfaceGalleryStudy g = surface_gallery_study(surface, M, nd, states);
    const std::string tag = surface;
    files.emplace_back("sites_" + tag + ".csv", surface_site_table_csv(*g.mesh));
    files.emplace_back("triangles_" + tag + ".csv", surface_triangles_csv(*g.mesh));
    Json ms = Json::array();
    std::size_t columns = 0;
    for (const auto& m : g.manifolds) columns += m.states.size();
    Eigen::MatrixXcd psi(static_cast<Eigen::Index>(g.mesh->site_count()), static_cast<Eigen::Index>(columns));
    Eigen::Index at = 0;
    caption << " " << surface << " (N_d = " << nd << "):";
    for (const auto& m : g.manifolds) {
      Json st = Json::array();
      for (const auto& s : m.states) {
        psi.col(at++) = s.psi;
        st.push_back({{"energy", s.energy}, {"lambda", {s.lambda.real(), s.lambda.imag()}},
                      {"lambda_phase_over_pi", std::arg(s.lambda) / M_PI}, {"vertex_weight", s.vertex_weight}});
      }
      ms.push_back({{"label", label_text(m.manifold.label)}, {"energy", m.manifold.energy}, {"degeneracy", m.manifold.degeneracy}, {"states", st}});
      caption << " " << label_text(m.manifold.label) << " " << fixed(m.manifold.energy, 3);
    }
    caption << ";";
    files.emplace_back("psi_" + tag + ".npy", npy_bytes(psi));
    pages.push_back({{"surface", surface}, {"Nd", nd}, {"group", g.spectrum.group}, {"valence", g.generator_valence},
                     {"sites", "sites_" + tag + ".csv"}, {"triangles", "triangles_" + tag + ".csv"}, {"psi", "psi_" + tag + ".npy"},
                     {"manifolds", ms}});
  }
  return assemble("surface_gallery", "outlook: other polyhedral surfaces (new)", {{"M", M}, {"states", states}}, {{"pages", pages}},
                  Json::object(), caption.str(), std::move(files));
}

using Builder = FigureData (*)(const FigureOptions&, const Progress&);

const std::vector<std::pair<std::string, Builder>>& builders() {
  static const std::vector<std::pair<std::string, Builder>> b = {
      {"link_variables", link_variables}, {"low_energy_irreps", low_energy_irreps}, {"landau_levels", landau_levels},
      {"lll_splitting", lll_splitting},   {"cube_vs_torus", cube_vs_torus},         {"corner_state", corner_state},
      {"onsite", onsite},                 {"gallery", gallery},                     {"butterfly_corners", butterfly_corners},
      {"surface_irreps", surface_irreps}, {"surface_landau_levels", surface_landau_levels}, {"surface_gallery", surface_gallery}};
  return b;
}

}  // namespace

double figure_typical_seconds(const std::string& name, bool quick) {
  static const std::map<std::string, double> measured = {
      {"link_variables", 1.6},  {"low_energy_irreps", 0.7}, {"landau_levels", 1.1},     {"lll_splitting", 11.5},
      {"cube_vs_torus", 26.0},  {"corner_state", 0.7},      {"onsite", 3.3},            {"gallery", 7.4},
      {"butterfly_corners", 3.5}, {"surface_irreps", 3.8},  {"surface_landau_levels", 9.6}, {"surface_gallery", 9.4}};
  const auto it = measured.find(name);
  const double full = it == measured.end() ? 5.0 : it->second;
  return quick ? std::max(0.5, full / 10) : full;
}

const std::vector<std::string>& figure_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& b : builders()) n.push_back(b.first);
    return n;
  }();
  return names;
}

FigureData figure_data(const std::string& name, const FigureOptions& options, const Progress& progress) {
  for (const auto& [n, build] : builders())
    if (n == name) {
      try {
        return build(options, progress);
      } catch (const StudyNotComputed& e) {
        throw FigureNotComputed(e.what());
      }
    }
  std::string known;
  for (const std::string& n : figure_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown figure '" + name + "' (one of " + known + ")");
}

}  // namespace cubemono

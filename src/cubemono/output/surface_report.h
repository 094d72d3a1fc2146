#pragma once
/// \file surface_report.h
/// Text and JSON renderings of the Platonic surfaces' spectra and lowest-Landau-level checks
/// (strings; the library never prints). The manifold tables are the cube's (spectrum_report.h).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cubemono/analysis/surface_figure_studies.h"
#include "cubemono/analysis/surface_landau_level.h"
#include "cubemono/spectrum/cross_check.h"
#include "cubemono/spectrum/surface_spectrum.h"

namespace cubemono {

/// With cross_checks (one per manifold, from cross_check_surface_labels at `bits`) the cube's
/// cross-check table, object "cross_check" or columns follow, as for `spectrum --cross-check`.
std::string text_surface_spectrum(const SurfaceSpectrum& s, const std::vector<CrossCheck>& cross_checks = {}, int bits = 0);
/// json_spectrum's object with "surface", "sites", "field_strength" and "checks": {"verdict", "list"} added.
nlohmann::ordered_json json_surface_spectrum(const SurfaceSpectrum& s, const std::vector<CrossCheck>& cross_checks = {}, int bits = 0);
std::string csv_surface_spectrum(const SurfaceSpectrum& s, const std::vector<CrossCheck>& cross_checks = {});

/// corners --surface: the cone prediction, the in-gap count and where those states sit, then the
/// labelled manifolds with the window's marked; JSON the same fields.
std::string text_vertex_states(const VertexStateStudy& v);
nlohmann::ordered_json json_vertex_states(const VertexStateStudy& v);

/// One line per M: N_d, l_B/h, the level's labels, mean, width and gap against b, the verdict.
std::string text_surface_levels(const std::string& surface, const std::vector<SurfaceLevelCheck>& levels);
nlohmann::ordered_json json_surface_levels(const std::string& surface, const std::vector<SurfaceLevelCheck>& levels);

}  // namespace cubemono

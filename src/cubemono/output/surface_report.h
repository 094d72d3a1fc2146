#pragma once
/// \file surface_report.h
/// Text and JSON renderings of the Platonic surfaces' spectra and lowest-Landau-level checks
/// (strings; the library never prints). The manifold tables are the cube's (spectrum_report.h).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cubemono/analysis/surface_landau_level.h"
#include "cubemono/spectrum/surface_spectrum.h"

namespace cubemono {

std::string text_surface_spectrum(const SurfaceSpectrum& s);
/// json_spectrum's object with "surface", "sites", "field_strength" and "checks": {"verdict", "list"} added.
nlohmann::ordered_json json_surface_spectrum(const SurfaceSpectrum& s);
std::string csv_surface_spectrum(const SurfaceSpectrum& s);

/// One line per M: N_d, l_B/h, the level's labels, mean, width and gap against b, the verdict.
std::string text_surface_levels(const std::string& surface, const std::vector<SurfaceLevelCheck>& levels);
nlohmann::ordered_json json_surface_levels(const std::string& surface, const std::vector<SurfaceLevelCheck>& levels);

}  // namespace cubemono

#pragma once
/// \file lattice_export.h
/// The files of `cubemono lattice --export DIR`, as (name, content) pairs so that the tool can
/// write them all-or-nothing: the continuum H in Matrix Market form (double precision) with a
/// sidecar of every entry's phase as an exact rational multiple of pi, the site table (CSV and
/// JSON), the 48 gauge-modified rotation operators with exact phases, and a manifest of the
/// conventions.
#include <string>
#include <utility>
#include <vector>

#include "cubemono/lattice/gauge_rotation.h"

namespace cubemono {

std::vector<std::pair<std::string, std::string>> lattice_export_files(const GaugeField& f,
                                                                      const std::vector<GaugeRotation>& ops);

/// JSON of the operators: for each 2O element, its quaternion, class, image (0-based) and
/// phase_over_pi per site, with (U psi)(r) = exp(i pi phase(r)) psi(R^-1 r).
std::string symmetry_operators_json(const GaugeField& f, const std::vector<GaugeRotation>& ops);

}  // namespace cubemono

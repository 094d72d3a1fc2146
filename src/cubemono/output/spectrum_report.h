#pragma once
/// \file spectrum_report.h
/// Text, JSON and CSV renderings of a SpectrumResult (strings; the library never prints).
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "cubemono/spectrum/spectrum.h"

namespace cubemono {

std::string text_spectrum(const SpectrumResult& s);
/// {"M", "Nd", "hamiltonian", "group", "solver": {...}, "manifolds": [{energy, degeneracy, label,
/// traces: {class: [re, im]}, decomposition, label_bound, eigenvalues, residuals, ...}]}.
nlohmann::ordered_json json_spectrum(const SpectrumResult& s);
std::string csv_spectrum(const SpectrumResult& s);


}  // namespace cubemono

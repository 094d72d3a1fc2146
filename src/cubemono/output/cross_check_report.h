#pragma once
/// \file cross_check_report.h
/// Renderings of the high-precision cross-check of spectrum/cross_check.h.
#include <string>

#include <nlohmann/json.hpp>

#include "cubemono/spectrum/cross_check.h"

namespace cubemono {

/// Reports: a text section, a JSON list (one object per manifold: label, decomposition, bound,
/// residual, energy, spread, iterations, agrees, detail) and the spectrum CSV with cross_check_* columns.
std::string text_cross_check(const SpectrumResult& s, const std::vector<CrossCheck>& checks, int bits);
nlohmann::ordered_json json_cross_check(const std::vector<CrossCheck>& checks, int bits);
std::string csv_with_cross_check(const SpectrumResult& s, const std::vector<CrossCheck>& checks);

}  // namespace cubemono

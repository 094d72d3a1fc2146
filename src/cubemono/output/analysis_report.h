#pragma once
/// \file analysis_report.h
/// Text, CSV and JSON renderings (strings; the library never prints).
#include <string>

#include <nlohmann/json.hpp>

#include "cubemono/analysis/claims.h"
#include "cubemono/analysis/oracle.h"
#include "cubemono/analysis/corner_states.h"
#include "cubemono/analysis/butterfly.h"
#include "cubemono/output/spectrum_report.h"

namespace cubemono {

std::string text_oracle(const OracleReport& r);

nlohmann::ordered_json json_oracle(const OracleReport& r);

/// The claims oracle: one line per claim (energy, degeneracy, label checks, the label from the
/// vectors), the unclaimed and doubly claimed manifolds, the lowest Landau level and the verdict;
/// JSON {"M", "Nd", "hamiltonian", "tolerance", "claims": [...], "missing", "claimed_twice",
/// "lowest_landau_level", "consistent", "verdict"}.
std::string text_claims(const ClaimsReport& r);
nlohmann::ordered_json json_claims(const ClaimsReport& r);

std::string text_corner_states(const SpectrumResult& s, const CornerReport& r);

nlohmann::ordered_json json_corner_states(const SpectrumResult& s, const CornerReport& r);

/// CSV rows "M,flux,energy" (one per eigenvalue) and JSON {Nd, hamiltonian, columns: [{M, flux, energies}]}.
std::string csv_butterfly(const std::vector<ButterflyColumn>& columns);

nlohmann::ordered_json json_butterfly(int nd, HamiltonianKind kind, const std::vector<ButterflyColumn>& columns);

}  // namespace cubemono

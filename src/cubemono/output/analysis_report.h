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

/// Vectors labelled without a claim (oracle --label-vectors): the span's Ritz values and residuals,
/// the certified manifold it lies in (1-based "manifold", null if none), its own label and bound,
/// the rotation's eigenvalues on it; JSON {"surface", "M", "Nd", "hamiltonian", "dimension",
/// "ritz_values", "residuals", "tolerance", "manifold", "nearest", "label", "label_bound",
/// "decomposition", "rotation", "rotation_eigenvalues", "rotation_invariance", "detail"}.
std::string text_vector_labels(const VectorLabelReport& r);
nlohmann::ordered_json json_vector_labels(const VectorLabelReport& r);

std::string text_corner_states(const SpectrumResult& s, const CornerReport& r);

nlohmann::ordered_json json_corner_states(const SpectrumResult& s, const CornerReport& r);

/// CSV rows "M,flux,energy" (one per eigenvalue) and JSON {Nd, hamiltonian, columns: [{M, flux, energies}]}.
std::string csv_butterfly(const std::vector<ButterflyColumn>& columns);

nlohmann::ordered_json json_butterfly(int nd, HamiltonianKind kind, const std::vector<ButterflyColumn>& columns);

}  // namespace cubemono

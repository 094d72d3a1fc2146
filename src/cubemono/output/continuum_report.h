#pragma once
/// \file continuum_report.h
/// Renderings of the continuum study (analysis/continuum.h): text for people, JSON for programs,
/// and the table of the lowest Landau level for M = 0..12 as LaTeX and CSV (tables/).
/// Numbers with an error bar are printed to the error bar's second significant digit, so that
/// what is printed is what the data supports.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cubemono/analysis/continuum.h"

namespace cubemono {

/// The value to the error bar's second significant digit: "19.7392077 +- 0.0000015" (fixed), or
/// "(-0.6 +- 1.3)e-06" when both are below 1e-3; `latex`: "\\pm" and "\\times 10^{-6}" instead
/// (for math mode).
std::string format_with_error(double value, double error, bool latex = false);

/// A value whose distance to the exact one is below `bound`, printed to the decade above the bound
/// (so the last digit is within one unit): 4.982299e-05 with bound 4e-11 is "4.98230e-05"; "0"
/// when it rounds to zero there. A bound that is not positive prints seven significant digits.
std::string format_to_bound(double value, double bound);

/// The ladder, one line per level (label, degeneracy, the energy at each N_d, the continuum value
/// with its error bar, the observed order and the model, the nearest Landau level), and the lowest
/// Landau level (each splitting, the mean minus B, the verdict with its reason).
std::string text_continuum(const ContinuumStudy& s);
/// {"M", "hamiltonian", "group", "Nd": [...], "h": [...], "levels": [{"label", "degeneracy",
/// "energies" (per N_d, null where not found), "continuum", "error", "order", "local_orders",
/// "model", "landau_n", "landau_offset"}], "lll": {"manifolds", "splittings": [{"between": [a, b],
/// "values", "continuum", "error", "order"}], "mean_minus_B": {"values", "continuum", "error",
/// "order"}, "verdict", "note"}, "seconds"}; next to each "energies" and "values" a "bounds" list,
/// per N_d the residual bound on that value (Weyl), 0 where there is no value. A quantity whose
/// fit failed has null continuum and error and a "note".
nlohmann::ordered_json json_continuum(const ContinuumStudy& s);

/// The continuum table of the lowest Landau level, one row per M: its manifolds, the largest
/// splitting at the finest N_d, each splitting and the mean minus pi M/3 in the continuum with
/// error bars, and the verdict.
std::string latex_continuum_table(const std::vector<ContinuumStudy>& studies);
/// The same as CSV, one row per quantity:
/// M,quantity,between,finest_Nd,at_finest_Nd,bound,continuum,error,order,verdict
/// (quantity "splitting" or "mean_minus_B"; M = 0..3 have one irrep and only the mean). at_finest_Nd
/// is printed by format_to_bound with `bound`, its residual bound: digits beyond the solver's
/// accuracy would show only the order of the floating-point sums.
std::string csv_continuum_table(const std::vector<ContinuumStudy>& studies);

}  // namespace cubemono

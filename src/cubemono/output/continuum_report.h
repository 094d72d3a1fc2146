#pragma once
/// \file continuum_report.h
/// Renderings of the continuum study (analysis/continuum.h): text for people, JSON for programs,
/// and the table of the lowest Landau level for M = 0..12 as LaTeX and CSV (tables/).
/// Numbers with an error bar are printed to the error bar's second significant digit, values at
/// one N_d to the decade of their residual bound, bounds on the decade grid (output/format.h), so
/// that what is printed is what the data supports on every machine. A quantity that is zero to
/// rounding at every N_d (Extrapolation::zero_to_rounding) is printed as that, "|x| < 1e-10",
/// never as an extrapolated noise.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cubemono/analysis/continuum.h"

namespace cubemono {

/// The ladder, one line per level (label, degeneracy, the energy at each N_d, the continuum value
/// with its error bar, the observed order and the model, the nearest Landau level), and the lowest
/// Landau level (each splitting, the mean minus B, the verdict with its reason).
std::string text_continuum(const ContinuumStudy& s);
/// {"M", "hamiltonian", "group", "Nd": [...], "h": [...], "levels": [{"label", "degeneracy",
/// "energies" (per N_d, null where not found), "continuum", "error", "order", "local_orders",
/// "model", "landau_n", "landau_offset"}], "lll": {"manifolds", "splittings": [{"between": [a, b],
/// "values", "continuum", "error", "order"}], "mean_minus_B": {"values", "continuum", "error",
/// "order"}, "verdict", "detail"}, "seconds"}; next to each "energies" and "values" a "bounds" list,
/// per N_d the residual bound on that value (Weyl), 0 where there is no value. A quantity whose
/// fit failed has null continuum and error and a "detail"; one that is zero to rounding has
/// "zero_to_rounding": true, continuum 0 and as error the bound on |x|. Numbers in full double
/// precision (the JSON is for programs; the bounds say which digits hold).
nlohmann::ordered_json json_continuum(const ContinuumStudy& s);
/// One study as json_continuum, several as an array of them.
nlohmann::ordered_json json_continuum(const std::vector<ContinuumStudy>& studies);

/// The continuum table of the lowest Landau level, one row per M: its manifolds, the largest
/// splitting at the finest N_d, each splitting and the mean minus pi M/3 in the continuum with
/// error bars, and the verdict.
std::string latex_continuum_table(const std::vector<ContinuumStudy>& studies);
/// The same as CSV, one row per quantity:
/// M,quantity,between,finest_Nd,at_finest_Nd,bound,continuum,error,order,verdict
/// (quantity "splitting" or "mean_minus_B"; M = 0..3 have one irrep and only the mean). `bound` is
/// the residual bound of at_finest_Nd on the decade grid (1e-10: below 1e-10), and at_finest_Nd is
/// printed to that decade (format_to_bound): digits beyond the solver's accuracy would show only
/// the order of the floating-point sums. continuum and error have the error bar's two significant
/// digits and the value the same last place; a quantity zero to rounding has continuum 0, as error
/// its bound on the decade grid and no order.
std::string csv_continuum_table(const std::vector<ContinuumStudy>& studies);

}  // namespace cubemono

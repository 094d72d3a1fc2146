#pragma once
/// \file extrapolation.h
/// Extrapolation of a lattice quantity v(h), known at several mesh sizes h = 1/(N_d - 1), to the
/// continuum h -> 0, with an error bar and the leading order found from the data, not assumed.
///
/// Order. For three consecutive points the *local order* p solves
///   (v_i - v_{i+1}) / (v_{i+1} - v_{i+2}) = (h_i^p - h_{i+1}^p) / (h_{i+1}^p - h_{i+2}^p),
/// the exponent of a pure power law v = v_0 + c h^p through the three (found by bisection; NaN when
/// no p in [0.1, 8] fits). A clean h^2 error gives local orders that sit at 2; an h^2 log h term
/// gives orders that creep up towards 2 from below like 2 + 1/log h; a corner singularity would
/// show a fractional order. `order` is the local order of the three finest points.
///
/// Models. Three families of least-squares fits v = v_0 + sum_k c_k b_k(h) are tried on all points:
///   powers    b = h^2, h^3, h^4 (, h^5)
///   log       b = h^2 log h, h^2, h^3 (, h^4)
///   observed  b = h^p, h^(p+1), h^(p+2) (, h^(p+3)), p the observed order
/// each with three terms (fewer when there are too few points). The family with the smallest RMS
/// residual gives `value`.
///
/// Error bar: the value's uncertainty from
///   - the fit: the standard error of v_0 under the RMS residual;
///   - stability: how far v_0 moves when the coarsest point is dropped, and when one more term is
///     fitted (or one fewer, with too few points to add one);
///   - the model: how far the other families' v_0 lie, unless a family's RMS is more than 30 times
///     the best one's. Over h = 1/16..1/80 a few times smaller RMS does not prove the asymptotic
///     form (a splitting of the M = 11 lowest Landau level fits h^2 log h several times better than
///     powers, and extrapolates 0.3% of its finest value below zero with it);
/// error = value_error + fit + max(stability, model). This is an estimate of the truncation
/// error, not a rigorous bound: it assumes v is smooth enough in h that the terms left out are
/// smaller than the spread of the models kept. (The check that it is honest: the A2 level of
/// M = 0, exactly 2 pi^2 in the continuum, tests/analysis/test_continuum.cpp.)
#include <string>
#include <vector>

namespace cubemono {

struct Extrapolation {
  double value = 0;                 // continuum estimate v_0 (NaN if not ok)
  double error = 0;                 // error bar (see above; NaN if not ok)
  double order = 0;                 // observed leading order: local order of the three finest points
  std::vector<double> local_orders; // of each consecutive triple, coarse to fine (NaN: none fits)
  std::string model;                // the chosen basis, e.g. "h^2, h^3, h^4"
  double rms = 0;                   // RMS residual of the chosen fit
  double fit_error = 0;             // standard error of v_0
  double drop_shift = 0;            // |v_0 without the coarsest point - v_0|
  double order_shift = 0;           // |v_0 with one term more (or fewer) - v_0|
  double model_shift = 0;           // largest |other family's v_0 - v_0| over families not excluded
  int degrees_of_freedom = 0;       // points minus unknowns of the chosen fit
  bool ok = false;                  // enough points (at least kMinExtrapolationPoints) and finite data
  bool zero_to_rounding = false;    // every value within its bound of 0: nothing fitted, value 0
  std::string detail;                 // why not ok
};

/// Points needed: four unknowns of a three-term fit plus one, so that dropping a point still fits.
constexpr std::size_t kMinExtrapolationPoints = 5;

/// Local order of each consecutive triple (see the file comment).
std::vector<double> local_orders(const std::vector<double>& h, const std::vector<double>& v);

/// Extrapolates v(h) to h = 0.
/// \param h mesh sizes, strictly decreasing (coarse to fine), all in (0, 1).
/// \param v the values at those h.
/// \param value_error a bound on the error of each v (added to the error bar).
/// \returns value, error bar, observed order and the fits' details; ok = false (with a note) when
///          there are fewer than kMinExtrapolationPoints points or a value is not finite.
/// \pre h and v the same length, h strictly decreasing in (0, 1) (std::invalid_argument otherwise).
Extrapolation extrapolate_to_zero(const std::vector<double>& h, const std::vector<double>& v, double value_error = 0);

/// The same with a bound on the error of each value. A quantity with |v_i| <= value_errors[i] at
/// every h is zero to rounding (the constant ground state of M = 0, say): its digits are sums of
/// rounding errors, whose fit would be noise that changes from one processor to the next, so
/// nothing is fitted. The result is then zero_to_rounding, ok, with value 0, error
/// max_i (|v_i| + value_errors[i]) (each exact value is within it of 0), no order and model
/// "zero within its bounds at every h". Otherwise it is extrapolate_to_zero(h, v, max_i value_errors[i]).
/// \pre value_errors as long as v, each >= 0 (std::invalid_argument otherwise).
Extrapolation extrapolate_to_zero(const std::vector<double>& h, const std::vector<double>& v,
                                  const std::vector<double>& value_errors);

}  // namespace cubemono

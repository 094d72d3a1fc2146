#pragma once
/// \file format.h
/// How cubemono prints floating-point numbers for people: only the digits a bound supports, and
/// quantities at the level of rounding (residuals, the bounds made of them) on a fixed grid, so
/// that a rendering does not change when another processor, compiler or vector unit sums in
/// another order. What is left is a value that straddles a rounding boundary, which moves its last
/// digit by one unit; the tests compare renderings by meaning and allow for exactly that
/// (tests/numdiff.h).
///
///   fixed(x, d)              x with d decimals, never "-0.000": a value that rounds to zero has
///                            no sign (the sign of 1e-13 is rounding, not physics)
///   bound_ceiling(b)         b rounded up to one significant digit on the grid 1, 2, 5 times a
///                            power of ten, so that it stays a bound: 3.4e-11 -> 5e-11,
///                            6e-11 -> 1e-10, 1.2e-10 -> 2e-10 (residuals of 4e-11 and 4.9e-11
///                            on two machines print alike; a coarser grid than 1..9, a finer one
///                            than decades)
///   bound_text(b)            bound_ceiling(b) as "5e-11"
///   decade_ceiling(b)        the smallest power of ten above b: 3.4e-11 -> 1e-10, 1e-10 -> 1e-9
///   supported_unit(b)        the finest place value printed for a value with bound b:
///                            decade_ceiling(10 b). Another machine's value differs from this
///                            one's by at most the two bounds, and its bound may be a few times
///                            this one's (2.9x measured between g++ and clang builds); a unit ten
///                            times the bound keeps that difference to a fraction of the last digit
///   format_to_bound(v, b)    v rounded to supported_unit(b): (4.982299e-05, 4e-11) ->
///                            "4.9823e-05"; "0" when v rounds to zero there
///   significant(v, n, b)     v to n significant digits ("%.{n-1}e"), or fewer when the bound b does
///                            not support them: the last place is never finer than
///                            supported_unit(b) (format_to_bound then)
///   format_with_error(v, e)  v to the second significant digit of its error bar e
///   general(x, n)            x to n significant digits in %g style, for data files a program
///                            reads (figures' CSV), where the digits are the double's, not a claim
#include <string>

namespace cubemono {

std::string fixed(double x, int decimals);
/// fixed() with its sign always written ("+0.000000" for -1e-12, whose "-0.000000" fixed drops):
/// the imaginary part of "a+bi".
std::string signed_fixed(double x, int decimals);
/// \pre bound > 0 and finite (otherwise returns bound), as for decade_ceiling.
double bound_ceiling(double bound);
/// "5e-11"; a bound that is not positive and finite prints as "%g" of itself.
std::string bound_text(double bound);
double decade_ceiling(double bound);
double supported_unit(double bound);
/// A bound that is not positive and finite prints seven significant digits.
std::string format_to_bound(double value, double bound);
std::string significant(double value, int digits, double bound);
/// "19.7392065 +- 0.0000078" (fixed), or "(-0.6 +- 1.3)e-06" when both are below 1e-3; `latex`:
/// "\\pm" and "\\times 10^{-6}" instead (for math mode). An error that is not positive and finite
/// prints ten significant digits of the value.
std::string format_with_error(double value, double error, bool latex = false);
std::string general(double x, int digits);

}  // namespace cubemono

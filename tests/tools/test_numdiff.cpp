// The comparison by meaning that guards the floating-point artefacts (tests/numdiff.h): it must let
// through what another machine's rounding changes and nothing else.
#include "numdiff.h"
#include "test_support.h"

using cubemono::test::FieldKind;
using cubemono::test::FieldRule;
using cubemono::test::numdiff;
using cubemono::test::NumdiffRules;

TEST_CASE("numdiff: text exactly, numbers within their tolerance and one unit of the last digit", "[numdiff]") {
  NumdiffRules csv;
  csv.separator = ',';
  csv.fields = {{FieldKind::Text}, {FieldKind::Number, 0, 0, 2, 2.0}, {FieldKind::Number, 0, 0.8, -1, 0, false}};
  // The last digit straddling a rounding boundary, a bound one grid step up: allowed.
  CHECK(numdiff("4,-2.041782e-04,5e-11\n", "4,-2.041781e-04,1e-10\n", csv).empty());
  // Two units of the last digit with a bound far below them: refused.
  CHECK(numdiff("4,-2.041782e-04,5e-11\n", "4,-2.041779e-04,5e-11\n", csv).size() == 1);
  // The value printed to one digit fewer (its bound crossed a decade): within the coarser unit.
  CHECK(numdiff("4,-2.041782e-04,5e-11\n", "4,-2.04178e-04,2e-10\n", csv).empty());
  // A bound twenty times larger is refused, text differences are refused.
  CHECK(numdiff("4,1.5,5e-11\n", "4,1.5,2e-10\n", csv).empty());
  CHECK(numdiff("4,1.5,5e-11\n", "4,1.5,1e-09\n", csv).size() == 1);
  CHECK(numdiff("4,1.5,5e-11\n", "4,1.5,5e-10\n", csv).size() == 1);
  CHECK(numdiff("4,1.5,5e-11\n", "5,1.5,5e-11\n", csv).size() == 1);
  CHECK(numdiff("4,1.5,5e-11\n", "4,1.5,5e-11\n5,1,1\n", csv).size() == 1);

  NumdiffRules tex;
  tex.separator = '&';
  tex.other = {FieldKind::Mixed, 1e-9};
  // LaTeX scientific notation is read as numbers; a change of the error bar's decade is one.
  CHECK(numdiff("$(-1.1 \\pm 9.9)\\times 10^{-7}$\n", "$(-0.1 \\pm 1.0)\\times 10^{-6}$\n", tex).empty());
  CHECK(numdiff("$(-1.1 \\pm 3.2)\\times 10^{-6}$\n", "$(-1.4 \\pm 3.2)\\times 10^{-6}$\n", tex).size() == 1);
  CHECK(numdiff("$|x| < 2\\times 10^{-10}$\n", "$|x| < 5\\times 10^{-10}$\n", tex).empty());
  // Integers in a Mixed field are exact: T_1 is not T_2, and a degeneracy is not one more.
  CHECK(numdiff("$T_2$ (3) 4.175\n", "$T_1$ (3) 4.175\n", tex).size() == 1);
  CHECK(numdiff("$T_2$ (3) 4.175\n", "$T_2$ (4) 4.175\n", tex).size() == 1);
  CHECK(numdiff("2nd $T_1$ 4.175\n", "2nd $T_1$ 4.176\n", tex).empty());
  CHECK(numdiff("2nd $T_1$ 4.175\n", "2nd $T_1$ 4.177\n", tex).size() == 1);
}

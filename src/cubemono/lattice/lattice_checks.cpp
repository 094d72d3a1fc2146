// Everything lattice-check verifies for one (N_d, M), as one list of checks.
#include "cubemono/lattice/lattice_checks.h"

#include "cubemono/lattice/cube_lattice.h"
#include "cubemono/lattice/gauge_field.h"

namespace cubemono {

CheckList lattice_checks(int nd, const Rational& M) {
  CheckList r;
  CubeLattice l = cube_lattice(nd);
  r.append(lattice_structure_checks(l));
  GaugeField f = gauge_field(l, M);
  r.append(flux_checks(f));
  if (is_integer(M)) {
    r.append(gauge_rotation_checks(f, gauge_rotations(f)));
  } else {
    r.add({"gauge-modified rotations", Verdict::Inconclusive,
           "not applicable: M = " + to_string(M) +
               " is not an integer, so the two patches do not stitch and no symmetry operators exist"});
  }
  return r;
}

}  // namespace cubemono

// Everything lattice-check verifies for one (N_d, M), as one list of checks.
#include "cubemono/lattice/lattice_checks.h"

#include <chrono>
#include <stdexcept>
#include <string>

#include "cubemono/lattice/cube_lattice.h"
#include "cubemono/lattice/gauge_field.h"

namespace cubemono {

CheckList lattice_checks(const Rational& M, int nd) {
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

std::vector<SweepRow> lattice_sweep(int ndmin, int ndmax, long Mmax, const std::function<void(const SweepRow&)>& done) {
  return checks_sweep(ndmin, ndmax, Mmax, [](int nd, const Rational& M) { return lattice_checks(M, nd); }, done);
}

std::vector<SweepRow> checks_sweep(int ndmin, int ndmax, long Mmax, const std::function<CheckList(int, const Rational&)>& checks,
                                   const std::function<void(const SweepRow&)>& done) {
  if (ndmin < 2 || ndmin > ndmax)
    throw std::invalid_argument("the smallest N_d must be in 2.." + std::to_string(ndmax) + ", got " + std::to_string(ndmin));
  if (Mmax < 0) throw std::invalid_argument("Mmax must be at least 0, got " + std::to_string(Mmax));
  std::vector<SweepRow> rows;
  for (int nd = ndmin; nd <= ndmax; ++nd) {
    const auto start = std::chrono::steady_clock::now();
    SweepRow row;
    row.nd = nd;
    for (long M = 0; M <= Mmax; ++M)
      if (!checks(nd, Rational(M)).holds()) row.failing.push_back(M);
    row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (done) done(row);
    rows.push_back(std::move(row));
  }
  return rows;
}

Verdict sweep_verdict(const std::vector<SweepRow>& rows) {
  if (rows.empty()) return Verdict::Inconclusive;
  for (const SweepRow& r : rows)
    if (!r.failing.empty()) return Verdict::Fails;
  return Verdict::Holds;
}

}  // namespace cubemono

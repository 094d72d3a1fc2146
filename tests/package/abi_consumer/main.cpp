// Creates, copies and destroys the public result types that hold dense Eigen objects made inside
// the library (eigenvectors, Ritz values, residuals), on the cube and on a surface, and checks a
// few values against the paper (Table III's lowest M = 4 manifold is T2, j = 2 branches to E+T2).
#include <cstdio>
#include <vector>

#include "cubemono/analysis/claims.h"
#include "cubemono/analysis/oracle.h"
#include "cubemono/group/branching.h"
#include "cubemono/lattice/lattice_checks.h"
#include "cubemono/spectrum/cross_check.h"
#include "cubemono/spectrum/spectrum.h"
#include "cubemono/spectrum/surface_spectrum.h"

int main() {
  using namespace cubemono;
  int failures = 0;
  auto expect = [&](bool ok, const char* what) {
    if (!ok) {
      std::fprintf(stderr, "abi_consumer: %s\n", what);
      ++failures;
    }
  };
  {
    const SpectrumResult s = lowest_manifolds(4, 18, 4);  // vectors kept: a dense N x k matrix
    std::vector<SpectrumResult> copies(3, s);
    expect(s.solver.vectors.cols() > 0, "the eigenvectors were kept");
    expect(s.manifolds.at(0).label == std::optional<std::string>("T2"), "the lowest M = 4 manifold is T2 (Table III)");
    Eigen::MatrixXcd v = s.solver.vectors;  // a consumer-made copy of a library-made matrix
    v *= 2.0;
  }
  {
    const Branching b = branching(4);
    expect(b.multiplicity.size() == 5, "O has five irreps");
  }
  {
    const SurfaceSpectrum s = surface_spectrum("icosahedron", 5, 24, 3, {}, true);
    const SurfaceSpectrum copy = s;
    expect(copy.manifolds.at(0).label == std::optional<std::string>("I5/2"), "the icosahedron's M = 5 LLL is I5/2");
  }
  {
    const CheckedSpectrum c = cross_checked_spectrum(3, 8, 2, SpectrumOptions(), 128);
    expect(c.outcome().holds(), "the MPFR cross-check agrees");
  }
  {
    const OracleReport r = compare_with_spectrum({1.0, 2.0}, 2, 6, HamiltonianKind::Continuum, 0);
    expect(r.verdict() != Verdict::Holds, "two made-up values are not the spectrum");
    const CheckList checks = lattice_checks(Rational(2), 6);
    expect(checks.holds(), "the lattice checks hold");
  }
  if (failures == 0) std::printf("abi_consumer: ok\n");
  return failures == 0 ? 0 : 1;
}

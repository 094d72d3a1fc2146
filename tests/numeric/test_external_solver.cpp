// The eigensolver with an external solver (EigenOptions::external, as the SLEPc backend plugs in):
// its count checked as the native one is, a count above the pairs found answered by asking for
// more, a solver without a count reported as uncounted. The fake solver here is a dense one that
// can be told to drop its lowest eigenvalue on the first call, and to count or not.
#include <algorithm>
#include <memory>

#include <Eigen/Eigenvalues>

#include "cubemono/numeric/eigensolver.h"
#include "test_support.h"

using namespace cubemono;

namespace {

struct Fake : ExternalEigensolver {
  bool counts = true;
  bool drop_first = false;   // the first solve misses the lowest eigenvalue
  long count_offset = 0;     // a wrong count, to see it refused
  mutable int solves = 0;

  struct Prepared : ExternalShiftInvert {
    const Fake& fake;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> dense;
    Prepared(const Fake& f, const SparseHermitian& h) : fake(f), dense(Eigen::MatrixXcd(h)) {}
    EigenResult lowest(std::size_t k, EigenResult r) override {
      const bool drop = fake.drop_first && fake.solves++ == 0;
      const Eigen::Index first = drop ? 1 : 0, n = dense.eigenvalues().size();
      const Eigen::Index kk = std::min<Eigen::Index>(static_cast<Eigen::Index>(k), n - first);
      r.values = dense.eigenvalues().segment(first, kk);
      r.vectors = dense.eigenvectors().middleCols(first, kk);
      r.residuals = Eigen::VectorXd::Constant(kk, 1e-14);
      r.next_value = first + kk < n ? dense.eigenvalues()[first + kk] : std::numeric_limits<double>::infinity();
      r.status = SolverStatus::Converged;
      r.detail = "fake";
      return r;
    }
    long count_below(double tau) override {
      if (!fake.counts) return -1;
      return static_cast<long>((dense.eigenvalues().array() < tau).count()) + fake.count_offset;
    }
  };
  std::unique_ptr<ExternalShiftInvert> prepare(const SparseHermitian& h, double) const override {
    return std::make_unique<Prepared>(*this, h);
  }
  std::string name() const override { return "a fake external solver"; }
};

// A Hermitian path graph with complex hoppings and distinct diagonal: simple eigenvalues.
SparseHermitian chain(int n) {
  SparseHermitian h(n, n);
  std::vector<Eigen::Triplet<std::complex<double>>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 0.05 * i);
    if (i + 1 < n) {
      const std::complex<double> v = std::polar(0.4, 0.3 * i);
      t.emplace_back(i, i + 1, v);
      t.emplace_back(i + 1, i, std::conj(v));
    }
  }
  h.setFromTriplets(t.begin(), t.end());
  return h;
}

}  // namespace

TEST_CASE("external solver: its count is checked, and a missed eigenvalue is found by asking for more", "[eigensolver]") {
  const SparseHermitian h = chain(300);
  const Eigen::VectorXd exact = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>(Eigen::MatrixXcd(h)).eigenvalues();
  auto fake = std::make_shared<Fake>();
  fake->drop_first = true;
  EigenOptions opt;
  opt.external = fake;
  const EigenResult r = lowest_eigenpairs(h, 6, opt);
  REQUIRE(r.status == SolverStatus::Converged);
  CHECK(fake->solves == 2);  // the count saw the dropped value and the solver asked again
  REQUIRE(r.values.size() >= 6);
  for (Eigen::Index i = 0; i < 6; ++i) CHECK(r.values[i] == Approx(exact[i]).margin(1e-12));
  CHECK(r.inertia_count == static_cast<long>((exact.array() < r.inertia_shift).count()));
  CHECK(r.detail.find("no backward-error bound") != std::string::npos);
}

TEST_CASE("external solver: a count that disagrees is a mismatch, a solver that cannot count is uncounted", "[eigensolver]") {
  const SparseHermitian h = chain(300);
  auto wrong = std::make_shared<Fake>();
  wrong->count_offset = -1;  // fewer below tau than the pairs found: nothing to ask for, a mismatch
  EigenOptions opt;
  opt.external = wrong;
  CHECK(lowest_eigenpairs(h, 6, opt).status == SolverStatus::InertiaMismatch);
  auto mute = std::make_shared<Fake>();
  mute->counts = false;
  mute->drop_first = true;  // missed, and nothing can tell
  opt.external = mute;
  const EigenResult r = lowest_eigenpairs(h, 6, opt);
  CHECK(r.status == SolverStatus::Converged);
  CHECK(r.inertia_count == -1);
  CHECK(r.detail.find("not counted") != std::string::npos);
}

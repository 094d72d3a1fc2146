#pragma once
// What the claims tests' own dense solvers (test_claims.cpp for the cube, test_surface_claims.cpp
// for the triangle meshes) find, and the claims made of it.
#include <cmath>
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include "cubemono/analysis/claims.h"

namespace cubemono::test {

struct IndependentManifold {
  double energy;
  std::size_t degeneracy;
  std::string label;
  Eigen::MatrixXcd vectors;
};

/// A gauge-modified rotation (site permutation, phase chi/D at the target site) as a dense matrix,
/// U[R i, i] = exp(i pi chi(R i)/D): written out here, not taken from the library's sparse one.
inline Eigen::MatrixXcd dense_operator(const std::vector<int>& image, const std::vector<long long>& phase, long long D) {
  const auto n = static_cast<Eigen::Index>(image.size());
  Eigen::MatrixXcd m = Eigen::MatrixXcd::Zero(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const int r = image[static_cast<std::size_t>(i)];
    m(r, i) = std::polar(1.0, M_PI * static_cast<double>(phase[static_cast<std::size_t>(r)]) / static_cast<double>(D));
  }
  return m;
}

/// The first `count` manifolds of a dense diagonalization: eigenvalues grouped where neighbours
/// differ by less than 1e-6, each group's vectors labelled by label(V).
template <class Label>
std::vector<IndependentManifold> grouped_manifolds(const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>& es, std::size_t count,
                                                   Label label) {
  std::vector<IndependentManifold> out;
  Eigen::Index i = 0;
  while (out.size() < count) {
    Eigen::Index j = i + 1;
    while (j < es.eigenvalues().size() && es.eigenvalues()[j] - es.eigenvalues()[j - 1] < 1e-6) ++j;
    const Eigen::MatrixXcd v = es.eigenvectors().middleCols(i, j - i);
    out.push_back({es.eigenvalues().segment(i, j - i).mean(), static_cast<std::size_t>(j - i), label(v), v});
    i = j;
  }
  return out;
}

/// The manifolds as claims on `surface` ("cube" for the cube's lattice), with or without vectors.
inline ClaimSet claims_from(const std::string& surface, int nd, long M, const std::vector<IndependentManifold>& ms, bool with_vectors) {
  ClaimSet c;
  c.surface = surface;
  c.M = M;
  c.nd = nd;
  for (const IndependentManifold& m : ms) {
    Claim k{m.energy, m.degeneracy, m.label, std::nullopt};
    if (with_vectors) k.vectors = m.vectors;
    c.claims.push_back(k);
  }
  return c;
}

/// What the report of claims made by a correct solver says: every claim confirmed (its label and,
/// when given, its vectors' label within a bound below 1e-6), nothing missing, and the lowest
/// Landau level's content the branching rule's.
inline void check_confirmed(const ClaimsReport& r, bool vectors) {
  INFO(r.undecided);
  CHECK(r.verdict() == Verdict::Holds);
  CHECK(r.unclaimed.empty());
  REQUIRE(r.lowest_landau_level.has_value());
  CHECK(*r.lowest_landau_level == Verdict::Holds);
  for (const ClaimFinding& f : r.findings) {
    CHECK(f.label == Verdict::Holds);
    CHECK(f.vectors.has_value() == vectors);
    if (vectors && f.vectors) {
      CHECK(*f.vectors == Verdict::Holds);
      CHECK(f.vector_bound < 1e-6);
    }
  }
}

}  // namespace cubemono::test

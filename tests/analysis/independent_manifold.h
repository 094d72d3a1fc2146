#pragma once
// What the claims tests' own dense solvers (test_claims.cpp for the cube, test_surface_claims.cpp
// for the triangle meshes) find, and the claims made of it.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "cubemono/analysis/claims.h"

namespace cubemono::test {

struct IndependentManifold {
  double energy;
  std::size_t degeneracy;
  std::string label;
  Eigen::MatrixXcd vectors;
};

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

}  // namespace cubemono::test

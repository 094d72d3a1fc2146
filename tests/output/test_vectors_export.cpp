#include <filesystem>
#include <fstream>
#include <memory>

#include <nlohmann/json.hpp>

#include "cubemono/io/npy.h"
#include "cubemono/output/vectors_export.h"
#include "test_support.h"

using namespace cubemono;

TEST_CASE("spectrum --vectors: each manifold's C4 eigenbasis read back is orthonormal, has the residual, and the C4 eigenvalues",
          "[vectors_export]") {
  for (long M : {4L, 5L}) {
    const int nd = 8;
    const SpectrumResult s = lowest_manifolds(M, nd, 4);
    const GaugeField f = gauge_field(Rational(M), nd);
    const auto dir = std::filesystem::temp_directory_path() / ("cubemono_vectors_" + std::to_string(test::rng()()));
    std::filesystem::create_directories(dir);
    for (const auto& [name, content] : vectors_export_files(s, f)) std::ofstream(dir / name, std::ios::binary) << content;
    const auto index = nlohmann::json::parse(test::read_file((dir / "index.json").string()));
    REQUIRE(index["manifolds"].size() == 4);
    const SparseComplex h = build_hamiltonian(f);
    const GaugeRotation c4 = gauge_generators(f).first;
    for (const auto& m : index["manifolds"]) {
      INFO("M = " << M << ", " << m["file"]);
      const Eigen::MatrixXcd v = read_npy_complex((dir / m["file"].get<std::string>()).string());
      REQUIRE(v.rows() == static_cast<Eigen::Index>(f.lattice->sites.size()));
      REQUIRE(v.cols() == m["degeneracy"].get<Eigen::Index>());
      CHECK((v.adjoint() * v - Eigen::MatrixXcd::Identity(v.cols(), v.cols())).norm() < 1e-12);
      const double e = m["energy"].get<double>();
      CHECK((h * v - e * v).norm() < 1e-8 * 8 * (nd - 1) * (nd - 1));  // residual target 1e-12 ||H||, spread 1e-10 ||H||
      for (Eigen::Index j = 0; j < v.cols(); ++j) {
        // (U_4 v)(R(i)) = exp(i pi phase(R(i))/D) v(i), against lambda_j v.
        const std::complex<double> lambda(m["lambda"][j][0].get<double>(), m["lambda"][j][1].get<double>());
        Eigen::VectorXcd uv = Eigen::VectorXcd::Zero(v.rows());
        for (Eigen::Index i = 0; i < v.rows(); ++i) uv[c4.image[i]] = unit_phase(c4.phase[c4.image[i]], f.D) * v(i, j);
        CHECK((uv - lambda * v.col(j)).norm() < 1e-9);
        // C4^4 = (-1)^M: lambda^4 = (-1)^M, and lambda is one of the four roots exp(i pi (M/4 + s/2)).
        CHECK(std::abs(std::pow(lambda, 4) - std::complex<double>(M % 2 ? -1.0 : 1.0)) < 1e-9);
      }
    }
    std::filesystem::remove_all(dir);
  }
}

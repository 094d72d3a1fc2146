// spectrum --backend slepc: the SLEPc/PETSc backend over MPI ranks against cubemono's own
// certified solver (an independent eigensolver: Krylov-Schur with MUMPS LU against block Lanczos
// with Eigen's LDL^T, and an independent count: MUMPS's real LDL^T of the 2N embedding against the
// complex LDL^T), or, in a build without SLEPc, the usage error that says so.
#include <cmath>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "test_support.h"
#include "tools/cli_runner.h"

namespace {

#if defined(CUBEMONO_HAVE_SLEPC)
// Open MPI refuses root without these (CI runs as root), and a machine with fewer cores than
// ranks needs --oversubscribe; shared-memory single copy needs ptrace rights a container may lack.
const std::string kMpirun = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " CUBEMONO_MPIEXEC
                            " -n 2 --oversubscribe --mca btl_vader_single_copy_mechanism none";

// The two reports hold the same manifolds: labels and degeneracies equal, energies within the
// residual target (each energy is within its residuals of an exact eigenvalue, Weyl; the target
// bounds both solvers' residuals, so two energies of one exact eigenvalue differ by at most twice it).
void expect_same_manifolds(const nlohmann::json& native, const nlohmann::json& slepc) {
  REQUIRE(native["manifolds"].size() == slepc["manifolds"].size());
  const double tolerance = 2 * native["solver"]["residual_tolerance"].get<double>();
  for (std::size_t i = 0; i < native["manifolds"].size(); ++i) {
    INFO("manifold " << i + 1);
    const auto& a = native["manifolds"][i];
    const auto& b = slepc["manifolds"][i];
    CHECK(a["label"] == b["label"]);
    CHECK(a["degeneracy"] == b["degeneracy"]);
    CHECK(std::abs(a["energy"].get<double>() - b["energy"].get<double>()) <= tolerance);
  }
}
#endif

}  // namespace

#if defined(CUBEMONO_HAVE_SLEPC)
TEST_CASE("spectrum --backend slepc on 2 MPI ranks: the labels and Sylvester count of the native solver, reported once", "[tools][slepc]") {
  for (const char* M : {"4", "3"}) {
    INFO("M = " << M);
    const std::string args = std::string("cubemono spectrum --M ") + M + " --Nd 40 --manifolds 5 --format json";
    const Result native = run(args);
    const Result slepc = run_under(kMpirun, args + " --backend slepc");
    REQUIRE(native.status == 0);
    REQUIRE(slepc.status == 0);
    // One JSON document: only rank 0 reports (two would not parse as one).
    const auto a = nlohmann::json::parse(native.out), b = nlohmann::json::parse(slepc.out);
    expect_same_manifolds(a, b);
    // Sylvester's count by MUMPS's real LDL^T of the embedding against the native complex LDL^T:
    // two factorizations of different matrices count the same eigenvalues below the common shift.
    CHECK(a["solver"]["sylvester_count"].get<long>() > 0);
    CHECK(b["solver"]["sylvester_count"] == a["solver"]["sylvester_count"]);
    CHECK(b["solver"]["detail"].get<std::string>().find("2 MPI ranks") != std::string::npos);
    CHECK(b["solver"]["detail"].get<std::string>().find("no backward-error bound") != std::string::npos);
  }
}

TEST_CASE("spectrum --backend slepc without mpirun: one rank, the same labels", "[tools][slepc]") {
  const std::string args = "cubemono spectrum --M 2 --Nd 30 --manifolds 4 --format json";
  const Result native = run(args), slepc = run(args + " --backend slepc");
  REQUIRE(slepc.status == 0);
  expect_same_manifolds(nlohmann::json::parse(native.out), nlohmann::json::parse(slepc.out));
  CHECK(nlohmann::json::parse(slepc.out)["solver"]["detail"].get<std::string>().find("1 MPI rank") != std::string::npos);
}

TEST_CASE("spectrum --backend slepc: the cube only", "[tools][slepc]") {
  expect_usage_error("cubemono spectrum --surface tetrahedron --M 2 --Nd 8 --manifolds 2 --backend slepc", "--backend");
}
#else
TEST_CASE("spectrum --backend slepc in a build without SLEPc: a usage error that says how to get it", "[tools][slepc]") {
  expect_usage_error("cubemono spectrum --M 4 --Nd 10 --manifolds 2 --backend slepc", "--backend slepc");
}
#endif

TEST_CASE("spectrum --backend: only native or slepc", "[tools]") {
  expect_usage_error("cubemono spectrum --M 4 --Nd 10 --manifolds 2 --backend petsc", "petsc");
}

#pragma once
/// \file command_reports.h
/// The reports of the command-line tools that combine several results (a header line, a verdict
/// line, JSON with the request's parameters), so that the tools only parse options and print.
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "cubemono/surface/surface_gauge_field.h"

#include "cubemono/analysis/butterfly.h"
#include "cubemono/analysis/corner_states.h"
#include "cubemono/analysis/oracle.h"
#include "cubemono/core/verdict.h"
#include "cubemono/exact/rational.h"
#include "cubemono/lattice/gauge_field.h"
#include "cubemono/lattice/lattice_checks.h"
#include "cubemono/spectrum/cross_check.h"

namespace cubemono {

/// lattice-check: the checks with a header and a verdict line; JSON {N_d, M, checks, verdict}.
std::string text_lattice_check(const Rational& M, int nd, const CheckList& checks);
nlohmann::ordered_json json_lattice_check(const Rational& M, int nd, const CheckList& checks);
/// One lattice-sweep line: "N_d = 4: M = 0..3 all PASS (0.01 s)" or "... FAIL at M = 1 3 (...)".
std::string text_sweep_line(const SweepRow& row, long Mmax);
/// The sweep's closing line: PASS when no row has a failing M, and the time of all rows.
std::string text_sweep_verdict(const std::vector<SweepRow>& rows);

/// dirac: the constraints the lattice puts on B and the resulting set.
std::string text_dirac(const CubeLattice& l, const DiracCondition& d);
nlohmann::ordered_json json_dirac(const CubeLattice& l, const DiracCondition& d);

/// lattice-check --surface and dirac --surface: the same on a triangle mesh (B = 2 pi M / F per face).
std::string text_surface_lattice_check(const std::string& surface, const Rational& M, int nd, const CheckList& checks);
nlohmann::ordered_json json_surface_lattice_check(const std::string& surface, const Rational& M, int nd, const CheckList& checks);
std::string text_surface_dirac(const std::string& surface, int nd, const SurfaceDiracCondition& d);
nlohmann::ordered_json json_surface_dirac(const std::string& surface, int nd, const SurfaceDiracCondition& d);

/// check-certificate: per file its verdict and checks; JSON [{file, passed, verdict, checks}].
using CertificateResults = std::vector<std::pair<std::string, CheckList>>;
std::string text_certificate_checks(const CertificateResults& results);
nlohmann::ordered_json json_certificate_checks(const CertificateResults& results);

/// spectrum with an optional cross-check (checks empty: none was run).
std::string text_spectrum_report(const SpectrumResult& s, const std::vector<CrossCheck>& checks, int bits);
nlohmann::ordered_json json_spectrum_report(const SpectrumResult& s, const std::vector<CrossCheck>& checks, int bits);
std::string csv_spectrum_report(const SpectrumResult& s, const std::vector<CrossCheck>& checks);

/// oracle: a header naming the problem, then text_oracle; JSON json_oracle with M, Nd, hamiltonian.
std::string text_oracle_report(const OracleReport& r);
nlohmann::ordered_json json_oracle_report(const OracleReport& r);

/// corners: a header naming the problem, then text_corner_states.
std::string text_corners_report(const SpectrumResult& s, const CornerReport& r);

/// butterfly of the torus: JSON {torus: [Lx, Ly], hamiltonian: "hofstadter", columns}.
nlohmann::ordered_json json_torus_butterfly(int lx, int ly, const std::vector<ButterflyColumn>& columns);
/// butterfly --surface: json_butterfly's columns with "surface", "Nd" and "hamiltonian": "hopping".
nlohmann::ordered_json json_surface_butterfly(const std::string& surface, int nd, const std::vector<ButterflyColumn>& columns);

/// "wrote DIR/NAME" per file written.
std::string text_wrote(const std::string& dir, const std::vector<std::pair<std::string, std::string>>& files);

}  // namespace cubemono

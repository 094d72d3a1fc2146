#pragma once
// The option groups several commands share, declared once: --format, and the spectrum request
// (--M, --Nd, --manifolds, --hofstadter | --onsite). Also how a command is shaped: declared on its
// CLI::App, it returns the function that runs it and gives the exit status.
#include <CLI/CLI.hpp>

#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/validators.h"
#include "cubemono/core/version.h"
#include "cubemono/lattice/cube_lattice.h"
#include "cubemono/lattice/hamiltonian.h"

namespace cubemono::cli {

/// A declared command: runs it and returns the exit status (0, 1; bad input throws, see run.h).
using Command = std::function<int()>;

inline void print(const std::string& s) { std::cout << s; }
/// A command's JSON on stdout, an object with cubemono's version and commit added as "cubemono"
/// (core/version.h), so that every JSON result says what made it.
inline void print_json(nlohmann::ordered_json j) {
  if (j.is_object()) j["cubemono"] = provenance();
  std::cout << j.dump(1) << "\n";
}

/// --format with the given choices, the first the default.
inline CLI::Option* format_option(CLI::App* sub, std::string& format, const std::vector<std::string>& choices) {
  format = choices.front();
  return sub->add_option("--format", format, "output format")->check(one_of(choices));
}

/// --M, --Nd, --manifolds and --hofstadter | --onsite, for the commands that solve.
struct SpectrumRequest {
  long M = 0;
  int nd = 0;
  long count = 0;
  bool hofstadter = false, onsite = false;
  HamiltonianKind kind() const {
    return hofstadter ? HamiltonianKind::Hofstadter : onsite ? HamiltonianKind::Onsite : HamiltonianKind::Continuum;
  }
};
/// The options of a request, for commands that make them optional or exclusive of others.
struct RequestOptions {
  CLI::Option *M = nullptr, *nd = nullptr, *hofstadter = nullptr, *onsite = nullptr;
};
inline RequestOptions add_spectrum_request(CLI::App* sub, SpectrumRequest& r, bool manifolds = true, bool required = true) {
  RequestOptions o;
  o.M = sub->add_option("--M", r.M, "monopole number m (flux B = m pi/3 per face)")->required(required)->check(integer_in(0, kMaxLatticeM));
  o.nd = sub->add_option("--Nd", r.nd, "grid points per face edge")->required(required)->check(integer_in(2, kMaxNd));
  if (manifolds)
    sub->add_option("--manifolds", r.count, "how many of the lowest manifolds")->required()->check(integer_in(1, kMaxManifolds));
  o.hofstadter = sub->add_flag("--hofstadter", r.hofstadter, "the pure hopping matrix -A_U (Sec. VI)");
  o.onsite = sub->add_flag("--onsite", r.onsite, "the hopping matrix with the diagonal restored, D - A_U");
  o.hofstadter->excludes(o.onsite);
  return o;
}

}  // namespace cubemono::cli

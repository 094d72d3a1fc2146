// Shard files: a task's share of a sharded sweep, with the request every shard must share.
#include "cubemono/output/shard_report.h"

#include "cubemono/lattice/hamiltonian.h"

namespace cubemono {

namespace {

nlohmann::ordered_json shard_header(const char* command, const nlohmann::ordered_json& request, Shard shard) {
  return {{"command", command}, {"index", shard.index}, {"count", shard.count}, {"request", request}};
}

}  // namespace

nlohmann::ordered_json butterfly_shard_request(const ButterflyRequest& r, long Mmin, long Mmax) {
  return {{"surface", r.surface},
          {"torus", r.torus.lx > 0 ? nlohmann::ordered_json::array({r.torus.lx, r.torus.ly}) : nlohmann::ordered_json()},
          {"Nd", r.nd},
          {"hamiltonian", r.hamiltonian()},
          {"Mmin", Mmin},
          {"Mmax", Mmax}};
}

nlohmann::ordered_json json_butterfly_shard(const nlohmann::ordered_json& request, Shard shard, const std::vector<ButterflyColumn>& columns) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const ButterflyColumn& c : columns) list.push_back({{"M", c.M}, {"flux", c.flux}, {"energies", c.energies}});
  return {{"shard", shard_header("butterfly", request, shard)}, {"columns", list}};
}

nlohmann::ordered_json continuum_shard_request(const ContinuumOptions& options, const std::vector<long>& Ms) {
  return {{"surface", options.surface},
          {"hamiltonian", hamiltonian_kind_name(options.kind)},
          {"Ms", Ms},
          {"ladder", options.ladder},
          {"manifolds", options.manifolds}};
}

nlohmann::ordered_json json_continuum_shard(const nlohmann::ordered_json& request, Shard shard, const std::vector<ContinuumPoint>& points) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const ContinuumPoint& p : points) {
    nlohmann::ordered_json manifolds = nlohmann::ordered_json::array();
    for (const Manifold& m : p.spectrum.manifolds)
      manifolds.push_back({{"energy", m.energy},
                           {"degeneracy", m.degeneracy},
                           {"label", m.label ? nlohmann::ordered_json(*m.label) : nlohmann::ordered_json()},
                           {"max_residual", m.max_residual},
                           {"multiplicity", m.multiplicity}});
    list.push_back({{"M", p.M},
                    {"Nd", p.nd},
                    {"field_strength", p.field_strength},
                    {"seconds", p.seconds},
                    {"group", p.spectrum.group},
                    {"status", solver_status_name(p.spectrum.solver.status)},
                    {"detail", p.spectrum.solver.detail},
                    {"manifolds", manifolds}});
  }
  return {{"shard", shard_header("continuum", request, shard)}, {"points", list}};
}

}  // namespace cubemono

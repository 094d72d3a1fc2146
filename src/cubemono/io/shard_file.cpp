// The shards of a sweep read back, checked to be the whole sweep, each part once.
#include "cubemono/io/shard_file.h"

#include <map>
#include <stdexcept>

#include "cubemono/core/json_input.h"
#include "cubemono/io/bounded_file.h"
#include "cubemono/lattice/hamiltonian.h"

namespace cubemono {

namespace {

using Json = nlohmann::ordered_json;

SolverStatus parse_status(const std::string& name) {
  for (SolverStatus s : {SolverStatus::Converged, SolverStatus::NotConverged, SolverStatus::InertiaMismatch, SolverStatus::InertiaUndecided})
    if (solver_status_name(s) == name) return s;
  throw std::invalid_argument("status '" + name + "' is not a solver status");
}

ButterflyColumn read_column(const Json& c) {
  ButterflyColumn out;
  out.M = c.at("M").get<long>();
  out.flux = c.at("flux").get<double>();
  out.energies = c.at("energies").get<std::vector<double>>();
  return out;
}

ContinuumPoint read_point(const Json& p) {
  ContinuumPoint out;
  out.M = p.at("M").get<long>();
  out.nd = p.at("Nd").get<int>();
  out.field_strength = p.at("field_strength").get<double>();
  out.seconds = p.at("seconds").get<double>();
  SpectrumResult& s = out.spectrum;
  s.M = out.M;
  s.nd = out.nd;
  s.group = p.at("group").get<std::string>();
  s.solver.status = parse_status(p.at("status").get<std::string>());
  s.solver.detail = p.at("detail").get<std::string>();
  for (const Json& m : p.at("manifolds")) {
    Manifold man;
    man.energy = m.at("energy").get<double>();
    man.degeneracy = m.at("degeneracy").get<std::size_t>();
    if (!m.at("label").is_null()) man.label = m.at("label").get<std::string>();
    man.max_residual = m.at("max_residual").get<double>();
    man.multiplicity = m.at("multiplicity").get<std::vector<long>>();
    s.manifolds.push_back(std::move(man));
  }
  return out;
}

// The request every shard holds, as the library's types (output/shard_report.h writes it).
void read_request(const Json& request, ShardedSweep& sweep, const std::string& path) {
  const auto bad = [&](const char* what) { return std::invalid_argument(path + ": the request is not a sweep's (" + what + ")"); };
  try {
    if (sweep.command == "butterfly") {
      ButterflyRequest& r = sweep.butterfly;
      r.surface = request.at("surface").get<std::string>();
      r.nd = request.at("Nd").get<int>();
      if (!request.at("torus").is_null()) r.torus = {request.at("torus").at(0).get<int>(), request.at("torus").at(1).get<int>()};
      if (r.surface == "cube") r.kind = parse_hamiltonian_kind(request.at("hamiltonian").get<std::string>());
      sweep.Mmin = request.at("Mmin").get<long>();
      sweep.Mmax = request.at("Mmax").get<long>();
    } else {
      ContinuumOptions& options = sweep.continuum;
      options.surface = request.at("surface").get<std::string>();
      options.kind = parse_hamiltonian_kind(request.at("hamiltonian").get<std::string>());
      options.ladder = request.at("ladder").get<std::vector<int>>();
      options.manifolds = request.at("manifolds").get<std::size_t>();
      sweep.Ms = request.at("Ms").get<std::vector<long>>();
    }
  } catch (const Json::exception& e) {
    throw bad(e.what());
  } catch (const std::invalid_argument& e) {  // a Hamiltonian that is none
    throw bad(e.what());
  }
}

}  // namespace

ShardedSweep read_shards(const std::vector<std::string>& paths) {
  if (paths.empty()) throw std::invalid_argument("merge-shards: no shard files given");
  ShardedSweep sweep;
  Json request;                     // as every shard must hold it
  std::map<int, std::string> seen;  // index -> file
  int count = 0;
  std::map<std::pair<long, int>, std::string> items;  // (M, N_d), N_d = 0 for a butterfly column
  for (const std::string& path : paths) {
    const auto bad = [&](const std::string& what) { return std::invalid_argument(path + ": " + what); };
    Json j;
    try {
      j = parse_json_unique_keys<Json>(read_bounded_file(path, kMaxShardBytes, "shard file"));
      const Json& h = j.at("shard");
      const std::string command = h.at("command").get<std::string>();
      const int index = h.at("index").get<int>(), n = h.at("count").get<int>();
      if (command != "butterfly" && command != "continuum") throw bad("command '" + command + "' is not butterfly or continuum");
      if (sweep.command.empty()) {
        sweep.command = command;
        request = h.at("request");
        count = n;
      } else if (command != sweep.command || h.at("request") != request) {
        throw bad("a shard of another sweep than " + paths.front() + "'s (command or request differ)");
      } else if (n != count) {
        throw bad("one of " + std::to_string(n) + " shards, but " + paths.front() + " is one of " + std::to_string(count));
      }
      if (index < 0 || index >= count) throw bad("shard index " + std::to_string(index) + " outside 0.." + std::to_string(count - 1));
      if (!seen.emplace(index, path).second) throw bad("shard " + std::to_string(index) + " again (also " + seen[index] + ")");
      if (command == "butterfly") {
        for (const Json& c : j.at("columns")) {
          sweep.columns.push_back(read_column(c));
          if (!items.emplace(std::make_pair(sweep.columns.back().M, 0), path).second)
            throw bad("the column M = " + std::to_string(sweep.columns.back().M) + " again");
        }
      } else {
        for (const Json& p : j.at("points")) {
          sweep.points.push_back(read_point(p));
          const ContinuumPoint& q = sweep.points.back();
          if (!items.emplace(std::make_pair(q.M, q.nd), path).second)
            throw bad("the point M = " + std::to_string(q.M) + ", N_d = " + std::to_string(q.nd) + " again");
        }
      }
    } catch (const Json::exception& e) {
      throw bad(std::string("not a shard file (") + e.what() + ")");
    } catch (const DuplicateJsonKey& e) {
      throw bad(e.what());
    }
  }
  for (int k = 0; k < count; ++k)
    if (!seen.count(k)) throw std::invalid_argument("merge-shards: shard " + std::to_string(k) + " of " + std::to_string(count) + " is missing");
  read_request(request, sweep, paths.front());
  // Together, exactly the sweep's items, put in the order one process computes them.
  if (sweep.command == "butterfly") {
    std::map<long, const ButterflyColumn*> by_m;
    for (const ButterflyColumn& c : sweep.columns) by_m[c.M] = &c;
    std::vector<ButterflyColumn> ordered;
    for (long m = sweep.Mmin; m <= sweep.Mmax; ++m) {
      if (!by_m.count(m)) throw std::invalid_argument("merge-shards: no shard holds the column M = " + std::to_string(m));
      ordered.push_back(*by_m[m]);
    }
    if (ordered.size() != sweep.columns.size())
      throw std::invalid_argument("merge-shards: columns outside M = " + std::to_string(sweep.Mmin) + ".." + std::to_string(sweep.Mmax));
    sweep.columns = std::move(ordered);
  } else {
    std::map<std::pair<long, int>, const ContinuumPoint*> by_item;
    for (const ContinuumPoint& p : sweep.points) by_item[{p.M, p.nd}] = &p;
    std::vector<ContinuumPoint> ordered;
    for (long m : sweep.Ms)
      for (int nd : sweep.continuum.ladder) {
        if (!by_item.count({m, nd}))
          throw std::invalid_argument("merge-shards: no shard holds the point M = " + std::to_string(m) + ", N_d = " + std::to_string(nd));
        ordered.push_back(*by_item[{m, nd}]);
      }
    if (ordered.size() != sweep.points.size()) throw std::invalid_argument("merge-shards: points outside the request's M and N_d");
    sweep.points = std::move(ordered);
  }
  return sweep;
}

}  // namespace cubemono

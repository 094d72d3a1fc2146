// The shards of a sweep read back, checked to be the whole sweep, each part once.
#include "cubemono/io/shard_file.h"

#include <map>
#include <stdexcept>

#include "cubemono/core/json_input.h"
#include "cubemono/io/bounded_file.h"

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

}  // namespace

ShardedSweep read_shards(const std::vector<std::string>& paths) {
  if (paths.empty()) throw std::invalid_argument("merge-shards: no shard files given");
  ShardedSweep sweep;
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
        sweep.request = h.at("request");
        count = n;
      } else if (command != sweep.command || h.at("request") != sweep.request) {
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
  // Together, exactly the sweep's items, put in the order one process computes them.
  try {
    if (sweep.command == "butterfly") {
      const long first = sweep.request.at("Mmin").get<long>(), last = sweep.request.at("Mmax").get<long>();
      std::vector<ButterflyColumn> ordered;
      std::map<long, const ButterflyColumn*> by_m;
      for (const ButterflyColumn& c : sweep.columns) by_m[c.M] = &c;
      for (long m = first; m <= last; ++m) {
        if (!by_m.count(m)) throw std::invalid_argument("merge-shards: no shard holds the column M = " + std::to_string(m));
        ordered.push_back(*by_m[m]);
      }
      if (ordered.size() != sweep.columns.size()) throw std::invalid_argument("merge-shards: columns outside M = " + std::to_string(first) + ".." + std::to_string(last));
      sweep.columns = std::move(ordered);
    } else {
      const auto Ms = sweep.request.at("Ms").get<std::vector<long>>();
      const auto ladder = sweep.request.at("ladder").get<std::vector<int>>();
      std::map<std::pair<long, int>, const ContinuumPoint*> by_item;
      for (const ContinuumPoint& p : sweep.points) by_item[{p.M, p.nd}] = &p;
      std::vector<ContinuumPoint> ordered;
      for (long m : Ms)
        for (int nd : ladder) {
          if (!by_item.count({m, nd}))
            throw std::invalid_argument("merge-shards: no shard holds the point M = " + std::to_string(m) + ", N_d = " + std::to_string(nd));
          ordered.push_back(*by_item[{m, nd}]);
        }
      if (ordered.size() != sweep.points.size()) throw std::invalid_argument("merge-shards: points outside the request's M and N_d");
      sweep.points = std::move(ordered);
    }
  } catch (const Json::exception& e) {
    throw std::invalid_argument(paths.front() + ": the request is not a sweep's (" + std::string(e.what()) + ")");
  }
  return sweep;
}

}  // namespace cubemono

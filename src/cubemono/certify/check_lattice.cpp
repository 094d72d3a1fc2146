// The lattice certificate: recomputed from the stored sites, links, plaquettes and integer phases.
#include "cubemono/certify/checker_support.h"

namespace cubemono::checker {

// --- lattice: recomputed from the stored sites, links, plaquettes and integer phases -----------

struct StoredOperator {
  std::vector<int> image;
  std::vector<long long> phase;
};

long long mod2d(long long k, long long D) {
  long long r = k % (2 * D);
  return r < 0 ? r + 2 * D : r;
}

StoredOperator op_compose(const StoredOperator& a, const StoredOperator& b, long long D) {
  const std::size_t n = a.image.size();
  StoredOperator c;
  c.image.resize(n);
  c.phase.resize(n);
  std::vector<int> a_inv(n);
  for (std::size_t i = 0; i < n; ++i) a_inv[a.image[i]] = static_cast<int>(i);
  for (std::size_t i = 0; i < n; ++i) c.image[i] = a.image[b.image[i]];
  for (std::size_t r = 0; r < n; ++r) c.phase[r] = mod2d(a.phase[r] + b.phase[a_inv[r]], D);
  return c;
}

bool op_is_scalar(const StoredOperator& u, long long k) {
  for (std::size_t i = 0; i < u.image.size(); ++i)
    if (u.image[i] != static_cast<int>(i) || u.phase[i] != k) return false;
  return true;
}

void check_one_lattice(const Json& lat, Report& rep) {
  const long nd = lat.at("Nd").get<long>(), n = nd - 1;
  const std::string tag = "N_d = " + std::to_string(nd) + ": ";
  auto sites = lat.at("sites").get<std::vector<std::array<int, 3>>>();
  auto links = lat.at("links").get<std::vector<std::array<int, 2>>>();
  auto plaquettes = lat.at("plaquettes").get<std::vector<std::array<int, 4>>>();
  const long V = static_cast<long>(sites.size()), E = static_cast<long>(links.size()), F = static_cast<long>(plaquettes.size());
  std::map<std::array<int, 3>, int> where;
  bool surface = true;
  for (std::size_t i = 0; i < sites.size(); ++i) {
    where[sites[i]] = static_cast<int>(i);
    bool on = false, inside = true;
    for (int c : sites[i]) {
      on = on || c == 0 || c == n;
      inside = inside && c >= 0 && c <= n;
    }
    surface = surface && on && inside;
  }
  rep.add(surface && where.size() == sites.size() && V == 6 * nd * nd - 12 * nd + 8 && E == 12 * n * n && F == 6 * n * n &&
                V - E + F == 2,
            tag + "distinct surface sites, counts 6N_d^2-12N_d+8, 12(N_d-1)^2, 6(N_d-1)^2, and V-E+F = 2");
  std::map<std::pair<int, int>, int> link_of;  // ordered pair -> +-(link index + 1)
  std::vector<int> degree(sites.size(), 0);
  bool unit = true;
  for (std::size_t e = 0; e < links.size(); ++e) {
    int a = links[e][0], b = links[e][1];
    int dist = 0;
    for (int k = 0; k < 3; ++k) dist += std::abs(sites.at(a)[k] - sites.at(b)[k]);
    unit = unit && dist == 1 && !link_of.count({a, b});
    link_of[{a, b}] = static_cast<int>(e) + 1;
    link_of[{b, a}] = -(static_cast<int>(e) + 1);
    ++degree[a];
    ++degree[b];
  }
  bool coordination = true;
  for (std::size_t i = 0; i < sites.size(); ++i) {
    int extremes = 0;
    for (int c : sites[i]) extremes += (c == 0 || c == n) ? 1 : 0;
    coordination = coordination && degree[i] == (extremes == 3 ? 3 : 4);
  }
  rep.add(unit && coordination, tag + "links join nearest neighbours once each; coordination 4, 3 at the corners");
  bool outward = true;
  for (const auto& p : plaquettes) {
    std::array<int, 3> d1, d2;
    for (int k = 0; k < 3; ++k) {
      d1[k] = sites.at(p[1])[k] - sites.at(p[0])[k];
      d2[k] = sites.at(p[2])[k] - sites.at(p[1])[k];
    }
    std::array<int, 3> cross = {d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2], d1[0] * d2[1] - d1[1] * d2[0]};
    int axis = cross[0] != 0 ? 0 : (cross[1] != 0 ? 1 : 2);
    int level = sites.at(p[0])[axis];
    bool ok = std::abs(cross[axis]) == 1 && (level == 0 || level == n) && cross[axis] == (level == n ? 1 : -1);
    for (int k = 0; k < 4; ++k) ok = ok && link_of.count({p[k], p[(k + 1) % 4]}) && sites.at(p[k])[axis] == level;
    outward = outward && ok;
  }
  rep.add(outward, tag + "plaquettes are unit squares on the faces, counterclockwise about the outward normal");
  // The phase on i -> j, or -1 when the stored links do not join them (the claim then fails).
  auto theta_of = [&](const std::vector<long long>& theta, int a, int b, long long D) -> long long {
    auto it = link_of.find({a, b});
    if (it == link_of.end()) return -1;
    const int e = it->second;
    return e > 0 ? theta[e - 1] : mod2d(-theta[-e - 1], D);
  };
  // The rotations of the generators, on centred coordinates u = 2X - n.
  auto rotate = [&](const std::array<int, 3>& s, bool c4) {
    int u[3] = {2 * s[0] - static_cast<int>(n), 2 * s[1] - static_cast<int>(n), 2 * s[2] - static_cast<int>(n)};
    int v[3];
    if (c4) {  // pi/2 about z: (x, y, z) -> (-y, x, z)
      v[0] = -u[1];
      v[1] = u[0];
      v[2] = u[2];
    } else {  // 2pi/3 about (1,1,1): (x, y, z) -> (z, x, y)
      v[0] = u[2];
      v[1] = u[0];
      v[2] = u[1];
    }
    return std::array<int, 3>{(v[0] + static_cast<int>(n)) / 2, (v[1] + static_cast<int>(n)) / 2, (v[2] + static_cast<int>(n)) / 2};
  };
  for (const Json& field : lat.at("fields")) {
    const long long M = field.at("M").get<long long>(), D = field.at("D").get<long long>();
    const std::string ftag = tag + "M = " + std::to_string(M) + ": ";
    auto theta = field.at("theta").get<std::vector<long long>>();
    bool flux = theta.size() == links.size();
    // B/(N_d-1)^2 over pi is M/(3 n^2); as a numerator over D it must be an integer.
    Rational phi = Rational(static_cast<long>(M)) / Rational(3 * n * n) * static_cast<long>(D);
    flux = flux && is_integer(phi);
    long long phi_k = flux ? mod2d(phi.get_num().get_si(), D) : 0;
    for (const auto& p : plaquettes) {
      long long sum = 0;
      for (int k = 0; k < 4 && flux; ++k) {
        const long long t = theta_of(theta, p[k], p[(k + 1) % 4], D);
        flux = t >= 0;
        sum += t;
      }
      flux = flux && mod2d(sum, D) == phi_k;
    }
    rep.add(flux, ftag + "every plaquette carries B/(N_d-1)^2 = M pi/(3(N_d-1)^2) mod 2pi");
    StoredOperator gens[2];
    bool commute = true;
    for (int g = 0; g < 2; ++g) {
      const Json& op = field.at(g == 0 ? "C4" : "C3");
      gens[g].image = op.at("image").get<std::vector<int>>();
      gens[g].phase = op.at("phase").get<std::vector<long long>>();
      for (std::size_t i = 0; i < sites.size(); ++i) {
        auto it = where.find(rotate(sites[i], g == 0));
        commute = commute && it != where.end() && gens[g].image[i] == it->second;
      }
      for (std::size_t e = 0; e < links.size() && commute; ++e) {
        int i = links[e][0], j = links[e][1], ri = gens[g].image[i], rj = gens[g].image[j];
        commute = theta_of(theta, ri, rj, D) >= 0 &&
                  mod2d(theta_of(theta, ri, rj, D) - theta[e] - gens[g].phase[rj] + gens[g].phase[ri], D) == 0 &&
                  degree[ri] == degree[i];
      }
    }
    rep.add(commute, ftag + "C4 and C3 permute sites by their rotations and commute with H link by link");
    bool rule = true;
    for (std::size_t i = 0; i < sites.size(); ++i)
      if (sites[i][2] == n) rule = rule && gens[0].phase[i] == mod2d(M * D / 4, D) && (M * D) % 4 == 0;
    rep.add(rule, ftag + "C4 acts as exp(i pi M/4) on the top face");
    const long long z = mod2d(M * D, D);
    StoredOperator c4sq = op_compose(gens[0], gens[0], D), c43 = op_compose(gens[0], gens[1], D);
    bool relations = op_is_scalar(op_compose(c4sq, c4sq, D), z) &&
                     op_is_scalar(op_compose(op_compose(gens[1], gens[1], D), gens[1], D), z) &&
                     op_is_scalar(op_compose(c43, c43, D), z);
    rep.add(relations, ftag + "C4^4 = C3^3 = (C4 C3)^2 = (-1)^M");
    // The group generated: closure of {1} under right multiplication by the generators.
    std::set<std::pair<std::vector<int>, std::vector<long long>>> seen;
    StoredOperator id{std::vector<int>(sites.size()), std::vector<long long>(sites.size(), 0)};
    for (std::size_t i = 0; i < sites.size(); ++i) id.image[i] = static_cast<int>(i);
    std::vector<StoredOperator> frontier{id};
    seen.insert({id.image, id.phase});
    while (!frontier.empty() && seen.size() <= 100) {
      std::vector<StoredOperator> next;
      for (const StoredOperator& x : frontier)
        for (const StoredOperator& g : gens) {
          StoredOperator y = op_compose(x, g, D);
          if (seen.insert({y.image, y.phase}).second) next.push_back(y);
        }
      frontier = next;
    }
    std::size_t expected = M % 2 == 1 ? 48 : 24;
    rep.add(seen.size() == expected,
              ftag + "the generated group has " + std::to_string(seen.size()) + " elements (" +
                  (M % 2 == 1 ? "2O, with -1 acting as -1" : "O") + ")");
  }
}

void check_lattice(const StreamedEntries& entries, Report& rep) {
  entries([&](std::size_t, const Json& lat) { check_one_lattice(lat, rep); });
}

}  // namespace cubemono::checker

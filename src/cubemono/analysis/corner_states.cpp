#include "cubemono/analysis/corner_states.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <stdexcept>

#include "cubemono/group/character_table.h"

namespace cubemono {

namespace {

// exp(i pi k/3) = a + i b sqrt3 for k = 0..5, as exact rationals (a, b).
std::pair<Rational, Rational> sixth_root(long k) {
  static const long twice[6][2] = {{2, 0}, {1, 1}, {-1, 1}, {-2, 0}, {-1, -1}, {1, -1}};
  return {make_rational(twice[k][0], 2), make_rational(twice[k][1], 2)};
}

}  // namespace

CornerPrediction corner_prediction(const GaugeField& f, const std::vector<GaugeRotation>& ops) {
  const CubeLattice& l = *f.lattice;
  const long M = f.M.get_num().get_si();
  CornerPrediction p;
  const std::vector<int> degree = coordination(l);
  for (std::size_t i = 0; i < degree.size(); ++i)
    if (degree[i] == 3) p.corners.push_back(static_cast<int>(i));
  if (p.corners.size() != 8) throw std::logic_error("corner_prediction: the lattice has " + std::to_string(p.corners.size()) + " corners");
  const CubeGroup& g = group_for_monopole(M);
  const CharacterTable& t = cached_character_table(g);
  for (int winding = 0; winding < 3; ++winding) {
    CornerInduced ind;
    ind.l = winding;
    for (int e : class_operator_indices(g)) {
      const GaugeRotation& u = ops.at(e);
      const Quat& q = u.element;
      Rational re(0), im(0);
      for (int c : p.corners) {
        if (u.image[c] != c) continue;
        // The gauge phase exp(i pi r) at the fixed corner, r = chi / D: 3r must be an integer.
        Rational three_r = make_rational(3 * (u.phase[c] % (2 * f.D)), f.D);
        if (three_r.get_den() != 1) throw std::logic_error("corner_prediction: a corner phase is not a sixth root of unity");
        // The turn about the outward diagonal through c, in thirds of a full turn: q = cos(a/2) +
        // sin(a/2) n with a = 2pi/3 (w = 1/2) or 4pi/3 (w = -1/2), its sense the sign of n . c.
        long turn = 0;
        if (!(q.w == QSqrt2(1) || q.w == QSqrt2(-1))) {
          const auto& site = l.sites[c];
          QSqrt2 along = q.x * QSqrt2(2L * site[0] - l.n > 0 ? 1 : -1) + q.y * QSqrt2(2L * site[1] - l.n > 0 ? 1 : -1) +
                         q.z * QSqrt2(2L * site[2] - l.n > 0 ? 1 : -1);
          const long base = q.w == QSqrt2(make_rational(1, 2)) ? 1 : q.w == QSqrt2(make_rational(-1, 2)) ? 2 : 0;
          if (base == 0 || along.sign() == 0) throw std::logic_error("corner_prediction: a corner is fixed by a rotation that is not threefold");
          turn = along.sign() * base;
        }
        // exp(i pi r) exp(2 pi i l turn / 3) = exp(i pi k / 3) with k = 3r + 2 l turn.
        long k = (three_r.get_num().get_si() + 2 * winding * turn) % 6;
        auto [a, b] = sixth_root(k < 0 ? k + 6 : k);
        re += a;
        im += b;
      }
      if (im != 0 || re.get_den() != 1) throw std::logic_error("corner_prediction: the corner character is not an integer");
      ind.character.push_back(re.get_num().get_si());
    }
    for (std::size_t i = 0; i < t.irr.size(); ++i) {
      QSqrt2 n;
      for (std::size_t c = 0; c < t.irr[i].size(); ++c) n += QSqrt2(t.class_sizes[c] * ind.character[c]) * t.irr[i][c];
      n /= QSqrt2(t.order);
      if (!n.is_rational() || n.rational_part().get_den() != 1 || n.sign() < 0)
        throw std::logic_error("corner_prediction: the corner character does not decompose into irreps");
      ind.multiplicity.push_back(n.rational_part().get_num().get_si());
    }
    ind.label = irrep_label(M, ind.multiplicity);
    p.induced.push_back(ind);
  }
  return p;
}

std::vector<int> corner_region(const CubeLattice& l, int radius) {
  // Graph distance to the nearest corner (the sites with three links), breadth first from all eight.
  const LinkIndex links(l);
  const std::size_t n = l.sites.size();
  std::vector<int> distance(n, -1);
  std::deque<int> queue;
  for (std::size_t i = 0; i < n; ++i) {
    if (links.neighbours(static_cast<int>(i)).size() == 3) {
      distance[i] = 0;
      queue.push_back(static_cast<int>(i));
    }
  }
  while (!queue.empty()) {
    const int i = queue.front();
    queue.pop_front();
    for (const auto& [j, e] : links.neighbours(i))
      if (distance[j] < 0) {
        distance[j] = distance[i] + 1;
        queue.push_back(j);
      }
  }
  std::vector<int> region;
  for (std::size_t i = 0; i < n; ++i)
    if (distance[i] <= radius) region.push_back(static_cast<int>(i));
  return region;
}

int default_corner_radius(int nd) { return std::max(1, static_cast<int>(std::lround((nd - 1) / 5.0))); }

CornerReport corner_states(const SpectrumResult& s, const GaugeField& f, const std::vector<GaugeRotation>& ops,
                           const CornerOptions& options) {
  const CubeLattice& l = *f.lattice;
  const std::size_t n = l.sites.size();
  if (s.solver.vectors.cols() != s.solver.values.size() || static_cast<std::size_t>(s.solver.vectors.rows()) != n)
    throw std::invalid_argument("corner states: the spectrum carries no eigenvectors of this lattice (keep_vectors = false?)");
  CornerReport r;
  r.prediction = corner_prediction(f, ops);
  r.radius = options.radius > 0 ? options.radius : default_corner_radius(l.nd);
  const std::vector<int> region = corner_region(l, r.radius);
  r.even_share = static_cast<double>(region.size()) / static_cast<double>(n);
  const CharacterTable& t = cached_character_table(group_for_monopole(s.M));
  Eigen::Index start = 0;
  for (std::size_t k = 0; k < s.manifolds.size(); ++k) {
    const Manifold& m = s.manifolds[k];
    double w = 0;
    for (Eigen::Index c = start; c < start + static_cast<Eigen::Index>(m.degeneracy); ++c)
      for (int i : region) w += std::norm(s.solver.vectors(i, c));
    start += static_cast<Eigen::Index>(m.degeneracy);
    w /= static_cast<double>(m.degeneracy);
    r.weight.push_back(w);
    const bool localized = w >= options.enrichment * r.even_share;
    r.localized.push_back(localized);
    if (!localized) continue;
    if (k == 0 || !r.localized[k - 1]) {
      r.groups.emplace_back();
      r.groups.back().multiplicity.assign(t.irr.size(), 0);
    }
    CornerGroup& group = r.groups.back();
    group.manifolds.push_back(k);
    group.states += m.degeneracy;
    // An unresolved manifold leaves its group without multiplicities.
    if (m.multiplicity.empty()) group.multiplicity.clear();
    for (std::size_t i = 0; i < group.multiplicity.size(); ++i) group.multiplicity[i] += m.multiplicity[i];
  }
  for (CornerGroup& group : r.groups) {
    if (group.multiplicity.empty()) continue;
    group.label = irrep_label(s.M, group.multiplicity);
    for (const CornerInduced& ind : r.prediction.induced)
      if (group.matches_l < 0 && group.multiplicity == ind.multiplicity) group.matches_l = ind.l;
  }
  // The verdict is on the lowest group; one that the end of the list cuts shows fewer than eight.
  if (r.groups.empty()) r.detail = "no manifold is corner-localized at this radius and enrichment";
  else if (r.groups[0].multiplicity.empty()) r.detail = "a corner-localized manifold is unresolved";
  else if (r.groups[0].states != 8) r.detail = "the lowest corner group has " + std::to_string(r.groups[0].states) + " states, not eight";
  else if (r.groups[0].matches_l != 0) r.detail = "the lowest corner group carries " + *r.groups[0].label + ", not " + r.prediction.induced[0].label;
  r.verdict = r.detail.empty() ? Verdict::Holds
              : !r.groups.empty() && r.groups[0].multiplicity.empty() ? Verdict::Inconclusive : Verdict::Fails;
  return r;
}

CornerStudy corner_study(long M, int nd, std::size_t count, HamiltonianKind kind, const CornerOptions& options) {
  SpectrumOptions so;
  so.kind = kind;
  CornerStudy out{lowest_manifolds(M, nd, count, so), std::nullopt};
  if (out.spectrum.solver.status == SolverStatus::Converged) {
    const GaugeField f = gauge_field(M, nd);
    out.report = corner_states(out.spectrum, f, gauge_rotations(f), options);
  }
  return out;
}

}  // namespace cubemono

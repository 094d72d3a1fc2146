// Manifold labels from the traces of the exact operators, and the one rule that accepts a label.
#include "cubemono/spectrum/labels.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "cubemono/group/branching.h"
#include "cubemono/group/character_table.h"
#include "cubemono/lattice/hamiltonian.h"
#include "cubemono/numeric/parallel_for.h"

namespace cubemono {

std::optional<std::size_t> manifolds_covering(const std::vector<Manifold>& ms, std::size_t states) {
  std::size_t covered = 0;
  for (std::size_t i = 0; i < ms.size(); ++i) {
    covered += ms[i].degeneracy;
    if (covered == states) return i + 1;
    if (covered > states) return std::nullopt;
  }
  return std::nullopt;
}

std::optional<std::vector<long>> level_decomposition(const std::vector<Manifold>& ms, std::size_t states) {
  const auto level = manifolds_covering(ms, states);
  if (!level || *level == 0) return std::nullopt;
  std::vector<long> sum(ms.front().multiplicity.size(), 0);
  for (std::size_t k = 0; k < *level; ++k) {
    if (ms[k].multiplicity.size() != sum.size() || sum.empty()) return std::nullopt;  // unlabelled
    for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += ms[k].multiplicity[i];
  }
  return sum;
}

std::vector<ClassAction> class_actions(const GaugeField& f, const std::vector<GaugeRotation>& ops, const CubeGroup& g,
                                       unsigned threads) {
  const std::vector<int> index = class_operator_indices(g);
  std::vector<ClassAction> actions(index.size());
  parallel_for(index.size(), threads, [&](std::size_t c) {
    const GaugeRotation& u = ops.at(index[c]);
    if (u.image.size() != f.lattice->sites.size())
      throw std::invalid_argument("class_actions: the operator of class " + g.class_names[c] + " was not built");
    actions[c].image = u.image;
    actions[c].phase = unit_phases(u.phase, f.D);
  });
  return actions;
}

std::complex<double> restricted_trace(const std::vector<int>& image, const std::vector<std::complex<double>>& phase,
                                      const Eigen::MatrixXcd& w) {
  std::complex<double> tr = 0;
  for (Eigen::Index c = 0; c < w.cols(); ++c)
    for (Eigen::Index i = 0; i < w.rows(); ++i) tr += std::conj(w(image[i], c)) * phase[image[i]] * w(i, c);
  return tr;
}

const LabelTable& cube_label_table(long M) {
  auto build = [](const CubeGroup& g) {
    const CharacterTable& t = cached_character_table(g);
    LabelTable out;
    out.group = t.group;
    out.irrep_names = t.irrep_names;
    out.class_sizes = t.class_sizes;
    out.order = t.order;
    for (std::size_t i = 0; i < t.irr.size(); ++i) {
      out.dimensions.push_back(t.dimension(i));
      out.spinorial.push_back(t.is_spinorial(i));
      std::vector<std::complex<double>> row;
      for (const auto& v : t.irr[i]) row.push_back(v.to_double());
      out.values.push_back(row);
    }
    return out;
  };
  static const LabelTable even = build(cached_octahedral()), odd = build(cached_binary_octahedral());
  return M % 2 == 0 ? even : odd;
}

Manifold label_manifold(const GaugeField& f, const std::vector<GaugeRotation>& ops, const Eigen::MatrixXcd& basis,
                        const Eigen::VectorXd& values, const Eigen::VectorXd& residuals, double gap_below,
                        double gap_above, double neighbour_error) {
  const CubeGroup& g = group_for_monopole(f.M.get_num().get_si());
  return label_manifold(f, class_actions(f, ops, g), basis, values, residuals, gap_below, gap_above, neighbour_error);
}

Manifold label_manifold(const GaugeField& f, const std::vector<ClassAction>& actions, const Eigen::MatrixXcd& basis,
                    const Eigen::VectorXd& values, const Eigen::VectorXd& residuals, double gap_below, double gap_above,
                    double neighbour_error) {
  const long M = f.M.get_num().get_si();
  std::vector<std::complex<double>> traces;
  for (const ClassAction& a : actions) traces.push_back(restricted_trace(a.image, a.phase, basis));
  return label_from_traces(cube_label_table(M), M, std::move(traces), values, residuals, static_cast<std::size_t>(basis.rows()), gap_below,
                           gap_above, neighbour_error);
}

Manifold label_from_traces(const LabelTable& t, long M, std::vector<std::complex<double>> traces, const Eigen::VectorXd& values,
                           const Eigen::VectorXd& residuals, std::size_t sites, double gap_below, double gap_above,
                           double neighbour_error) {
  Manifold m;
  m.degeneracy = static_cast<std::size_t>(values.size());
  m.energy = values.mean();
  m.spread = values.maxCoeff() - values.minCoeff();
  m.max_residual = residuals.maxCoeff();
  m.gap_below = gap_below;
  m.gap_above = gap_above;
  m.traces = std::move(traces);
  const double d = static_cast<double>(m.degeneracy);
  // The distance from the Ritz values to the exact rest of the spectrum: the computed neighbours
  // less their own error. A manifold with no such room gets an infinite bound (no label).
  const double gap = std::min(gap_below, gap_above) - neighbour_error;
  const double sin_theta = gap > 0 ? std::sqrt(residuals.squaredNorm()) / gap : std::numeric_limits<double>::infinity();
  // Rounding in the inner products: about d N eps per trace.
  const double rounding = d * static_cast<double>(sites) * 1e-15;
  m.label_bound = 2.0 * d * sin_theta + rounding;
  std::vector<long> nearest;
  std::vector<double> distance;
  for (std::size_t i = 0; i < t.values.size(); ++i) {
    std::complex<double> s = 0;
    for (std::size_t c = 0; c < m.traces.size(); ++c) s += static_cast<double>(t.class_sizes[c]) * std::conj(t.values[i][c]) * m.traces[c];
    s /= static_cast<double>(t.order);
    nearest.push_back(std::lround(s.real()));
    distance.push_back(std::abs(s - std::complex<double>(static_cast<double>(nearest.back()), 0.0)));
  }
  // 10^-10 absorbs the rounding of the sum itself.
  LabelDecision decision = decide_label(t, M, nearest, distance, m.label_bound, 1e-10, m.degeneracy);
  m.label = decision.label;
  m.multiplicity = decision.multiplicity;
  m.detail = decision.detail;
  return m;
}

LabelDecision decide_label(long M, const std::vector<long>& nearest, const std::vector<double>& distance, double bound,
                           double slack, std::size_t degeneracy) {
  return decide_label(cube_label_table(M), M, nearest, distance, bound, slack, degeneracy);
}

LabelDecision decide_label(const LabelTable& t, long M, const std::vector<long>& nearest, const std::vector<double>& distance,
                           double bound, double slack, std::size_t degeneracy) {
  LabelDecision out;
  bool resolved = bound < 0.5;
  long dimension = 0;
  for (std::size_t i = 0; i < t.values.size(); ++i) {
    // The exact n_Gamma is an integer within the bound of the computed one: accept only if the
    // computed value is that close to an integer.
    if (distance[i] > bound + slack || nearest[i] < 0) resolved = false;
    if (nearest[i] > 0 && (t.spinorial[i] != 0) != (M % 2 != 0)) {
      resolved = false;
      out.detail = "an irrep of the wrong parity appears";
    }
    dimension += nearest[i] * t.dimensions[i];
  }
  if (resolved && dimension != static_cast<long>(degeneracy)) {
    resolved = false;
    out.detail = "multiplicities do not add up to the degeneracy";
  }
  if (!resolved) {
    if (out.detail.empty()) {
      char text[96];
      std::snprintf(text, sizeof text, "traces do not decompose into non-negative integers within the bound %.3g", bound);
      out.detail = text;
    }
    return out;
  }
  out.multiplicity = nearest;
  out.label = irrep_label(t, nearest);
  return out;
}

std::string irrep_label(const LabelTable& t, const std::vector<long>& multiplicity) { return irrep_label(t.irrep_names, multiplicity); }

std::string irrep_label(const std::vector<std::string>& names, const std::vector<long>& multiplicity) {
  std::string s;
  for (std::size_t i = 0; i < multiplicity.size(); ++i) {
    if (multiplicity[i] == 0) continue;
    if (!s.empty()) s += "+";
    const std::string& name = names[i];
    if (multiplicity[i] > 1) s += std::to_string(multiplicity[i]) + (std::isdigit(static_cast<unsigned char>(name[0])) ? " " : "");
    s += name;
  }
  return s;
}

std::string irrep_label(long M, const std::vector<long>& multiplicity) {
  const CharacterTable& t = cached_character_table(group_for_monopole(M));
  return decomposition_text(Branching{M, t.group, multiplicity}, "+", [](const std::string& name) { return name; });
}

}  // namespace cubemono

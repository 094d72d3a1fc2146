#include "cubemono/ball/level_proof.h"

#include <flint/fmpq.h>
#include <flint/fmpz.h>

#include <algorithm>
#include <cstdio>
#include <limits>

#include <stdexcept>

#include "cubemono/core/lll_rule.h"

namespace cubemono::ball {

namespace {

// A lower bound on lo - hi for doubles lo and hi (their difference is exact at 128 bits).
double difference_lower(double lo, double hi) {
  Arb a(lo), b(hi), d;
  arb_sub(d.get(), a.get(), b.get(), kProofPrecision);
  return lower_bound(d);
}


// The proof of one manifold's content (step 4), given its subspace and delta.
void label(ManifoldProof& m, const Subspace& s, const ClassData& classes, long M, PhaseTable& phases, slong prec) {
  m.sin_theta = sin_theta(s, m.delta);
  if (mag_is_inf(m.sin_theta.get())) {
    m.detail = "its eigenvalues are not separated from the others";
    return;
  }
  // The Davis-Kahan term of every trace: 2 d sin(Theta).
  Mag term;
  mag_mul_ui(term.get(), m.sin_theta.get(), static_cast<ulong>(2 * m.degeneracy));
  std::vector<Acb> chi;
  for (const PhasePermutation& u : classes.operators) {
    Acb t = s.projected_trace(u, phases);
    acb_add_error_mag(t.get(), term.get());
    chi.push_back(std::move(t));
  }
  long dimension = 0;
  std::vector<long> decomposition;
  bool proved = true;
  for (std::size_t g = 0; g < classes.irrep_names.size(); ++g) {
    Acb n;
    for (std::size_t c = 0; c < chi.size(); ++c) {
      if (!classes.complex_characters.empty()) {
        Acb w;
        acb_conj(w.get(), classes.complex_characters[g][c].get());
        acb_mul_si(w.get(), w.get(), classes.class_sizes[c], prec);
        acb_addmul(n.get(), chi[c].get(), w.get(), prec);
        continue;
      }
      Arb w = to_arb(classes.characters[g][c], prec);
      arb_mul_si(w.get(), w.get(), classes.class_sizes[c], prec);
      acb_addmul_arb(n.get(), chi[c].get(), w.get(), prec);
    }
    acb_div_si(n.get(), n.get(), classes.order, prec);
    fmpz_t k;
    fmpz_init(k);
    const bool unique = arb_get_unique_fmpz(k, acb_realref(n.get())) != 0 && arb_contains_zero(acb_imagref(n.get()));
    const long value = unique && fmpz_fits_si(k) ? fmpz_get_si(k) : -1;
    fmpz_clear(k);
    m.multiplicity.push_back(std::move(n));
    if (!unique || value < 0) {
      if (proved) m.detail = "n_" + classes.irrep_names[g] + " is not decided (its ball does not hold exactly one non-negative integer)";
      proved = false;
      continue;
    }
    if (value != 0 && classes.spinorial[g] != (M % 2 != 0)) {
      if (proved) m.detail = classes.irrep_names[g] + " cannot occur at M = " + std::to_string(M);
      proved = false;
    }
    decomposition.push_back(value);
    dimension += value * classes.dimensions[g];
  }
  if (proved && dimension != m.degeneracy) {
    m.detail = "the multiplicities give dimension " + std::to_string(dimension) + ", not " + std::to_string(m.degeneracy);
    proved = false;
  }
  if (proved) m.decomposition = decomposition;
}

}  // namespace

Arb rational_arb(const Rational& q, slong prec) {
  fmpq_t f;
  fmpq_init(f);
  fmpq_set_mpq(f, q.get_mpq_t());
  Arb out;
  arb_set_fmpq(out.get(), f, prec);
  fmpq_clear(f);
  return out;
}

Arb to_arb(const QSqrt2& x, slong prec) {
  Arb a = rational_arb(x.rational_part(), prec), b = rational_arb(x.sqrt2_part(), prec), r2;
  arb_sqrt_ui(r2.get(), 2, prec);
  arb_addmul(a.get(), b.get(), r2.get(), prec);
  return a;
}

bool is_landau_level(const LevelProof& p, long M, std::string& why) {
  const slong prec = kProofPrecision;
  Arb b, ref;
  arb_const_pi(b.get(), prec);
  arb_mul_si(b.get(), b.get(), M, prec);
  arb_div_ui(b.get(), b.get(), 3, prec);
  arb_const_pi(ref.get(), prec);
  arb_mul_si(ref.get(), ref.get(), M == 0 ? 1 : M, prec);
  arb_div_ui(ref.get(), ref.get(), 3, prec);
  return is_landau_level(p, b, ref, M == 0 ? "pi/3" : "B", why);
}

bool is_landau_level(const LevelProof& p, const Arb& b, const Arb& ref, const std::string& ref_name, std::string& why) {
  if (!p.separated) {
    why = "the level is not separated";
    return false;
  }
  const slong prec = kProofPrecision;
  // |mean - B| < kMeanTolerance ref, width < kWidthTolerance ref, gap >= kMinGapOverB ref.
  Arb dev, mean_tol, width_tol, gap_min, width(p.width_upper), gap(p.gap_lower);
  arb_sub(dev.get(), p.mean.get(), b.get(), prec);
  arb_abs(dev.get(), dev.get());
  arb_mul(mean_tol.get(), ref.get(), Arb(kMeanTolerance).get(), prec);
  arb_mul(width_tol.get(), ref.get(), Arb(kWidthTolerance).get(), prec);
  arb_mul(gap_min.get(), ref.get(), Arb(kMinGapOverB).get(), prec);
  const bool mean_ok = arb_lt(dev.get(), mean_tol.get()), width_ok = arb_lt(width.get(), width_tol.get()),
             gap_ok = arb_ge(gap.get(), gap_min.get());
  Arb mean_over_b;
  arb_div(mean_over_b.get(), p.mean.get(), ref.get(), prec);
  char text[200];
  std::snprintf(text, sizeof text, "mean %.6g B_ref, width <= %.3g B_ref, gap >= %.4g B_ref (B_ref = %s)",
                arf_get_d(arb_midref(mean_over_b.get()), ARF_RND_NEAR), p.width_upper / upper_bound(ref), p.gap_lower / upper_bound(ref),
                ref_name.c_str());
  why = std::string(mean_ok ? "" : "the mean is not within 5% of B; ") + (width_ok ? "" : "the width is not below 5% of B; ") +
        (gap_ok ? "" : "the gap above is below B; ") + text;
  return mean_ok && width_ok && gap_ok;
}

double ManifoldProof::label_radius() const {
  double largest = 0;
  for (const Acb& n : multiplicity) {
    largest = std::max(largest, mag_get_d(arb_radref(acb_realref(n.get()))));
    largest = std::max(largest, mag_get_d(arb_radref(acb_imagref(n.get()))));
  }
  return largest;
}

LevelProof prove_level(const HermitianBallMatrix& h, const std::vector<Eigen::MatrixXcd>& bases, const Arb& tau,
                       const ClassData& classes, long M, PhaseTable& phases) {
  LevelProof out;
  out.tau = tau;
  const slong prec = h.precision();
  if (bases.empty()) throw std::invalid_argument("prove_level: no manifolds");
  if (classes.operators.size() != classes.class_sizes.size() ||
      (classes.complex_characters.empty() ? classes.characters.size() : classes.complex_characters.size()) != classes.irrep_names.size())
    throw std::invalid_argument("prove_level: the class data do not fit together");

  // Step 1: one subspace per basis, merged with its neighbour while their enclosures overlap.
  struct Part {
    int first, count;
    Eigen::MatrixXcd basis;
  };
  std::vector<Part> parts;
  for (std::size_t k = 0; k < bases.size(); ++k) parts.push_back({static_cast<int>(k), 1, bases[k]});
  std::vector<Subspace> spaces;
  for (bool merged = true; merged;) {
    merged = false;
    spaces.clear();
    for (const Part& p : parts) spaces.emplace_back(h, p.basis);
    for (std::size_t k = 0; k < spaces.size(); ++k)
      if (!spaces[k].usable()) {
        out.detail = "the basis of manifold " + std::to_string(parts[k].first + 1) + " is not near-orthonormal";
        return out;
      }
    // In ascending order of the Ritz values (the level and its delta are read in that order).
    for (std::size_t k = 0; k + 1 < spaces.size(); ++k)
      if (arf_cmp(arb_midref(spaces[k].ritz().get()), arb_midref(spaces[k + 1].ritz().get())) > 0) {
        out.detail = "the bases are not in ascending order of energy";
        return out;
      }
    // Any two enclosures that overlap (not only neighbours: the radii differ) are merged, with
    // every part between them, into one cluster.
    for (std::size_t k = 0; k + 1 < parts.size() && !merged; ++k)
      for (std::size_t j = parts.size() - 1; j > k && !merged; --j) {
        if (!arb_overlaps(spaces[k].enclosure().get(), spaces[j].enclosure().get())) continue;
        Eigen::Index columns = 0;
        for (std::size_t i = k; i <= j; ++i) columns += parts[i].basis.cols();
        Eigen::MatrixXcd joined(parts[k].basis.rows(), columns);
        for (std::size_t i = k, at = 0; i <= j; at += static_cast<std::size_t>(parts[i].basis.cols()), ++i)
          joined.middleCols(static_cast<Eigen::Index>(at), parts[i].basis.cols()) = parts[i].basis;
        for (std::size_t i = k + 1; i <= j; ++i) parts[k].count += parts[i].count;
        parts[k].basis = std::move(joined);
        parts.erase(parts.begin() + static_cast<long>(k) + 1, parts.begin() + static_cast<long>(j) + 1);
        merged = true;
      }
  }
  double top = -std::numeric_limits<double>::infinity(), bottom = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < parts.size(); ++k) {
    ManifoldProof m;
    m.degeneracy = static_cast<int>(parts[k].basis.cols());
    m.first_basis = parts[k].first;
    m.bases = parts[k].count;
    m.energy = spaces[k].enclosure();
    m.ritz = spaces[k].ritz();
    m.residual = spaces[k].residual();
    out.states += m.degeneracy;
    top = std::max(top, upper_bound(m.energy));
    bottom = std::min(bottom, lower_bound(m.energy));
    out.manifolds.push_back(std::move(m));
  }

  // Step 2: Sylvester's count at tau, less the factorization's error bound (inertia.h): exactly
  // `states` eigenvalues lie below tau_low = tau - e when the enclosures, which hold that many, lie
  // below it and neg(D) is that many.
  out.count = eigenvalues_below(h, tau);
  if (!out.count.below) {
    out.detail = "the LDL^H at the shift broke down (a zero or non-finite pivot)";
    return out;
  }
  const double tau_low = difference_lower(lower_bound(tau), out.count.error);
  out.tau_low = tau_low;
  if (!(tau_low > top)) {
    out.detail = "the shift less the factorization's error bound is not above the level";
    return out;
  }
  if (*out.count.below != out.states) {
    out.detail = std::to_string(*out.count.below) + " eigenvalues lie below the shift, not the level's " + std::to_string(out.states);
    return out;
  }
  out.separated = true;
  out.gap_lower = difference_lower(tau_low, top);
  out.width_upper = -difference_lower(bottom, top);
  Arb sum;
  for (const ManifoldProof& m : out.manifolds) arb_addmul_si(sum.get(), m.energy.get(), m.degeneracy, prec);
  arb_div_si(out.mean.get(), sum.get(), out.states, prec);

  // Steps 3 and 4: delta, Davis-Kahan and the labels of each manifold.
  out.labelled = true;
  out.content.assign(classes.irrep_names.size(), 0);
  for (std::size_t k = 0; k < out.manifolds.size(); ++k) {
    ManifoldProof& m = out.manifolds[k];
    const double lo = lower_bound(m.ritz), hi = upper_bound(m.ritz);
    double delta = difference_lower(tau_low, hi);
    for (std::size_t j = 0; j < out.manifolds.size(); ++j) {
      if (j == k) continue;
      const Arb& e = out.manifolds[j].energy;
      delta = std::min(delta, j > k ? difference_lower(lower_bound(e), hi) : difference_lower(lo, upper_bound(e)));
    }
    m.delta = delta;
    label(m, spaces[k], classes, M, phases, prec);
    if (m.decomposition.empty()) {
      out.labelled = false;
      if (out.detail.empty()) out.detail = "manifold " + std::to_string(k + 1) + ": " + m.detail;
      continue;
    }
    for (std::size_t g = 0; g < out.content.size(); ++g) out.content[g] += m.decomposition[g];
  }
  if (!out.labelled) out.content.clear();
  return out;
}

}  // namespace cubemono::ball

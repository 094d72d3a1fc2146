#include "cubemono/group/representation.h"

#include <algorithm>
#include <stdexcept>

namespace cubemono {

RepMatrix su2_matrix(const Quat& q) {
  RepMatrix u(2, 2);
  u(0, 0) = Cyc8(q.w, q.x);
  u(0, 1) = Cyc8(q.y, q.z);
  u(1, 0) = Cyc8(-q.y, q.z);
  u(1, 1) = Cyc8(q.w, -q.x);
  return u;
}

Representation su2_representation(const CubeGroup& g) {
  Representation rho{"G1", {}};
  for (const Quat& q : g.lifts) rho.images.push_back(su2_matrix(q));
  return rho;
}

Representation rotation_representation(const CubeGroup& g) {
  Representation rho{"T1", {}};
  for (const RotationMatrix& r : g.rotations) {
    RepMatrix m(3, 3);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m(i, j) = Cyc8(QSqrt2(r(i, j)));
    rho.images.push_back(m);
  }
  return rho;
}

Representation one_dimensional_representation(const CubeGroup& g, const ClassFunction& chi, const std::string& name) {
  Representation rho{name, {}};
  for (std::size_t e = 0; e < g.table.order(); ++e) {
    RepMatrix m(1, 1);
    m(0, 0) = Cyc8(chi[g.class_of[e]]);
    rho.images.push_back(m);
  }
  return rho;
}

Representation tensor_product(const Representation& a, const Representation& b) {
  Representation rho{a.name + " x " + b.name, {}};
  for (std::size_t e = 0; e < a.images.size(); ++e) rho.images.push_back(kronecker(a.images[e], b.images[e]));
  return rho;
}

ClassFunction character_of(const CubeGroup& g, const Representation& rho) {
  ClassFunction chi;
  for (const auto& cls : g.classes) {
    Cyc8 tr = rho.images[cls.front()].trace();
    for (int e : cls)
      if (rho.images[e].trace() != tr) throw std::logic_error("character_of: trace is not a class function");
    if (!tr.is_real()) throw std::logic_error("character_of: a trace is not real");
    chi.push_back(tr.real());
  }
  return chi;
}

Representation isotypic_component(const CubeGroup& g, const CharacterTable& t, const Representation& rho,
                                  std::size_t irrep) {
  const ClassFunction& chi = t.irr[irrep];
  if (scalar_product(t, chi, character_of(g, rho)) != QSqrt2(1))
    throw std::invalid_argument("isotypic_component: " + t.irrep_names[irrep] + " does not occur exactly once in " +
                                rho.name);
  const std::size_t n = rho.dimension();
  RepMatrix p(n, n);
  for (std::size_t e = 0; e < g.table.order(); ++e)
    p = p + rho.images[e].scaled(Cyc8(chi[t.inverse_class[g.class_of[e]]]));  // chi(g^-1) = chi(g)^*
  p = p.scaled(Cyc8(QSqrt2(make_rational(t.dimension(irrep), t.order))));
  RepMatrix basis = column_space_basis(p);  // n x d, spans the invariant subspace
  // d independent rows of the basis: the pivot columns of its transpose.
  RepMatrix bt(basis.cols(), basis.rows());
  for (std::size_t r = 0; r < basis.rows(); ++r)
    for (std::size_t c = 0; c < basis.cols(); ++c) bt(c, r) = basis(r, c);
  std::vector<std::size_t> rows = row_reduce(bt);
  RepMatrix left = inverse(select_rows(basis, rows));
  Representation out{t.irrep_names[irrep], {}};
  // rho(g) B = B rho_irrep(g) on the invariant subspace, so reading d independent rows suffices.
  for (const RepMatrix& m : rho.images) out.images.push_back(left * select_rows(m * basis, rows));
  return out;
}

std::vector<Representation> explicit_irreps(const CubeGroup& g, const CharacterTable& t) {
  std::vector<Representation> built(t.irr.size());
  std::vector<bool> done(t.irr.size(), false);
  auto store = [&](Representation rho) {
    std::size_t i = t.irrep_index(rho.name);
    built[i] = std::move(rho);
    done[i] = true;
  };
  for (std::size_t i = 0; i < t.irr.size(); ++i)
    if (t.dimension(i) == 1) store(one_dimensional_representation(g, t.irr[i], t.irrep_names[i]));
  store(rotation_representation(g));
  if (g.name == "2O") store(su2_representation(g));

  bool progress = true;
  while (progress && std::find(done.begin(), done.end(), false) != done.end()) {
    progress = false;
    for (std::size_t target = 0; target < t.irr.size(); ++target) {
      if (done[target]) continue;
      // The smallest tensor product of built irreps that contains the target exactly once.
      long best = -1;
      std::size_t best_a = 0, best_b = 0;
      for (std::size_t a = 0; a < t.irr.size(); ++a)
        for (std::size_t b = a; b < t.irr.size(); ++b) {
          if (!done[a] || !done[b]) continue;
          if (scalar_product(t, t.irr[target], product(t.irr[a], t.irr[b])) != QSqrt2(1)) continue;
          long dim = t.dimension(a) * t.dimension(b);
          if (best < 0 || dim < best) {
            best = dim;
            best_a = a;
            best_b = b;
          }
        }
      if (best < 0) continue;
      store(isotypic_component(g, t, tensor_product(built[best_a], built[best_b]), target));
      progress = true;
    }
  }
  for (std::size_t i = 0; i < t.irr.size(); ++i)
    if (!done[i]) throw std::logic_error("explicit_irreps: no construction found for " + t.irrep_names[i]);
  return built;
}

namespace {
std::string check_homomorphism_failure(const CubeGroup& g, const Representation& rho) {
  const std::size_t n = g.table.order();
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b)
      if (rho.images[a] * rho.images[b] != rho.images[g.table.multiply(a, b)])
        return rho.name + ": rho(g)rho(h) != rho(gh) for elements " + std::to_string(a) + ", " + std::to_string(b);
  return "";
}
}  // namespace

Check check_homomorphism(const CubeGroup& g, const Representation& rho) {
  return check_from_failure("rho(g) rho(h) = rho(gh) on all pairs", check_homomorphism_failure(g, rho));
}

RepMatrix symmetric_power(const RepMatrix& u, int n) {
  if (u.rows() != 2 || u.cols() != 2 || n < 0) throw std::invalid_argument("symmetric_power: needs a 2x2 matrix and n >= 0");
  // Polynomials in (x, y) of degree n as coefficient lists indexed by the power of y.
  using Poly = std::vector<Cyc8>;
  auto mul = [](const Poly& p, const Poly& q) {
    Poly r(p.size() + q.size() - 1, Cyc8());
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = 0; j < q.size(); ++j) r[i + j] += p[i] * q[j];
    return r;
  };
  const Poly x_image{u(0, 0), u(1, 0)};  // x -> u00 x + u10 y
  const Poly y_image{u(0, 1), u(1, 1)};  // y -> u01 x + u11 y
  RepMatrix out(n + 1, n + 1);
  for (int k = 0; k <= n; ++k) {
    Poly image{Cyc8(1)};
    for (int i = 0; i < n - k; ++i) image = mul(image, x_image);
    for (int i = 0; i < k; ++i) image = mul(image, y_image);
    for (int r = 0; r <= n; ++r) out(r, k) = image[r];
  }
  return out;
}

}  // namespace cubemono

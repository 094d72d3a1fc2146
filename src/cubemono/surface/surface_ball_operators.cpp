#include "cubemono/surface/surface_ball_operators.h"

#include <stdexcept>

namespace cubemono {

ball::HermitianBallMatrix surface_ball_hamiltonian(const SurfaceGaugeField& f, ball::PhaseTable& phases) {
  if (phases.denominator() != f.D) throw std::invalid_argument("surface_ball_hamiltonian: the phase table's denominator is not the field's");
  const TriangleMesh& m = *f.mesh;
  const slong prec = phases.precision();
  const long scale = 4L * m.n * m.n;
  ball::HermitianBallMatrix h(static_cast<int>(m.site_count()), prec);
  for (std::size_t i = 0; i < m.site_count(); ++i) h.add_diagonal(static_cast<int>(i), scale);
  for (std::size_t e = 0; e < m.links.size(); ++e) {
    const int i = m.links[e][0], j = m.links[e][1];
    ball::Arb w;
    arb_sqrt_ui(w.get(), static_cast<ulong>(m.triangles_at[static_cast<std::size_t>(i)] * m.triangles_at[static_cast<std::size_t>(j)]), prec);
    arb_ui_div(w.get(), static_cast<ulong>(scale), w.get(), prec);
    arb_neg(w.get(), w.get());  // -4 n^2 / sqrt(k_i k_j)
    h.add_pair(i, j, w, -f.theta[e], phases);
  }
  h.finish();
  return h;
}

ball::PhasePermutation surface_ball_operator(const SurfaceRotation& u) { return {u.image, u.phase}; }

}  // namespace cubemono

#include "cubemono/surface/surface_ball_operators.h"

#include <stdexcept>

#include "cubemono/surface/surface_hamiltonian.h"

namespace cubemono {

ball::HermitianBallMatrix surface_ball_hamiltonian(const SurfaceGaugeField& f, ball::PhaseTable& phases) {
  if (phases.denominator() != f.D) throw std::invalid_argument("surface_ball_hamiltonian: the phase table's denominator is not the field's");
  const SurfaceMesh& m = *f.mesh;
  const slong prec = phases.precision();
  const long scale = stencil_scale(m);
  ball::HermitianBallMatrix h(static_cast<int>(m.site_count()), prec);
  for (std::size_t i = 0; i < m.site_count(); ++i) h.add_diagonal(static_cast<int>(i), scale * m.plaquettes_at[i] / area_weight(m, i));
  for (std::size_t e = 0; e < m.links.size(); ++e) {
    const int i = m.links[e][0], j = m.links[e][1];
    ball::Arb w;
    arb_sqrt_ui(w.get(), static_cast<ulong>(area_weight(m, static_cast<std::size_t>(i)) * area_weight(m, static_cast<std::size_t>(j))), prec);
    arb_ui_div(w.get(), static_cast<ulong>(scale), w.get(), prec);
    arb_neg(w.get(), w.get());  // -c / sqrt(a_i a_j)
    h.add_pair(i, j, w, -f.theta[e], phases);
  }
  h.finish();
  return h;
}

ball::PhasePermutation surface_ball_operator(const SurfaceRotation& u) { return {u.image, u.phase}; }

}  // namespace cubemono

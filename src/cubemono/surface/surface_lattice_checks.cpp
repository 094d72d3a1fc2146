#include "cubemono/surface/surface_lattice_checks.h"

#include <memory>
#include <stdexcept>

#include "cubemono/surface/surface_gauge_field.h"
#include "cubemono/surface/surface_group.h"
#include "cubemono/surface/surface_rotation.h"
#include "cubemono/surface/surface_mesh.h"

namespace cubemono {

CheckList surface_lattice_checks(const std::string& surface, const Rational& M, int nd) {
  const auto solid = cached_platonic_solid(surface);
  if (nd < 2 || nd > kMaxSurfaceNd) throw std::invalid_argument("N_d = " + std::to_string(nd) + " is outside 2.." + std::to_string(kMaxSurfaceNd));
  const auto mesh = std::make_shared<const SurfaceMesh>(surface_mesh(solid, nd));
  CheckList list = mesh_checks(*mesh);
  const SurfaceGaugeField f = surface_gauge_field(mesh, M);
  list.append(surface_flux_checks(f));
  // The rotations exist only where the field does (integer M: a fractional one has no consistent
  // gauge functions to solve for).
  if (M.get_den() == 1) {
    const SurfaceGroup g = surface_group(*solid);
    list.append(surface_rotation_checks(f, g, surface_rotations(f, g)));
  }
  return list;
}

}  // namespace cubemono

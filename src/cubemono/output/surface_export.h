#pragma once
/// \file surface_export.h
/// The files of `cubemono lattice --surface S --export DIR` (and the surfaces' figure meshes), as
/// (name, content) pairs written all-or-nothing: the cotangent Laplacian in Matrix Market form
/// (double precision) with a sidecar of every entry's exact phase and triangle counts, the site
/// table (each site's exact key as a combination of solid vertices, its position in double
/// precision), the small triangles, the gauge-modified operators of 2G with exact phases, and a
/// manifest of the conventions.
#include <string>
#include <utility>
#include <vector>

#include "cubemono/surface/surface_gauge_field.h"
#include "cubemono/surface/surface_group.h"
#include "cubemono/surface/surface_rotation.h"

namespace cubemono {

/// site,x,y,z,vertex,triangles,key: the position (17 significant digits: a double as computed
/// here, its last digit may differ on another machine), the solid vertex it is (or -1), the small
/// triangles at it (k_i) and its exact key "v:w v:w ..." (weights over n = N_d - 1).
std::string surface_site_table_csv(const SurfaceMesh& m);
/// a,b,c,face: the small triangles, counterclockwise from outside (0-based sites).
std::string surface_triangles_csv(const SurfaceMesh& m);

std::vector<std::pair<std::string, std::string>> surface_lattice_export_files(const SurfaceGaugeField& f, const SurfaceGroup& g,
                                                                              const std::vector<SurfaceRotation>& ops);

}  // namespace cubemono

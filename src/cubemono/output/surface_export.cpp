#include "cubemono/output/surface_export.h"

#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "cubemono/output/format.h"
#include "cubemono/output/lattice_report.h"
#include "cubemono/surface/surface_hamiltonian.h"

namespace cubemono {

namespace {

std::string phase_text(long long k, long long D) { return to_string(make_rational(static_cast<long>(k), static_cast<long>(D))); }

}  // namespace

std::string surface_site_table_csv(const SurfaceMesh& m) {
  std::ostringstream out;
  out << "site,x,y,z,vertex,triangles,key\n";
  std::vector<int> vertex_of(m.site_count(), -1);
  for (std::size_t v = 0; v < m.solid->vertices.size(); ++v) vertex_of[static_cast<std::size_t>(m.vertex_site(static_cast<int>(v)))] = static_cast<int>(v);
  for (std::size_t i = 0; i < m.site_count(); ++i) {
    const auto p = m.position(static_cast<int>(i));
    std::string key;
    for (const auto& [v, w] : m.keys[i]) key += (key.empty() ? "" : " ") + std::to_string(v) + ":" + std::to_string(w);
    out << i << "," << general(p[0], 17) << "," << general(p[1], 17) << "," << general(p[2], 17) << "," << vertex_of[i] << ","
        << m.plaquettes_at[i] << "," << key << "\n";
  }
  return out.str();
}

std::string surface_triangles_csv(const SurfaceMesh& m) {
  std::ostringstream out;
  out << "a,b,c,face\n";
  for (std::size_t t = 0; t < m.plaquettes.size(); ++t)
    out << m.plaquettes[t][0] << "," << m.plaquettes[t][1] << "," << m.plaquettes[t][2] << "," << m.plaquette_face[t] << "\n";
  return out.str();
}

std::vector<std::pair<std::string, std::string>> surface_lattice_export_files(const SurfaceGaugeField& f, const SurfaceGroup& g,
                                                                              const std::vector<SurfaceRotation>& ops) {
  const SurfaceMesh& m = *f.mesh;
  const std::string name = m.solid->name;
  // The files below describe the cotangent form of triangle meshes; the cube's lattice exports
  // the paper's own field (lattice_export_files).
  if (m.plaquette_size != 3) throw std::invalid_argument("surface_lattice_export_files: the " + name + " is not triangle-faced");
  const std::string header = "cubemono cotangent Laplacian of the " + name + ", N_d = " + std::to_string(m.nd) + ", M = " + to_string(f.M) +
                             " (b = 2 pi M / area, unit edge)\n"
                             "H_ii = 4 n^2, H_ij = -4 n^2 exp(-i theta_ij) / sqrt(k_i k_j) for neighbours (n = N_d - 1, k_i the small\n"
                             "triangles at site i); exact phases in hamiltonian_phases.csv, sites and k_i in sites.csv";
  std::ostringstream phases;
  phases << "row,col,theta_over_pi,k_row,k_col\n";
  for (std::size_t e = 0; e < m.links.size(); ++e) {
    // The lower triangle, 1-based, as the Matrix Market file: row > col, theta read row -> col.
    const int i = m.links[e][0], j = m.links[e][1];
    phases << j + 1 << "," << i + 1 << "," << phase_text(-f.theta[e], f.D) << "," << m.plaquettes_at[static_cast<std::size_t>(j)] << ","
           << m.plaquettes_at[static_cast<std::size_t>(i)] << "\n";
  }
  nlohmann::ordered_json operators;
  operators["surface"] = name;
  operators["group"] = g.name;
  operators["Nd"] = m.nd;
  operators["M"] = to_string(f.M);
  operators["convention"] = "(U psi)(r) = exp(i pi phase_over_pi[r]) psi(R^-1 r); image[i] = index of R(site i); 0-based";
  operators["operators"] = nlohmann::ordered_json::array();
  for (const SurfaceRotation& u : ops) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (long long p : u.phase) list.push_back(phase_text(p, f.D));
    operators["operators"].push_back({{"element", u.element},
                                      {"class", g.class_names[static_cast<std::size_t>(g.class_of[static_cast<std::size_t>(u.element)])]},
                                      {"image", u.image},
                                      {"phase_over_pi", list}});
  }
  const nlohmann::ordered_json manifest = {
      {"surface", name},
      {"Nd", m.nd},
      {"M", to_string(f.M)},
      {"sites", m.site_count()},
      {"links", m.links.size()},
      {"triangles", m.plaquettes.size()},
      {"hamiltonian", "hamiltonian.mtx: the symmetric cotangent Laplacian, complex Hermitian, lower triangle, 1-based"},
      {"phases", "hamiltonian_phases.csv: row,col,theta_over_pi,k_row,k_col with H_row,col = -4 n^2 exp(-i pi theta_over_pi) / sqrt(k_row k_col)"},
      {"gauge", "tree/co-tree: a breadth-first spanning tree at theta = 0, the co-tree solved along the dual tree; the last triangle absorbs Phi - 2 pi M"},
      {"operators", "symmetry_operators.json: one gauge-modified rotation per element of " + g.name},
      {"site_order", "faces in the solid's order, within a face (b, c) lexicographically; a site takes the index of its first appearance"}};
  return {{"hamiltonian.mtx", matrix_market(build_surface_hamiltonian(f), header)},
          {"hamiltonian_phases.csv", phases.str()},
          {"sites.csv", surface_site_table_csv(m)},
          {"triangles.csv", surface_triangles_csv(m)},
          {"symmetry_operators.json", operators.dump() + "\n"},
          {"manifest.json", manifest.dump(1) + "\n"}};
}

}  // namespace cubemono

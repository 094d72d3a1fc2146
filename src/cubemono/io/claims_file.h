#pragma once
/// \file claims_file.h
/// The claims file that `cubemono oracle --claims` reads: JSON
///   {"surface": "cube", "M": m, "Nd": n, "hamiltonian": "continuum" | "hofstadter" | "onsite",
///    "manifolds": [{"energy": E, "degeneracy": d, "label": "E+T2", "vectors": "file.npy"}, ...]}
/// "surface" is optional (cube, the default, or tetrahedron, octahedron, icosahedron: their triangle
/// meshes, the continuum Hamiltonian, N_d up to 256, labels by T/2T, O/2O, I/2I, "2 1E" for two 1E).
/// "vectors" is optional: a NumPy complex128 array, N x d, in the documented site order, its path
/// relative to the claims file. Strict: a missing or unknown key, a wrong type, a non-finite
/// number, a key given twice in one object, a value out of range, a file that is not a regular
/// file or is over 64 MiB (4 GiB for a vectors file), or an unreadable vectors file is an
/// std::invalid_argument naming the file and the place ("claims.json: manifolds[2].degeneracy: ...").
#include <string>

#include "cubemono/analysis/claims.h"

namespace cubemono {

ClaimSet read_claims(const std::string& path);

}  // namespace cubemono

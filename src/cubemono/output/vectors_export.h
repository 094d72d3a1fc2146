#pragma once
/// \file vectors_export.h
/// The files of `cubemono spectrum --vectors DIR`, as (name, content) pairs so that the tool can
/// write them all-or-nothing: per manifold manifold_01.npy, ... (complex128, N x d, C order, rows
/// in the documented site order of sites.csv, columns eigenvectors of the gauge-modified C4), and
/// index.json: {"M", "Nd", "hamiltonian", "sites": "sites.csv", "convention", "manifolds": [{"file",
/// "energy", "degeneracy", "label", "eigenvalues", "lambda": [[re, im] per column],
/// "lambda_phase_over_pi"}]}.
#include <string>
#include <utility>
#include <vector>

#include "cubemono/spectrum/spectrum.h"

namespace cubemono {

/// \pre s from lowest_manifolds with keep_vectors = true for f's N_d and M (std::invalid_argument otherwise).
/// `prefix` goes before the name of every .npy file and of the index (several spectra in one
/// folder: "M04_index.json", "M04_manifold_01.npy"); sites.csv is shared and keeps its name.
std::vector<std::pair<std::string, std::string>> vectors_export_files(const SpectrumResult& s, const GaugeField& f,
                                                                  const std::string& prefix = "");

}  // namespace cubemono

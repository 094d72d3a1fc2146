#pragma once
/// \file surface_rotation.h
/// SurfaceRotation: the gauge-modified rotation operators on a triangle mesh, one per element of
/// the binary group 2G (surface_group.h), exactly:
///   (U psi)(R i) = exp(i pi chi(R i)) psi(i),   theta_{R(i) R(j)} = theta_ij + pi chi(R j) - pi chi(R i)
/// on every link (mod 2 pi), which makes U commute with H (the weights depend only on triangle
/// counts, which R preserves). Given R the link equation fixes chi up to one constant per
/// operator; the constants are fixed from the continuum, never from results.
///
/// The rule (the cube's, gauge_rotation.h, applied at a solid vertex). At a site c fixed by R the
/// phase chi(c) is gauge invariant (psi -> e^{i lambda} psi conjugates U and leaves its fixed-site
/// entries alone). In a gauge regular at c (the Wu-Yang patch that contains it) the rotation by
/// alpha about the outward axis through c acts on the monopole harmonics as exp(-i alpha J_n) with
/// J_n = L_n - M/2, i.e. exp(i alpha M / 2) times the plain rotation. So the lift
/// q = cos(alpha/2) + sin(alpha/2) n acts at c with chi(c) = alpha M / (2 pi). Every solid vertex is
/// a site; the generator at vertex v (the counterclockwise 2 pi/k rotation, vertex_generator) gets
/// chi(v) = M/k. Two generators at adjacent vertices generate 2G; every other operator is their
/// product along a breadth-first word. Nothing is left free: the group law of 2G with U(-1) =
/// (-1)^M (of G for even M), and the same rule at every other vertex for every power of its
/// generator, are then checks that can fail (surface_rotation_checks), not choices.
#include <vector>

#include "cubemono/core/verdict.h"
#include "cubemono/surface/surface_gauge_field.h"
#include "cubemono/surface/surface_group.h"

namespace cubemono {

struct SurfaceRotation {
  int element = -1;                 // index in the SurfaceGroup
  std::vector<int> image;           // image[i] = R(i)
  std::vector<long long> phase;     // chi(r) over the field's D, in [0, 2D), at target site r
};

/// The operator with permutation `image` whose chi solves the link equation with chi(anchor) =
/// anchor_phase (a spanning-tree walk; the other links are checked by the caller).
SurfaceRotation solve_surface_rotation(const SurfaceGaugeField& f, const std::vector<int>& image, int anchor, long long anchor_phase);

/// All |2G| operators, indexed like g. \pre f.M an integer (std::invalid_argument otherwise).
std::vector<SurfaceRotation> surface_rotations(const SurfaceGaugeField& f, const SurfaceGroup& g);

/// One line per check: every operator commutes with H link by link; the group law
/// U(g) U(s) = U(g s) for every g and both generators (with the words, this is the law on all
/// pairs by induction; tests also run all pairs); U(-1) = (-1)^M; and the continuum rule
/// chi(v) = m M / k for the m-th power of the generator at every solid vertex v, m = 0..2k-1.
CheckList surface_rotation_checks(const SurfaceGaugeField& f, const SurfaceGroup& g, const std::vector<SurfaceRotation>& ops);

/// "" or the first link where U fails to commute with H.
std::string surface_commutation_failure(const SurfaceGaugeField& f, const SurfaceRotation& u);

}  // namespace cubemono

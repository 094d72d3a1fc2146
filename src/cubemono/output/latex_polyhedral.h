#pragma once
/// \file latex_polyhedral.h
/// LaTeX tables of the tetrahedral and icosahedral groups, computed, never typed: the character
/// tables of T, 2T, I and 2I and the branching of D^(M/2) into T/2T and I/2I for M = 0..30. As the
/// paper's tables (latex.h), each file opens with comment lines naming the generator and the
/// checks that passed, and holds no date, so regeneration is byte-identical.
///
/// Values are written as physicists write them: omega = e^{2 pi i/3} for T and 2T (every
/// character value of 2T is an integer or +-omega^k, k = 1, 2), phi = (1 + sqrt5)/2 for I and 2I
/// (every value is an integer or +-phi, +-1/phi); the caption defines the symbol.
#include <string>

#include "cubemono/spectrum/surface_spectrum.h"
#include <utility>
#include <vector>

#include "cubemono/group/polyhedral_characters.h"
#include "cubemono/group/polyhedral_verification.h"

namespace cubemono {

/// "\omega", "-\omega^{2}", "2", or a + b i sqrt3 where no such form exists.
std::string latex_value(const Cyclotomic<3>& x);
/// "\varphi", "-\varphi^{-1}", "-1", or a + b sqrt5 where no such form exists.
std::string latex_value(const Cyclotomic<5>& x);
/// Irrep and class names of T, 2T, I, 2I: 1E -> "{}^{1}E", E1/2 -> "E_{1/2}", 1F3/2 ->
/// "{}^{1}F_{3/2}", T1 -> "T_1", 4C3^2bar -> "4\bar{C}_3^2", 12C5^2 -> "12C_5^2".
std::string latex_polyhedral_name(const std::string& name);

/// The character table of T or 2T (the first four irreps of the 2T table restricted to the
/// classes of T), or of I, 2I; `group` is "T", "2T", "I" or "2I" (std::invalid_argument otherwise).
std::string latex_polyhedral_character_table(const std::string& group);
/// The branching of D^(M/2) into T (M even) or 2T (M odd), or I / 2I, M = 0..Mmax.
std::string latex_polyhedral_branching_table(const std::string& family, long Mmax);
/// The same table for rows already verified (verify-branching --format latex).
std::string latex_polyhedral_branching_table(const PolyhedralVerification& v);

/// The analogue of Table III on a Platonic surface (surface_table_spectra), labels in the notation
/// of its group's tables: O's for the octahedron, omega/phi names for T and I.
std::string latex_surface_spectrum_table(const std::string& surface, const std::vector<SurfaceSpectrum>& columns);
/// (file name, LaTeX) of the three surfaces' tables: surface_<name>_spectrum.tex.
std::vector<std::pair<std::string, std::string>> surface_table_files(const std::vector<std::vector<SurfaceSpectrum>>& spectra);

/// What make-tables writes besides the paper's tables: (file name, LaTeX) for the four character
/// tables and the two branching tables (M = 0..30).
std::vector<std::pair<std::string, std::string>> polyhedral_table_files();

}  // namespace cubemono

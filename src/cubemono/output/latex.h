#pragma once
/// \file latex.h
/// LaTeX renderings of the paper's tables, computed, never typed: Table I (character table of
/// O), Table II (of 2O) and Table IV (branching of the LLL multiplet). Each file opens with
/// comment lines naming the generator command and the checks that passed; there is no date or
/// git revision in it, so regeneration is byte-identical.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "cubemono/group/branching.h"
#include "cubemono/group/character_table.h"
#include "cubemono/spectrum/spectrum.h"

namespace cubemono {

/// The comment lines a table file opens with: what it is, the generator, the checks that passed.
std::string latex_header(const std::string& what, const std::vector<std::string>& checks);
/// "\sqrt{2}", "-1", "\frac{1}{2}" ... inside math mode.
std::string latex_value(const QSqrt2& x);
/// A1 -> "A_1", 8C3bar -> "8\bar{C}_3", 12C2p -> "12C_2'" ...
std::string latex_name(const std::string& name);

/// Table I or II: a table environment with the paper's caption and label.
std::string latex_character_table(const CharacterTable& t);
/// Table IV for M = 0..Mmax (the paper prints 0..12).
std::string latex_branching_table(const std::vector<Branching>& rows);
/// "E \oplus 2T_2".
std::string latex_decomposition(const Branching& b);

/// Table III: energies (3 decimals), labels and degeneracies of the lowest manifolds, one column
/// per M, as in the paper (N_d = 18, M = 0..9, ten manifolds).
std::string latex_spectrum_table(const std::vector<SpectrumResult>& columns);
/// What differs between the cube's Table III and a surface's analogue: the header's title, the
/// caption's group sentence, the \\label and the rendering of a manifold's label.
struct SpectrumTableText {
  std::string title;
  std::string groups;      // "$O$ for even $M$, $2O$ for odd $M$"
  std::string tex_label;   // "tab:spectrum_classification"
  std::function<std::string(const Manifold&)> label;
};
std::string latex_spectrum_table(const std::vector<SpectrumResult>& columns, const SpectrumTableText& text);

/// What `make-tables` writes: (file name, LaTeX) for Tables I and II (the character tables of O
/// and 2O), III (`table_three`, as table_three_spectra computes it) and IV (the branching for
/// M = 0..table_four_Mmax).
std::vector<std::pair<std::string, std::string>> paper_table_files(const std::vector<SpectrumResult>& table_three,
                                                                   long table_four_Mmax);
/// "E \oplus T_2" for the label "E+T2"; "unresolved" stays as text.
std::string latex_label(const std::string& label);

/// A minimal article document that \input's nothing and contains `body`, for compile tests.
std::string latex_standalone_document(const std::string& body);

}  // namespace cubemono

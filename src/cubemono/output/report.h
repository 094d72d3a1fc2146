#pragma once
/// \file report.h
/// Text and JSON renderings (as strings; the library never prints) of the exact results that the
/// command-line tools show: character tables, single branchings and the verify-branching run.
/// JSON keys keep insertion order, so output is stable and diffable.
#include <string>

#include <nlohmann/json.hpp>

#include "cubemono/core/json.h"
#include "cubemono/group/branching.h"
#include "cubemono/analysis/lowest_landau_level.h"
#include "cubemono/group/character_table.h"
#include "cubemono/group/polyhedral_characters.h"
#include "cubemono/group/polyhedral_verification.h"

namespace cubemono {


std::string text_character_table(const CharacterTable& t);
/// {"group", "order", "classes": [{name, size, element_order}], "irreps": [{name, dimension,
/// characters (exact strings), characters_float}], "checks": [...]}.
Json json_character_table(const CharacterTable& t);

/// {"M", "j", "group", "decomposition": {irrep: multiplicity, zeros omitted}, "dimension"}.
Json json_branching(const Branching& b);
/// "5  5/2  2O  G2 + H" with aligned columns.
std::string text_branching_row(const Branching& b);

/// The exact verification, then (if `numerical` is not empty, one entry per M from 0) one line per
/// M with N_d, the certified labels, the largest bound and agree / disagree / undecided, and the
/// combined verdict.
std::string text_verification(const BranchingVerification& v, const std::vector<LllVerification>& numerical = {});
/// {"Mmax", "rows": [{json_branching fields, *_check, "numerical": {"Nd", "manifolds": [{energy,
/// degeneracy, label, bound, cross_check_label, cross_check_bound}], "agrees", "verdict", "margin", "width",
/// "certified_gap", "tried", "detail"}}], "periodicity", "numerical": {"Mmax", "rule"} , "verdict"}.
/// Rows above the numerical range have no "numerical" field.
Json json_verification(const BranchingVerification& v, const std::vector<LllVerification>& numerical = {});

/// The character tables of T, 2T (values a+b*i*sqrt3 in Q(sqrt-3)) and I, 2I (a+b*sqrt5), as text
/// and as JSON with the keys of json_character_table; characters_float holds [re, im] pairs for
/// T and 2T, whose characters are complex, and numbers for I and 2I.
std::string text_character_table(const PolyhedralCharacterTable<3>& t);
std::string text_character_table(const PolyhedralCharacterTable<5>& t);
Json json_character_table(const PolyhedralCharacterTable<3>& t);
Json json_character_table(const PolyhedralCharacterTable<5>& t);

/// A branching row of T, 2T, I or 2I: "30    15      I   A + T1 + ..." and its JSON with the keys of
/// json_branching (M, j, group, decomposition without zeros, dimension).
std::string text_branching_row(const PolyhedralBranching& b);
Json json_branching(const PolyhedralBranching& b);

/// verify-branching --group T|I: the rows with their checks, the periodicity law's proof and its
/// direct check, and the verdict; JSON with the keys of json_verification, and in "periodicity"
/// the "proof": {"period", "lemma", "increment", "orthonormality", "statement", "verdict"}.
std::string text_verification(const PolyhedralVerification& v);
Json json_verification(const PolyhedralVerification& v);
/// The proof of the periodicity law as JSON (as in json_verification's "periodicity") and as a line.
Json json_periodicity_proof(const PeriodicityProof& p);
std::string text_periodicity_proof(const PeriodicityProof& p);

}  // namespace cubemono

#pragma once
/// \file report.h
/// Text and JSON renderings (as strings; the library never prints) of the exact results that the
/// command-line tools show: character tables, single branchings and the verify-branching run.
/// JSON keys keep insertion order, so output is stable and diffable.
#include <string>

#include <nlohmann/json.hpp>

#include "cubemono/group/branching.h"
#include "cubemono/group/character_table.h"

namespace cubemono {

using Json = nlohmann::ordered_json;

std::string text_character_table(const CharacterTable& t);
/// {"group", "order", "classes": [{name, size, element_order}], "irreps": [{name, dimension,
/// characters (exact strings), characters_float}], "checks": [...]}.
Json json_character_table(const CharacterTable& t);

/// {"M", "j", "group", "decomposition": {irrep: multiplicity, zeros omitted}, "dimension"}.
Json json_branching(const Branching& b);
/// "5  5/2  2O  G2 + H" with aligned columns.
std::string text_branching_row(const Branching& b);

std::string text_verification(const BranchingVerification& v);
Json json_verification(const BranchingVerification& v);

}  // namespace cubemono

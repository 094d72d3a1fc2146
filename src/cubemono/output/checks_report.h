#pragma once
/// \file checks_report.h
/// The one rendering of checks and verdicts (core/verdict.h) that every report uses: a line per
/// check in text ("PASS <name>", "FAIL <name>: <detail>", "UNDECIDED <name>: <detail>") and the
/// JSON objects {"check", "verdict" ("holds"|"fails"|"inconclusive"), "detail"}.
#include <string>

#include <nlohmann/json.hpp>

#include "cubemono/core/verdict.h"

namespace cubemono {

/// One text line (no newline) for a check.
std::string check_line(const Check& c);
/// One line per check, each after `indent` and ending in a newline.
std::string text_checks(const CheckList& checks, const std::string& indent = "");
/// [{"check": name, "verdict": "holds", ...}]; "detail" only where there is one.
nlohmann::ordered_json json_checks(const CheckList& checks);

}  // namespace cubemono

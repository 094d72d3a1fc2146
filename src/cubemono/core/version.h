#pragma once
/// \file version.h
/// What made an output: cubemono's version (the CMake project's, semantic versioning) and the git
/// commit of the source it was built from, read at build time ("unknown" outside a git checkout,
/// "-dirty" appended when tracked files had uncommitted changes). Every JSON that a command
/// prints, every figure.json and every generated LaTeX table carries them, so that a number in a
/// paper can be traced to the code that computed it.
#include <string>

#include "cubemono/core/json.h"

namespace cubemono {

/// "0.1.0".
const std::string& version();
/// The full commit hash, possibly with "-dirty", or "unknown".
const std::string& commit();
/// {"version": version(), "commit": commit()}: the "cubemono" entry of cubemono's JSON.
Json provenance();
/// "cubemono 0.1.0 (commit <hash>)", for --version, captions and table headers.
std::string provenance_line();

}  // namespace cubemono

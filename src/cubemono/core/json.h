#pragma once
/// \file json.h
/// The one JSON type of cubemono: nlohmann's ordered_json, whose objects keep their keys in the
/// order they were written, so that every report, certificate and data file prints the same bytes
/// on every machine and reads in the order the README documents. Readers use it too (their
/// results are compared with what the writers made).
#include <nlohmann/json.hpp>

namespace cubemono {

using Json = nlohmann::ordered_json;

}  // namespace cubemono

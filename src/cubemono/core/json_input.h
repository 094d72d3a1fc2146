#pragma once
/// \file json_input.h
/// JSON as the readers of user files take it: RFC 8259 through nlohmann-json, and an object with
/// the same key twice refused. (nlohmann-json, like most parsers, keeps the last of duplicated
/// keys, so `{"label": "H", "label": "G1"}` would silently claim G1; RFC 8259 leaves such input's
/// meaning open, and a claim or a certificate must have one.)
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace cubemono {

/// A JSON text that nlohmann-json accepts but that names one key twice in an object.
class DuplicateJsonKey : public std::invalid_argument {
 public:
  explicit DuplicateJsonKey(const std::string& key)
      : std::invalid_argument("the key \"" + key + "\" appears twice in one object") {}
};

/// Parses `text` into Json (nlohmann::json or nlohmann::ordered_json).
/// \throws Json::exception (parse_error, out_of_range) for text that is not JSON, and
///         DuplicateJsonKey for an object with a repeated key.
template <class Json>
Json parse_json_unique_keys(const std::string& text) {
  std::vector<std::set<std::string>> open;  // the keys seen in each object being read
  auto callback = [&open](int, nlohmann::detail::parse_event_t event, Json& parsed) {
    using E = nlohmann::detail::parse_event_t;
    if (event == E::object_start) {
      open.emplace_back();
    } else if (event == E::object_end) {
      if (!open.empty()) open.pop_back();
    } else if (event == E::key) {
      const std::string key = parsed.template get<std::string>();
      if (!open.empty() && !open.back().insert(key).second) throw DuplicateJsonKey(key);
    }
    return true;
  };
  return Json::parse(text, callback);
}

}  // namespace cubemono

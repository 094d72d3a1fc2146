// The JSON Schema subset of json_schema.h.
#include "cubemono/core/json.h"
#include "cubemono/certify/json_schema.h"

#include <set>

namespace cubemono {

namespace {


const std::set<std::string> kKeywords = {"type",      "enum",      "const",     "required",  "properties",
                                         "additionalProperties",   "items",     "minItems",  "maxItems",
                                         "minLength", "maxLength", "minimum",   "maximum",   "format",
                                         "$ref",      "$defs",     "description", "$schema", "$id", "title"};

std::string type_name(const Json& v) {
  if (v.is_number_integer()) return "integer";
  if (v.is_number()) return "number";
  if (v.is_boolean()) return "boolean";
  return v.type_name();  // "null", "string", "array", "object"
}

bool has_type(const Json& v, const std::string& t) {
  if (t == "number") return v.is_number();
  return type_name(v) == t;
}

// A short rendering of a found value for messages (never the whole of a large array).
std::string shown(const Json& v) {
  if (v.is_array()) return "an array of " + std::to_string(v.size());
  if (v.is_object()) return "an object";
  std::string s = v.dump();
  return s.size() > 40 ? s.substr(0, 37) + "..." : s;
}

// v <= bound or v >= bound with v an integer of either signedness and bound from the schema.
bool integer_at_least(const Json& v, long long bound) {
  if (v.is_number_unsigned()) return bound < 0 || v.get<unsigned long long>() >= static_cast<unsigned long long>(bound);
  return v.get<long long>() >= bound;
}
bool integer_at_most(const Json& v, long long bound) {
  if (v.is_number_unsigned()) return bound >= 0 && v.get<unsigned long long>() <= static_cast<unsigned long long>(bound);
  return v.get<long long>() <= bound;
}

class Validator {
 public:
  Validator(const Json& root, const FormatCheck& formats) : root_(root), formats_(formats) {}

  void check(const Json& v, const Json& s, const std::string& at) const {
    for (const auto& kv : s.items())
      if (!kKeywords.count(kv.key())) throw std::logic_error("schema keyword '" + kv.key() + "' is not supported");
    if (s.contains("$ref")) {
      check(v, resolve(s.at("$ref").get<std::string>()), at);
      return;
    }
    if (s.contains("type")) check_type(v, s.at("type"), at);
    if (s.contains("const") && v != s.at("const")) fail(at, "the value " + s.at("const").dump(), v);
    if (s.contains("enum")) {
      bool found = false;
      for (const Json& e : s.at("enum")) found = found || v == e;
      if (!found) fail(at, "one of " + s.at("enum").dump(), v);
    }
    if (v.is_number_integer()) check_integer(v, s, at);
    if (v.is_string()) check_string(v.get_ref<const std::string&>(), s, at);
    if (v.is_array()) check_array(v, s, at);
    if (v.is_object()) check_object(v, s, at);
  }

 private:
  const Json& resolve(const std::string& ref) const {
    const std::string prefix = "#/$defs/";
    if (ref.rfind(prefix, 0) != 0 || !root_.contains("$defs") || !root_.at("$defs").contains(ref.substr(prefix.size())))
      throw std::logic_error("schema reference '" + ref + "' does not resolve");
    return root_.at("$defs").at(ref.substr(prefix.size()));
  }

  [[noreturn]] static void fail(const std::string& at, const std::string& expected, const Json& found) {
    throw SchemaViolation(at, "expected " + expected + ", found " + shown(found));
  }

  static void check_type(const Json& v, const Json& t, const std::string& at) {
    if (t.is_string()) {
      if (!has_type(v, t.get<std::string>())) fail(at, std::string(t.get<std::string>() == "integer" ? "an " : "a ") + t.get<std::string>(), v);
      return;
    }
    for (const Json& one : t)
      if (has_type(v, one.get<std::string>())) return;
    fail(at, "a value of type " + t.dump(), v);
  }

  static void check_integer(const Json& v, const Json& s, const std::string& at) {
    const bool low = s.contains("minimum") && !integer_at_least(v, s.at("minimum").get<long long>());
    const bool high = s.contains("maximum") && !integer_at_most(v, s.at("maximum").get<long long>());
    if (low || high)
      fail(at, "an integer in " + (s.contains("minimum") ? s.at("minimum").dump() : std::string("..")) + ".." +
                   (s.contains("maximum") ? s.at("maximum").dump() : std::string("")),
           v);
  }

  void check_string(const std::string& str, const Json& s, const std::string& at) const {
    if (s.contains("minLength") && str.size() < s.at("minLength").get<std::size_t>())
      throw SchemaViolation(at, "expected a string of at least " + s.at("minLength").dump() + " characters");
    if (s.contains("maxLength") && str.size() > s.at("maxLength").get<std::size_t>())
      throw SchemaViolation(at, "expected a string of at most " + s.at("maxLength").dump() + " characters, found " +
                                    std::to_string(str.size()));
    if (s.contains("format")) {
      const std::string problem = formats_(s.at("format").get<std::string>(), str);
      if (!problem.empty()) throw SchemaViolation(at, "expected " + problem + ", found " + shown(Json(str)));
    }
  }

  void check_array(const Json& v, const Json& s, const std::string& at) const {
    if (s.contains("minItems") && v.size() < s.at("minItems").get<std::size_t>())
      throw SchemaViolation(at, "expected at least " + s.at("minItems").dump() + " entries, found " + std::to_string(v.size()));
    if (s.contains("maxItems") && v.size() > s.at("maxItems").get<std::size_t>())
      throw SchemaViolation(at, "expected at most " + s.at("maxItems").dump() + " entries, found " + std::to_string(v.size()));
    if (s.contains("items"))
      for (std::size_t i = 0; i < v.size(); ++i) check(v[i], s.at("items"), pointer_child(at, i));
  }

  void check_object(const Json& v, const Json& s, const std::string& at) const {
    if (s.contains("required"))
      for (const Json& key : s.at("required"))
        if (!v.contains(key.get<std::string>())) throw SchemaViolation(at, "expected the field \"" + key.get<std::string>() + "\"");
    const Json* properties = s.contains("properties") ? &s.at("properties") : nullptr;
    for (const auto& kv : v.items()) {
      const std::string child = pointer_child(at, kv.key());
      if (properties && properties->contains(kv.key())) {
        check(kv.value(), properties->at(kv.key()), child);
      } else if (s.contains("additionalProperties")) {
        const Json& extra = s.at("additionalProperties");
        if (extra.is_boolean()) {
          if (!extra.get<bool>()) throw SchemaViolation(child, "expected no field of this name here");
        } else {
          check(kv.value(), extra, child);
        }
      }
    }
  }

  const Json& root_;
  const FormatCheck& formats_;
};

}  // namespace

std::string pointer_child(const std::string& pointer, const std::string& key) {
  std::string escaped;
  for (char c : key) {
    if (c == '~') escaped += "~0";
    else if (c == '/') escaped += "~1";
    else escaped += c;
  }
  return pointer + "/" + escaped;
}

std::string pointer_child(const std::string& pointer, std::size_t index) { return pointer + "/" + std::to_string(index); }

void validate_json(const Json& value, const Json& schema, const FormatCheck& formats) {
  Validator(schema, formats).check(value, schema, "");
}

void validate_json_at(const Json& value, const Json& part, const Json& root, const std::string& at, const FormatCheck& formats) {
  Validator(root, formats).check(value, part, at);
}

}  // namespace cubemono

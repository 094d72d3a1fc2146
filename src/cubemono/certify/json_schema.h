#pragma once
/// \file json_schema.h
/// A validator for the part of JSON Schema (draft 2020-12) that the certificate schemas use, so
/// that an untrusted file is checked for shape (required fields, types, lengths, ranges) before any
/// arithmetic reads it. Keywords: type (a name or a list), enum, const, required, properties,
/// additionalProperties (a boolean or a schema), items, minItems, maxItems, minLength, maxLength,
/// minimum, maximum, format, and $ref to "#/$defs/NAME". Any other keyword in a schema is an error
/// of the schema (std::logic_error), never silently ignored.
///
/// Numbers: "integer" means a JSON number that nlohmann read as a 64-bit integer (signed or
/// unsigned); minimum and maximum are compared in that type, never after a conversion, so 2^64 + 1
/// (which nlohmann reads as a double) is not an integer and 2^63 is not below a maximum of 10.
#include <functional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace cubemono {

/// A value that does not satisfy its schema: where it is (a JSON pointer such as
/// "/data/classes/3/size", "" for the whole document) and what was expected instead.
class SchemaViolation : public std::invalid_argument {
 public:
  SchemaViolation(std::string pointer, std::string expected)
      : std::invalid_argument((pointer.empty() ? std::string("/") : pointer) + ": " + expected),
        pointer_(std::move(pointer)), expected_(std::move(expected)) {}
  const std::string& pointer() const { return pointer_; }
  const std::string& expected() const { return expected_; }

 private:
  std::string pointer_, expected_;
};

/// Checks a string against a named format: returns "" if it is one, else what was expected.
using FormatCheck = std::function<std::string(const std::string& format, const std::string& value)>;

/// Validates `value` against `schema` (whose "$defs" resolve the $refs); throws SchemaViolation
/// at the first value that does not fit, naming its pointer. Recursion follows the value, so its
/// depth is that of the document (bounded by the schema: a value deeper than the schema allows
/// fails at the first level the schema does not describe).
void validate_json(const nlohmann::ordered_json& value, const nlohmann::ordered_json& schema, const FormatCheck& formats);
/// Validates a part of a document on its own: `value`, found at pointer `at`, against `part`, a
/// sub-schema of `root` (whose "$defs" resolve its $refs). This is how a long array read one entry
/// at a time is validated entry by entry, with the messages a whole-document validation would give.
void validate_json_at(const nlohmann::ordered_json& value, const nlohmann::ordered_json& part, const nlohmann::ordered_json& root,
                      const std::string& at, const FormatCheck& formats);

/// The JSON pointer of `key` below `pointer` (with ~ and / escaped as RFC 6901 says).
std::string pointer_child(const std::string& pointer, const std::string& key);
std::string pointer_child(const std::string& pointer, std::size_t index);

}  // namespace cubemono

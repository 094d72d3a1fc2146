// The bounded reader and the strict JSON parser that every user-file reader goes through.
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "cubemono/io/bounded_file.h"
#include "cubemono/core/json_input.h"
#include "test_support.h"

using namespace cubemono;

namespace {

std::string temp_file(const std::string& name, const std::string& content) { return test::scratch_file("cubemono_input", name, content); }

}  // namespace

TEST_CASE("read_bounded_file reads a regular file within the limit, and nothing else", "[input_files]") {
  const std::string path = temp_file("a.txt", "1 2 3\n");
  CHECK(read_bounded_file(path, 6, "list") == "1 2 3\n");
  CHECK_THROWS_WITH(read_bounded_file(path, 5, "list"), Catch::Contains("6 bytes, above the limit of 5 bytes"));
  const std::string dir = std::filesystem::path(path).parent_path().string();
  CHECK_THROWS_WITH(read_bounded_file(dir, 100, "list"), Catch::Contains("is a directory"));
  CHECK_THROWS_WITH(read_bounded_file("/dev/zero", 100, "list"), Catch::Contains("not a regular file"));
  CHECK_THROWS_WITH(read_bounded_file(dir + "/missing", 100, "list"), Catch::Contains("cannot read list"));
  CHECK_THROWS_WITH(read_bounded_file("", 100, "list"), Catch::Contains("empty"));
  // A symbolic link to a device is the device.
  const std::string link = dir + "/zero.npy";
  std::filesystem::create_symlink("/dev/zero", link);
  CHECK_THROWS_WITH(read_bounded_file(link, 100, "list"), Catch::Contains("not a regular file"));
  // /proc files report size 0: the limit is enforced while reading too.
  if (std::filesystem::exists("/proc/self/status")) {
    CHECK_THROWS_WITH(read_bounded_file("/proc/self/status", 10, "list"), Catch::Contains("longer than the limit"));
    CHECK(read_bounded_file("/proc/self/status", 1 << 20, "list").find("Pid:") != std::string::npos);
  }
  CHECK(byte_limit_text(kMaxTextInputBytes) == "64 MiB");
  CHECK(byte_limit_text(kMaxNpyInputBytes) == "4 GiB");
}

TEST_CASE("parse_json_unique_keys refuses a key given twice in one object, at any depth", "[input_files]") {
  using Json = nlohmann::json;
  CHECK(parse_json_unique_keys<Json>(R"({"a": 1, "b": {"a": 2}, "c": [{"a": 3}, {"a": 4}]})")["c"][1]["a"] == 4);
  CHECK_THROWS_AS(parse_json_unique_keys<Json>(R"({"label": "H", "label": "G1"})"), DuplicateJsonKey);
  CHECK_THROWS_WITH(parse_json_unique_keys<Json>(R"({"m": [{"x": 1, "y": 2, "x": 3}]})"), Catch::Contains("\"x\" appears twice"));
  CHECK_THROWS_AS(parse_json_unique_keys<nlohmann::ordered_json>(R"({"M": 1, "data": {}, "M": 2})"), DuplicateJsonKey);
  // Keys that differ only after an escape are different keys; the same key escaped is the same.
  CHECK_NOTHROW(parse_json_unique_keys<Json>(R"({"a": 1, "a\u0062": 2})"));
  CHECK_THROWS_AS(parse_json_unique_keys<Json>(R"({"ab": 1, "a\u0062": 2})"), DuplicateJsonKey);
  CHECK_THROWS_AS(parse_json_unique_keys<Json>("{\"a\": 1,"), Json::parse_error);
}

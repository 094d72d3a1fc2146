#include "cubemono/output/checks_report.h"

namespace cubemono {

std::string check_line(const Check& c) {
  return std::string(verdict_word(c.verdict)) + " " + c.name + (c.detail.empty() ? "" : ": " + c.detail);
}

std::string text_checks(const CheckList& checks, const std::string& indent) {
  std::string out;
  for (const Check& c : checks.checks()) out += indent + check_line(c) + "\n";
  return out;
}

nlohmann::ordered_json json_checks(const CheckList& checks) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const Check& c : checks.checks()) {
    nlohmann::ordered_json j = {{"check", c.name}, {"verdict", verdict_name(c.verdict)}};
    if (!c.detail.empty()) j["detail"] = c.detail;
    list.push_back(j);
  }
  return list;
}

}  // namespace cubemono

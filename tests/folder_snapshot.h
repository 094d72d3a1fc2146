#pragma once
// What the tests of the all-or-nothing writes compare: a folder's whole content, and what writers
// left beside it.
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace cubemono::test {

/// Every entry under `dir`, by relative path: a file's bytes, "<folder>", "<special>" or "-> target" for a
/// symbolic link. An absent folder is the empty map with the key "<absent>".
inline std::map<std::string, std::string> folder_snapshot(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::map<std::string, std::string> out;
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(dir, ec))) return {{"<absent>", ""}};
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it) {
    const std::string rel = fs::relative(it->path(), dir).string();
    if (it->is_symlink()) {
      out[rel] = "-> " + fs::read_symlink(it->path()).string();
    } else if (it->is_directory()) {
      out[rel] = "<folder>";
    } else if (!it->is_regular_file()) {
      out[rel] = "<special>";  // opening a pipe would wait for a writer
    } else {
      std::ifstream in(it->path(), std::ios::binary);
      std::ostringstream s;
      s << in.rdbuf();
      out[rel] = s.str();
    }
  }
  return out;
}

/// The names beside `dir` that a write into it leaves while it runs or when it is killed.
inline std::vector<std::string> write_leftovers(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::vector<std::string> out;
  const std::string prefix = "." + dir.filename().string() + ".cubemono-";
  for (const auto& e : fs::directory_iterator(dir.parent_path()))
    if (e.path().filename().string().rfind(prefix, 0) == 0) out.push_back(e.path().filename().string());
  return out;
}

}  // namespace cubemono::test

// The memory estimate that lets a request be refused before anything large is allocated.
#include "cubemono/numeric/memory_estimate.h"

#include <algorithm>
#include <cmath>
#include <thread>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/resource.h>
#include <unistd.h>

#include "cubemono/numeric/shift_invert.h"

namespace cubemono {

double estimated_solver_bytes(std::size_t n, std::size_t k, const EigenOptions& opt, double solved_fraction, double largest_fraction) {
  const double bytes = 16.0;  // complex double
  const double solved = std::max(1.0, solved_fraction * static_cast<double>(n));
  const double logn = std::log2(std::max<double>(solved, 2));
  double matrix = 7.0 * n * (bytes + 4);
  // AMD on a surface mesh: fill grows like N log N. Measured (peak RSS of `spectrum --M 4
  // --manifolds 5`, everything included): 2.9, 2.4, 2.3 and 2.2 kB per site at N_d = 40, 80, 160,
  // 240, i.e. about 4 N log2 N factor entries; 8 N log2 N keeps a factor of two in hand (40 before
  // refused N_d = 320, which needs about 1.5 GB, as 27 GB). The whole estimate stays 6-10 times the
  // measured peak, because the basis term below reserves the basis at its cap.
  // The factors are of the solved states only (all sectors' together). A Lanczos basis lives only
  // while its sector is solved, and `threads` sectors are solved at once: the bases at their cap
  // are those of that many of the largest sector.
  double factor = 8.0 * solved * logn * (bytes + 4);
  std::size_t b = opt.block_size;
  const unsigned threads = opt.threads ? opt.threads : std::max(1u, std::thread::hardware_concurrency());
  const double at_once = std::min(solved, threads * std::max(1.0, largest_fraction * static_cast<double>(n)));
  double basis = static_cast<double>(opt.max_basis ? opt.max_basis : detail::automatic_basis(n, k, b)) * at_once * bytes;
  double ritz = static_cast<double>(k + 3 * b) * n * bytes * 2;
  return matrix * 3 + factor * 2 + basis + ritz;
}

double available_memory_bytes() {
  double have = 0;
  {
    std::ifstream in("/proc/meminfo");
    std::string key, unit;
    double value;
    while (in >> key >> value >> unit)
      if (key == "MemAvailable:") have = value * 1024.0;
  }
  auto at_most = [&](double limit) { have = have > 0 ? std::min(have, limit) : limit; };
  // The process's own address-space limit (ulimit -v), less what it already maps.
  rlimit r{};
  if (getrlimit(RLIMIT_AS, &r) == 0 && r.rlim_cur != RLIM_INFINITY) {
    std::ifstream statm("/proc/self/statm");
    double pages = 0;
    statm >> pages;
    at_most(std::max(0.0, static_cast<double>(r.rlim_cur) - pages * static_cast<double>(sysconf(_SC_PAGESIZE))));
  }
  const double cgroup = cgroup_memory_headroom(read_small_file("/proc/self/cgroup"), "/sys/fs/cgroup");
  if (cgroup >= 0) at_most(cgroup);
  return have;
}

namespace {

// A number from a cgroup file ("max" or a v1 limit of 2^62 or more: none).
bool cgroup_number(const std::string& path, double& value) {
  std::ifstream in(path);
  std::string text;
  if (!(in >> text) || text == "max") return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end != nullptr && *end == '\0' && value >= 0 && value < 4.6e18;
}

}  // namespace

std::string read_small_file(const std::string& path) {
  std::ifstream in(path);
  std::string text, line;
  for (int lines = 0; lines < 256 && std::getline(in, line); ++lines) text += line + "\n";
  return text;
}

double cgroup_memory_headroom(const std::string& proc_self_cgroup, const std::string& root) {
  double headroom = -1;
  auto consider = [&](const std::string& dir, const char* limit_file, const char* usage_file) {
    double limit = 0, usage = 0;
    if (!cgroup_number(dir + "/" + limit_file, limit)) return;
    if (!cgroup_number(dir + "/" + usage_file, usage)) usage = 0;
    const double room = std::max(0.0, limit - usage);
    headroom = headroom < 0 ? room : std::min(headroom, room);
  };
  // Every group from the process's own up to the root: a parent's limit binds its children too.
  // A path that does not exist under `root` (a cgroup namespace) falls back to the root alone.
  auto walk = [&](const std::string& base, std::string path, const char* limit_file, const char* usage_file) {
    std::ifstream probe(base + path + "/" + limit_file);
    if (!probe) path = "";
    for (;;) {
      consider(base + path, limit_file, usage_file);
      if (path.empty() || path == "/") break;
      path = path.substr(0, path.rfind('/'));
    }
  };
  std::istringstream lines(proc_self_cgroup);
  for (std::string line; std::getline(lines, line);) {
    // "hierarchy-ID:controller-list:path"; v2 is "0::path", v1 names "memory" among its controllers.
    const std::size_t a = line.find(':'), b = a == std::string::npos ? a : line.find(':', a + 1);
    if (b == std::string::npos) continue;
    const std::string controllers = line.substr(a + 1, b - a - 1), path = line.substr(b + 1);
    bool memory = false;
    std::istringstream names(controllers);
    for (std::string c; std::getline(names, c, ',');) memory = memory || c == "memory";
    if (line.compare(0, a, "0") == 0 && controllers.empty()) walk(root, path, "memory.max", "memory.current");
    else if (memory) walk(root + "/memory", path, "memory.limit_in_bytes", "memory.usage_in_bytes");
  }
  return headroom;
}

void require_memory(double need, const std::string& what) {
  const double have = available_memory_bytes();
  if (have <= 0 || need <= 0.8 * have) return;
  char text[160];
  std::snprintf(text, sizeof text, " needs about %.2g GB, more than 80%% of the %.2g GB available", need / 1e9, have / 1e9);
  throw std::invalid_argument(what + text + " (memory, ulimit -v and cgroup limit); refused before allocating");
}

double estimated_dense_bytes(std::size_t n, std::size_t concurrent, std::size_t kept) {
  const double nn = static_cast<double>(n) * static_cast<double>(n);
  return static_cast<double>(concurrent) * 2.0 * nn * 16.0 + static_cast<double>(kept) * (8.0 + 24.0);
}

}  // namespace cubemono

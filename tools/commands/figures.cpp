// cubemono figures: the library computes each figure's data (output/figure_data.h), this writes it
// into DIR/<name>/ and runs the plotting script (tools/plot_figures.py, matplotlib), which only
// draws <name>.png and <name>.pdf from those files. Each figure's folder switches to its new content
// in one step (cubemono::replace_folder) only when its data and both images exist: a failed or
// interrupted figure leaves the old folder (or none), never a partial one.
#include "commands/commands.h"

#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli/run.h"
#include "cubemono/output/figure_data.h"

namespace cubemono::cli {

namespace {


/// The interpreter and the script: $CUBEMONO_PYTHON and $CUBEMONO_PLOT_SCRIPT if set, else the
/// interpreter found at configure time and the installed copy next to this executable
/// (bin/../share/cubemono, under whatever prefix it was installed), else the script in the
/// source's tools/ (a build tree's executable).
std::string plot_python() {
  const char* env = std::getenv("CUBEMONO_PYTHON");
  return env && *env ? env : CUBEMONO_PLOT_PYTHON;
}
std::string plot_script() {
  const char* env = std::getenv("CUBEMONO_PLOT_SCRIPT");
  if (env && *env) return env;
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path installed = (self.parent_path() / CUBEMONO_PLOT_SCRIPT_RELATIVE).lexically_normal();
    if (std::filesystem::exists(installed, ec)) return installed.string();
  }
  return CUBEMONO_PLOT_SCRIPT_SOURCE;
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::vector<std::string> figure_list(const std::string& only) {
  if (only.empty()) return figure_names();
  std::vector<std::string> out;
  if (only.back() == ',') throw UsageError("--only: an empty figure name in '" + only + "'");
  std::stringstream in(only);
  for (std::string name; std::getline(in, name, ',');) {
    if (name.empty()) throw UsageError("--only: an empty figure name in '" + only + "'");
    bool known = false;
    for (const std::string& n : figure_names()) known = known || n == name;
    if (!known) {
      std::string all;
      for (const std::string& n : figure_names()) all += (all.empty() ? "" : ", ") + n;
      throw UsageError("--only: unknown figure '" + name + "' (one of " + all + ")");
    }
    out.push_back(name);
  }
  if (out.empty()) throw UsageError("--only: no figure named");
  return out;
}

}  // namespace

Command declare_figures(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("figures", "every figure of the paper (and new ones), data and PNG/PDF, into DIR");
  auto out = std::make_shared<std::string>();
  auto quick = std::make_shared<bool>(false);
  auto only = std::make_shared<std::string>();
  sub->add_option("--out", *out, "output directory (one folder per figure)")->required()->check(non_empty());
  sub->add_flag("--quick", *quick, "small lattices and few M (seconds; what the test suite runs)");
  sub->add_option("--only", *only, "comma-separated figure names (default: all)")->check(non_empty());
  std::string names;
  for (const std::string& n : figure_names()) names += "  " + n + "\n";
  sub->footer("Each figure goes to DIR/<name>/: figure.json (parameters, key numbers, checks), caption.txt, the data\n"
              "(CSV, JSON, .npy) and <name>.png and <name>.pdf drawn from it by tools/plot_figures.py (matplotlib;\n"
              "$CUBEMONO_PYTHON and $CUBEMONO_PLOT_SCRIPT override the interpreter and the script). Progress on stderr.\n"
              "The figures:\n" + names +
              "Exit status: 0 every figure written, 2 bad input or a figure that could not be computed or drawn\n"
              "(the figures before it stay written; that one's folder stays as it was, or absent).");
  return [=] {
    namespace fs = std::filesystem;
    const std::vector<std::string> list = figure_list(*only);
    FigureOptions options;
    options.quick = *quick;
    const auto run_start = std::chrono::steady_clock::now();
    auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count(); };
    double typical_left = 0, typical_done = 0;
    for (const std::string& name : list) typical_left += figure_typical_seconds(name, *quick);
    std::size_t done = 0;
    for (const std::string& name : list) {
      const auto start = std::chrono::steady_clock::now();
      std::cerr << "figures: [" << static_cast<long>(elapsed()) << " s] " << name << ": computing\n";
      FigureData data;
      try {
        data = figure_data(name, options, [&](const std::string& m) {
          std::cerr << "figures: [" << static_cast<long>(elapsed()) << " s] " << name << ": " << m << "\n";
        });
      } catch (const FigureNotComputed& e) {
        std::cerr << "figures: " << name << ": could not be computed: " << e.what() << "; its folder is unchanged\n";
        return 2;
      }
      const fs::path final_dir = fs::path(*out) / name;
      // The data and both drawings are made in the staging folder; the figure's folder switches to
      // them in one step only once both images exist.
      replace_folder(final_dir.string(), [&](const std::string& stage) {
        write_new_files(stage, data.files);
        std::cerr << "figures: " << name << ": drawing\n";
        const std::string command = shell_quote(plot_python()) + " " + shell_quote(plot_script()) + " " + shell_quote(stage) + " 1>&2";
        const int status = std::system(command.c_str());
        const bool drawn = status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0;
        const fs::path png = fs::path(stage) / (name + ".png"), pdf = fs::path(stage) / (name + ".pdf");
        std::error_code ec;
        if (!drawn || !fs::exists(png) || !fs::exists(pdf) || fs::file_size(png, ec) == 0 || fs::file_size(pdf, ec) == 0)
          throw UsageError("figure '" + name + "' could not be drawn (" + command + " exited " +
                           std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                           "; its messages are above; tools/install-deps.sh installs python3-matplotlib)");
      }, [](const std::string& m) { std::cerr << "figures: " << m << "\n"; });
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      char took[32];
      std::snprintf(took, sizeof took, "%.1f s", seconds);
      std::cout << name << ": " << (final_dir / (name + ".png")).string() << ", " << (final_dir / (name + ".pdf")).string() << " ("
                << data.files.size() << " data files, " << took << ")\n  " << data.caption << "\n";
      // The estimate: the typical times of the figures left, scaled by this run's speed so far.
      ++done;
      const double typical = figure_typical_seconds(name, *quick);
      typical_done += typical;
      typical_left -= typical;
      std::cerr << "figures: " << done << " of " << list.size() << " done in " << static_cast<long>(elapsed()) << " s";
      if (done < list.size()) std::cerr << ", about " << static_cast<long>(typical_left * elapsed() / std::max(typical_done, 1e-9) + 0.5) << " s left";
      std::cerr << "\n";
    }
    return 0;
  };
}

}  // namespace cubemono::cli

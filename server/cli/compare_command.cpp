// dambreak compare CASE_A CASE_B [--set key=value ...] [--out FILE]: runs two cases (presets or
// case files; the --set overrides apply to both) and sets their observables side by side.
#include <fstream>
#include <iostream>

#include "orchestration/comparison.hpp"
#include "orchestration/case_run.hpp"
#include "server/cli/case_source.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/progress_bar.hpp"

namespace dambreak::cli {

int compare_command(const Args& args) {
  std::vector<std::string> names;
  std::vector<std::pair<std::string, std::string>> overrides;
  std::string out;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--set" && i + 1 < args.size()) {
      const std::string kv = args[++i];
      const auto eq = kv.find('=');
      if (eq == std::string::npos) throw std::invalid_argument("--set expects key=value");
      overrides.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
    } else if (args[i] == "--out" && i + 1 < args.size()) {
      out = args[++i];
    } else if (!args[i].empty() && args[i][0] != '-') {
      names.push_back(args[i]);
    } else {
      throw std::invalid_argument("unknown option '" + args[i] + "'");
    }
  }
  if (names.size() != 2) throw std::invalid_argument("usage: dambreak compare CASE_A CASE_B [--set key=value ...] [--out FILE]");
  std::vector<nlohmann::json> results;
  for (const auto& n : names) {
    CaseSource source;
    (n.size() > 5 && n.substr(n.size() - 5) == ".json" ? source.file : source.preset) = n;
    source.overrides = overrides;
    std::cerr << n << "\n";
    results.push_back(orchestration::run_case_json(load_case_json(source), [](const Progress& p) { print_progress(p); }));
  }
  const nlohmann::json cmp = orchestration::compare_results(names[0], results[0], names[1], results[1]);
  if (out.empty()) std::cout << cmp.dump(2) << "\n";
  else std::ofstream(out) << cmp.dump(2) << "\n";
  return 0;
}

}  // namespace dambreak::cli

// dambreak stability [--fast] [--out docs/stability.md]: runs the stiff and extreme cases and
// publishes, for each, whether it completed or what stopped it, its cost, its worst density
// deviation, energy drift and particles lost.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "orchestration/stability/stability_report.hpp"
#include "server/cli/commands.hpp"

namespace dambreak::cli {

int stability_command(const Args& args) {
  bool fast = false;
  std::string out = "docs/stability.md";
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--fast") fast = true;
    else if (args[i] == "--out" && i + 1 < args.size()) out = args[++i];
    else throw std::invalid_argument("unknown option '" + args[i] + "'");
  }
  std::vector<orchestration::StabilityRow> rows;
  for (const auto& sc : orchestration::stability_suite(fast)) {
    std::fprintf(stderr, "%-22s %-55s ", sc.group.c_str(), sc.name.c_str());
    rows.push_back(orchestration::run_stability_case(sc));
    const orchestration::StabilityRow& r = rows.back();
    std::fprintf(stderr, "%s in %.1f s%s%s\n", r.status.c_str(), r.wall_seconds, r.reason.empty() ? "" : ": ", r.reason.c_str());
  }
  std::ofstream(out) << orchestration::stability_markdown(rows, fast);
  std::cerr << "wrote " << out << "\n";
  int unexpected = 0;
  for (const auto& r : rows) unexpected += !r.as_expected || (r.status == "completed" && r.lost > 0);
  return unexpected == 0 ? 0 : 3;
}

}  // namespace dambreak::cli

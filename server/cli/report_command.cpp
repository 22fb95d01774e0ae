// dambreak report [--out docs/paper-reproduction.md] [--quick] [--impact-loads]: reruns the paper's
// cases, the experiments and the error-against-run-time studies, and writes the report with its
// figures (docs/figures/). --quick uses coarse resolutions (for a smoke test); --impact-loads
// writes the section on the load near the floor alone.
#include <filesystem>
#include <fstream>
#include <iostream>

#include "orchestration/report/paper_report.hpp"
#include "orchestration/report/report_sections.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/progress_bar.hpp"

namespace dambreak::cli {

int report_command(const Args& args) {
  std::string out = "docs/paper-reproduction.md";
  bool quick = false, impact_loads_only = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--out" && i + 1 < args.size()) out = args[++i];
    else if (args[i] == "--quick") quick = true;
    else if (args[i] == "--impact-loads") impact_loads_only = true;
    else throw std::invalid_argument("unknown option '" + args[i] + "'");
  }
  // Each case run once, for its table and the scorecard, named on stderr before its progress bar.
  orchestration::VariantRuns runs([](const std::string& label) { std::cerr << label << "\n"; }, [](const Progress& p) { print_progress(p); });
  const std::filesystem::path doc(out);
  const std::string md = impact_loads_only ? orchestration::impact_load_section(quick, runs)  // that section alone
                                           : orchestration::paper_report(quick, doc.parent_path() / "figures", runs);
  std::ofstream(doc, std::ios::binary) << md;
  std::cerr << "wrote " << doc.string() << "\n";
  return 0;
}

}  // namespace dambreak::cli

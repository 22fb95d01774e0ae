// dambreak study CASE (--dx 0.04,0.02,0.01 | --budget-seconds S [--rungs 3]) [--integrator a,b]
// [--kernel ...] [--boundary ...] [--viscosity ...] [--shifting ...] [--precision double,single] [--set key=value ...]
// [--out FILE.md] [--svg FILE.svg]: error against run time, the rungs run here one after another.
// The request is read, planned and reported by the same code as POST /studies.
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include "orchestration/case_run.hpp"
#include "orchestration/study/study_plan.hpp"
#include "orchestration/study/study_report.hpp"
#include "server/cli/case_source.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/option_values.hpp"
#include "server/cli/progress_bar.hpp"

namespace dambreak::cli {

namespace {
nlohmann::json list_of(const std::string& option, const std::string& list, bool numbers) {
  nlohmann::json out = nlohmann::json::array();
  std::stringstream s(list);
  for (std::string item; std::getline(s, item, ',');) {
    if (item.empty()) continue;
    if (!numbers) {
      out.push_back(item);
      continue;
    }
    out.push_back(number_option(option, item, -INFINITY, INFINITY));  // ranges are the study request's to check
  }
  return out;
}
}  // namespace

int study_command(const Args& given) {
  Args args = given;
  nlohmann::json request = nlohmann::json::object(), variants = nlohmann::json::object();
  std::string out, svg;
  Args rest;
  for (std::size_t i = 0; i < args.size(); ++i) {
    auto value = [&] {
      if (i + 1 >= args.size()) throw std::invalid_argument(args[i] + " needs a value");
      return args[++i];
    };
    const std::string& a = args[i];
    bool axis = false;
    for (const auto& ax : orchestration::variant_axes())
      if (a == std::string("--") + ax.key) variants[ax.key] = list_of(a, value(), false), axis = true;
    if (axis) continue;
    if (a == "--dx") request["dx"] = list_of(a, value(), true);
    else if (a == "--budget-seconds") request["budget_seconds"] = number_option(a, value(), -INFINITY, INFINITY);
    else if (a == "--rungs") request["rungs"] = integer_option(a, value(), 2, 6);
    else if (a == "--out") out = value();
    else if (a == "--svg") svg = value();
    else rest.push_back(a);
  }
  const CaseSource source = take_case_source(rest);
  if (!rest.empty()) throw std::invalid_argument("unknown option '" + rest.front() + "'");
  request["case"] = load_case_json(source);
  if (!variants.empty()) request["variants"] = variants;
  const orchestration::StudySpec spec = orchestration::parse_study_spec(request);
  const orchestration::StudyPlan plan = orchestration::plan_study(spec);
  std::cerr << "plan: " << plan.summary.dump() << "\n";
  std::vector<orchestration::StudyRun> runs;
  for (const auto& rung : plan.rungs) {
    std::cerr << rung.variant.dump() << " dx = " << rung.dx << " (predicted " << rung.predicted_seconds << " s)\n";
    runs.push_back({rung.variant, rung.dx, orchestration::run_case_json(rung.case_json, [](const Progress& p) { print_progress(p); }), rung.predicted_seconds});
  }
  nlohmann::json table = orchestration::study_table(runs);
  table["plan"] = plan.summary;
  std::cout << table.dump(2) << "\n";
  if (!out.empty()) std::ofstream(out) << orchestration::study_markdown(table);
  if (!svg.empty()) std::ofstream(svg) << orchestration::study_svg(table);
  return 0;
}

}  // namespace dambreak::cli

// dambreak study CASE --dx 0.04,0.02,0.01 [--integrator beeman,symplectic] [--kernel ...]
// [--boundary ...] [--set key=value ...] [--out FILE.md]: error against run time.
#include <fstream>
#include <iostream>
#include <sstream>

#include "api/study.hpp"
#include "server/cli/case_source.hpp"
#include "server/cli/commands.hpp"

namespace dambreak::cli {

namespace {
std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream s(list);
  for (std::string item; std::getline(s, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}
}  // namespace

int study_command(const Args& given) {
  Args args = given;
  std::vector<std::string> dxs, integrators{""}, kernels{""}, boundaries{""};
  std::string out;
  Args rest;
  for (std::size_t i = 0; i < args.size(); ++i) {
    auto value = [&] {
      if (i + 1 >= args.size()) throw std::invalid_argument(args[i] + " needs a value");
      return args[++i];
    };
    if (args[i] == "--dx") dxs = split(value());
    else if (args[i] == "--integrator") integrators = split(value());
    else if (args[i] == "--kernel") kernels = split(value());
    else if (args[i] == "--boundary") boundaries = split(value());
    else if (args[i] == "--out") out = value();
    else rest.push_back(args[i]);
  }
  const CaseSource source = take_case_source(rest);
  if (!rest.empty()) throw std::invalid_argument("unknown option '" + rest.front() + "'");
  if (dxs.size() < 2) throw std::invalid_argument("--dx needs at least two spacings, coarse to fine");
  std::vector<api::StudyRun> runs;
  for (const auto& integrator : integrators)
    for (const auto& kernel : kernels)
      for (const auto& boundary : boundaries)
        for (const auto& dx : dxs) {
          nlohmann::json body = load_case_json(source);
          nlohmann::json variant = nlohmann::json::object();
          if (!integrator.empty()) body["schemes"]["integrator"] = variant["integrator"] = integrator;
          if (!kernel.empty()) body["schemes"]["kernel"] = variant["kernel"] = kernel;
          if (!boundary.empty()) body["schemes"]["boundary"] = variant["boundary"] = boundary;
          body["resolution"]["dx"] = std::stod(dx);
          std::cerr << variant.dump() << " dx = " << dx << "\n";
          runs.push_back({variant, std::stod(dx), run_case_json(body, true)});
        }
  const nlohmann::json table = api::study_table(runs);
  std::cout << table.dump(2) << "\n";
  if (!out.empty()) std::ofstream(out) << api::study_markdown(table);
  return 0;
}

}  // namespace dambreak::cli

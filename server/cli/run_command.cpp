#include <fstream>
#include <iostream>

#include "api/case_json.hpp"
#include "api/result_json.hpp"
#include "server/cli/case_source.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/progress_bar.hpp"

namespace dambreak::cli {

int run_command(const Args& given) {
  Args args = given;
  const CaseSource source = take_case_source(args);
  std::string out_file;
  bool quiet = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--out" && i + 1 < args.size()) out_file = args[++i];
    else if (args[i] == "--quiet") quiet = true;
    else throw std::invalid_argument("unknown option '" + args[i] + "'");
  }
  const CaseConfig config = api::parse_and_validate_case(load_case_json(source));
  Simulation sim(config);
  RunControl control;
  if (!quiet) control.on_progress = [](const Progress& p) { print_progress(p); };
  const RunResult result = sim.run(control);
  nlohmann::json j = api::result_json(result, config.resolution.dx);
  j["case"] = api::case_to_json(config);
  if (out_file.empty()) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::ofstream(out_file) << j.dump(2) << "\n";
    if (!std::ofstream(out_file, std::ios::app)) throw std::runtime_error("cannot write '" + out_file + "'");
  }
  if (result.status != RunStatus::Completed) {
    std::cerr << "run " << status_name(result.status) << ": " << result.message << "\n";
    return 3;
  }
  return 0;
}

}  // namespace dambreak::cli

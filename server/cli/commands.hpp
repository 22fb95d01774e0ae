#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace dambreak::cli {

using Args = std::vector<std::string>;
int run_command(const Args& args);    // dambreak run CASE.json | --preset NAME [--set k=v]... [--out FILE]
int bench_command(const Args& args);  // dambreak bench [--preset NAME] [--time T] [--set k=v]...
int serve_command(const Args& args);
int stability_command(const Args& args);
int presets_command(const Args& args);
int compare_command(const Args& args);    // dambreak compare CASE_A CASE_B [--set k=v]... [--out FILE]
int study_command(const Args& args);
int render_command(const Args& args);     // dambreak render RESULT.json DIR [--color p]
int report_command(const Args& args);     // dambreak report [--out docs/paper-reproduction.md] [--quick]      // dambreak study CASE --dx a,b,c [--integrator ...] [--kernel ...] [--boundary ...]

// Runs a case JSON and returns its result JSON with the case in it (progress bar on stderr).
nlohmann::json run_case_json(const nlohmann::json& body, bool progress);    // dambreak presets [NAME]: the names, or one preset's case JSON  // dambreak stability [--fast] [--out docs/stability.md]  // dambreak serve [--host H] [--port P] [--data-dir D] [--workers N]

}  // namespace dambreak::cli

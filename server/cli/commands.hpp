#pragma once
// The dambreak executable's commands: each parses its options, calls the library and prints.
#include <string>
#include <vector>

namespace dambreak::cli {

using Args = std::vector<std::string>;
int run_command(const Args& args);        // dambreak run CASE.json | --preset NAME [--set k=v]... [--out FILE] [--vtk DIR]
int bench_command(const Args& args);      // dambreak bench [--preset NAME] [--set k=v]... | --scaling [PARTICLE_STEPS]
int serve_command(const Args& args);      // dambreak serve [--host H] [--port P] [--store S] [--workers N] [--token-file F]
int stability_command(const Args& args);  // dambreak stability [--fast] [--out docs/stability.md]
int presets_command(const Args& args);    // dambreak presets [NAME]: the names, or one preset's case JSON
int compare_command(const Args& args);    // dambreak compare CASE_A CASE_B [--set k=v]... [--out FILE]
int study_command(const Args& args);      // dambreak study CASE --dx a,b,c | --budget-seconds S [--integrator ...] ...
int render_command(const Args& args);     // dambreak render RESULT.json DIR [--color p] [--animate]
int report_command(const Args& args);     // dambreak report [--out docs/paper-reproduction.md] [--quick] [--impact-loads]

}  // namespace dambreak::cli

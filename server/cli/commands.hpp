#pragma once
#include <string>
#include <vector>

namespace dambreak::cli {

using Args = std::vector<std::string>;
int run_command(const Args& args);    // dambreak run CASE.json | --preset NAME [--set k=v]... [--out FILE]
int bench_command(const Args& args);  // dambreak bench [--preset NAME] [--time T] [--set k=v]...
int serve_command(const Args& args);
int stability_command(const Args& args);
int presets_command(const Args& args);    // dambreak presets [NAME]: the names, or one preset's case JSON  // dambreak stability [--fast] [--out docs/stability.md]  // dambreak serve [--host H] [--port P] [--data-dir D] [--workers N]

}  // namespace dambreak::cli

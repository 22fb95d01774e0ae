// dambreak: 2D SPH dam-break simulations from the command line or as an HTTP service.
#include <cstdio>
#include <exception>
#include <string>

#include "engine/scene/case_config.hpp"
#include "server/cli/commands.hpp"

namespace {
const char* kUsage =
    "usage:\n"
    "  dambreak run CASE.json [--set key=value ...] [--out RESULT.json] [--vtk DIR] [--quiet]\n"
    "  dambreak run --preset NAME [--set key=value ...] [--out RESULT.json] [--vtk DIR] [--quiet]\n"
    "  dambreak bench [--preset NAME] [--set key=value ...] | --scaling [PARTICLE_STEPS] [--set key=value ...]\n"
    "  dambreak serve [--host 127.0.0.1] [--port 8080] [--store files:DIR | postgresql://...] [--workers 1] [--token-file FILE] [--insecure]\n"
    "                 [--server-name NAME] [--lease-seconds 5] [--max-attempts 3]   (shared store; or DAMBREAK_DATABASE_URL)\n"
    "                 [--log-format text|json] [--max-connections 4096] [--max-connections-per-client 256]   (the others: docs/service.md)\n"
    "  dambreak stability [--fast] [--out docs/stability.md]\n"
    "  dambreak presets [NAME]\n"
    "  dambreak render RESULT.json DIR [--color p|rho|speed|vx|vy] [--scale fixed|percentile] [--width 960] [--animate] [--fps 10]\n"
    "  dambreak report [--out docs/paper-reproduction.md] [--quick]\n"
    "  dambreak compare CASE_A CASE_B [--set key=value ...] [--out FILE]\n"
    "  dambreak study CASE (--dx 0.04,0.02,0.01 | --budget-seconds 120 [--rungs 3]) [--integrator beeman,symplectic] [--kernel ...] [--boundary ...] [--viscosity ...] [--shifting ...] [--precision double,single] [--out FILE.md] [--svg FILE.svg]\n"
    "presets: paper-obstacle-solid, paper-obstacle-perforated, ritter, stoker, martin-moyce, buchner (dambreak presets lists them)\n";
}

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  const std::string command = argv[1];
  const dambreak::cli::Args args(argv + 2, argv + argc);
  try {
    if (command == "run") return dambreak::cli::run_command(args);
    if (command == "bench") return dambreak::cli::bench_command(args);
    if (command == "serve") return dambreak::cli::serve_command(args);
    if (command == "stability") return dambreak::cli::stability_command(args);
    if (command == "presets") return dambreak::cli::presets_command(args);
    if (command == "compare") return dambreak::cli::compare_command(args);
    if (command == "study") return dambreak::cli::study_command(args);
    if (command == "render") return dambreak::cli::render_command(args);
    if (command == "report") return dambreak::cli::report_command(args);
    std::fputs(kUsage, stderr);
    return 2;
  } catch (const dambreak::CaseError& e) {
    std::fprintf(stderr, "dambreak: invalid case at %s: %s\n", e.field.c_str(), e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dambreak: %s\n", e.what());
    return 2;
  }
}

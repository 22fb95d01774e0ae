#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "api/json/case_json.hpp"
#include "api/formats/vtk_frames.hpp"
#include "api/json/result_json.hpp"
#include "engine/scene/scene_geometry.hpp"
#include "server/cli/case_source.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/progress_bar.hpp"
#include "engine/text/printf_string.hpp"

namespace dambreak::cli {

namespace {
// --vtk DIR: frame_NNNN.vtu for each frame, walls.vtu (wall and obstacle particles, with their
// density and pressure at the end), geometry.vtu (the tank's and obstacles' outlines as lines),
// and frames.pvd giving ParaView each frame's time.
void write_vtk(const std::filesystem::path& dir, const nlohmann::json& result, const Simulation& sim) {
  std::filesystem::create_directories(dir);
  auto write = [&](const std::string& name, const std::string& content) {
    std::ofstream out(dir / name, std::ios::binary);
    out << content;
    if (!out) throw std::runtime_error("cannot write '" + (dir / name).string() + "'");
  };
  std::vector<std::pair<double, std::string>> files;
  for (std::size_t k = 0; result.contains("frames") && k < result["frames"].size(); ++k) {
    const std::string name = printf_string("frame_%04zu.vtu", k);
    write(name, api::frame_vtu(result, k));
    files.emplace_back(result["frames"][k]["t"].get<double>(), name);
  }
  const ParticleStore& w = sim.walls();
  auto vec = [](const Field& f) { return std::vector<double>(f.data(), f.data() + f.size()); };
  write("walls.vtu", api::vtu_points({vec(w.x), vec(w.y), {{"rho", vec(w.rho)}, {"p", vec(w.p)}}, w.three_d() ? vec(w.z) : std::vector<double>{}}));
  if (sim.config().dimension == 3) {  // the box's outlines are its wall particles; no 2D outlines to draw
    write("frames.pvd", api::pvd_collection(files));
    return;
  }
  const SceneGeometry geometry(sim.config());
  std::vector<api::Outline> outlines{{geometry.tank_outline(), false}};
  for (const Path& o : geometry.obstacles()) outlines.push_back({o, true});
  write("geometry.vtu", api::vtu_outlines(outlines));
  write("frames.pvd", api::pvd_collection(files));
}
}  // namespace

int run_command(const Args& given) {
  Args args = given;
  const CaseSource source = take_case_source(args);
  std::string out_file, vtk_dir;
  bool quiet = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--out" && i + 1 < args.size()) out_file = args[++i];
    else if (args[i] == "--quiet") quiet = true;
    else if (args[i] == "--vtk" && i + 1 < args.size()) vtk_dir = args[++i];
    else throw std::invalid_argument("unknown option '" + args[i] + "'");
  }
  const CaseConfig config = api::parse_and_validate_case(load_case_json(source));
  Simulation sim(config);
  RunControl control;
  if (!quiet) control.on_progress = [](const Progress& p) { print_progress(p); };
  const RunResult result = sim.run(control);
  nlohmann::json j = api::result_json(result);
  j["case"] = api::case_to_json(config);
  if (out_file.empty()) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::ofstream(out_file) << j.dump(2) << "\n";
    if (!std::ofstream(out_file, std::ios::app)) throw std::runtime_error("cannot write '" + out_file + "'");
  }
  if (!vtk_dir.empty()) write_vtk(vtk_dir, j, sim);
  if (result.status != RunStatus::Completed) {
    std::cerr << "run " << status_name(result.status) << ": " << result.message << "\n";
    return 3;
  }
  return 0;
}

}  // namespace dambreak::cli

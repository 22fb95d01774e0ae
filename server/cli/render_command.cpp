// dambreak render RESULT.json DIR [--color p]: pictures from a result the CLI wrote: one PNG per
// frame and the SVG plots the result has data for.
#include <filesystem>
#include <fstream>
#include <iostream>

#include "api/render/pictures.hpp"
#include "server/cli/commands.hpp"

namespace dambreak::cli {

int render_command(const Args& args) {
  if (args.size() < 2) throw std::invalid_argument("usage: dambreak render RESULT.json DIR [--color p|rho|speed|vx|vy]");
  std::string colour = "p";
  for (std::size_t i = 2; i + 1 < args.size(); i += 2)
    if (args[i] == "--color") colour = args[i + 1];
  std::ifstream in(args[0]);
  const nlohmann::json r = nlohmann::json::parse(in, nullptr, false);
  if (r.is_discarded() || !r.contains("case")) throw std::invalid_argument(args[0] + " is not a result written by dambreak run");
  const std::filesystem::path dir = args[1];
  std::filesystem::create_directories(dir);
  const api::TankView view = api::view_of_case(r["case"]);
  int written = 0;
  for (std::size_t k = 0; r.contains("frames") && k < r["frames"].size(); ++k, ++written)
    std::ofstream(dir / ("frame_" + std::to_string(k) + ".png"), std::ios::binary) << api::frame_png(r, k, colour, view);
  const std::pair<const char*, std::string (*)(const nlohmann::json&)> plots[] = {
      {"front.svg", api::front_svg}, {"energy.svg", api::energy_svg}, {"pressure_history.svg", api::pressure_history_svg}};
  for (const auto& [name, draw] : plots) {
    try {
      std::ofstream(dir / name) << draw(r);
      ++written;
    } catch (const std::invalid_argument&) {  // the result has no such output
    }
  }
  std::cerr << "wrote " << written << " pictures to " << dir.string() << "\n";
  return 0;
}

}  // namespace dambreak::cli

// dambreak render RESULT.json DIR [--color p] [--scale fixed|percentile] [--width 960] [--animate]
// [--fps 10]: pictures from a result the CLI wrote: one PNG per frame, the SVG plots the result has
// data for, and with --animate every frame as one looping GIF.
#include <filesystem>
#include <fstream>
#include <iostream>

#include "api/render/frame_picture.hpp"
#include "api/render/pictures.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/option_values.hpp"

namespace dambreak::cli {

int render_command(const Args& args) {
  const std::string usage = "usage: dambreak render RESULT.json DIR [--color p|rho|speed|vx|vy] [--scale fixed|percentile] [--width 960] [--animate] [--fps 10]";
  if (args.size() < 2) throw std::invalid_argument(usage);
  api::FrameStyle style;
  bool animate = false;
  int fps = 10;
  for (std::size_t i = 2; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--animate") {
      animate = true;
      continue;
    }
    if (i + 1 >= args.size()) throw std::invalid_argument(a + " needs a value; " + usage);
    const std::string& v = args[++i];
    if (a == "--color") style.field = v;
    else if (a == "--scale") style.scale = api::scale_mode(v);
    else if (a == "--width") style.width = integer_option(a, v, 100, 4000);
    else if (a == "--fps") fps = integer_option(a, v, 1, 50);
    else throw std::invalid_argument("unknown option " + a + "; " + usage);
  }
  std::ifstream in(args[0]);
  const nlohmann::json r = nlohmann::json::parse(in, nullptr, false);
  if (r.is_discarded() || !r.contains("case")) throw std::invalid_argument(args[0] + " is not a result written by dambreak run");
  const std::filesystem::path dir = args[1];
  std::filesystem::create_directories(dir);
  const api::TankView view = api::view_of_case(r["case"]);
  int written = 0;
  for (std::size_t k = 0; r.contains("frames") && k < r["frames"].size(); ++k, ++written)
    std::ofstream(dir / ("frame_" + std::to_string(k) + ".png"), std::ios::binary) << api::frame_png(r, k, style, view);
  if (animate) {
    std::ofstream(dir / "animation.gif", std::ios::binary) << api::animation_gif(r, style, view, static_cast<int>(std::lround(100.0 / fps)));
    ++written;
  }
  const std::pair<const char*, std::string (*)(const nlohmann::json&)> plots[] = {
      {"front.svg", api::front_svg}, {"energy.svg", api::energy_svg}, {"pressure_history.svg", api::pressure_history_svg}};
  for (const auto& [name, draw] : plots) {
    std::string svg;
    try {
      svg = draw(r);
    } catch (const std::invalid_argument&) {  // the result has no such output: no file
      continue;
    }
    std::ofstream(dir / name) << svg;
    ++written;
  }
  std::cerr << "wrote " << written << " pictures to " << dir.string() << "\n";
  return 0;
}

}  // namespace dambreak::cli

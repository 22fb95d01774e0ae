#include "orchestration/report/paper_report.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "api/presets/presets.hpp"
#include "api/render/frame_picture.hpp"
#include "api/render/pictures.hpp"
#include "orchestration/comparison.hpp"
#include "orchestration/report/report_sections.hpp"
#include "orchestration/study/study_report.hpp"

namespace dambreak::orchestration {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json with(json body, const std::vector<std::pair<std::string, json>>& set) {
  for (const auto& [k, v] : set) api::set_by_dotted_path(body, k, v);
  return body;
}

void write(const fs::path& file, const std::string& content) { std::ofstream(file, std::ios::binary) << content; }

// The paper's sec. 3.2: solid against perforated obstacle.
std::string paper_obstacles_section(bool quick, const fs::path& figures, VariantRuns& runs) {
  std::ostringstream md;
  const std::vector<std::pair<std::string, json>> paper_set = quick ? std::vector<std::pair<std::string, json>>{{"resolution.dx", 0.01}}
                                                                    : std::vector<std::pair<std::string, json>>{};
  const json solid = runs.run_case("paper-obstacle-solid", with(api::preset("paper-obstacle-solid"), paper_set));
  const json holes = runs.run_case("paper-obstacle-perforated", with(api::preset("paper-obstacle-perforated"), paper_set));
  const json cmp = compare_results("solid", solid, "perforated", holes);
  md << "## The paper's obstacles (sec. 3.2, figs. 8 and 9)\n\n"
     << "Tank 1.2 m, column 0.4 x 0.5 m, obstacle 0.2 m high and 0.04 m wide at x = 0.6 m (perforated: three slots "
        "0.02 m high at y = 0.03, 0.09, 0.15 m), dx = " << solid["case"]["resolution"]["dx"] << " m, h = 1.4 dx, repulsive walls, "
        "Beeman, Shepard every 30 steps. Solid: " << solid["stats"]["fluid_particles"] << " fluid + " << solid["stats"]["wall_particles"]
     << " wall particles, " << solid["stats"]["steps"] << " steps, " << format_number(solid["stats"]["wall_seconds"], "%.1f")
     << " s; perforated: " << holes["stats"]["steps"] << " steps, " << format_number(holes["stats"]["wall_seconds"], "%.1f") << " s.\n\n";
  md << "| t [s] | solid | perforated |\n|---|---|---|\n";
  for (std::size_t k = 0; k < solid["frames"].size(); ++k) {
    const std::string t = format_number(solid["frames"][k]["t"], "%.2f");
    for (const auto& [name, r] : {std::pair<std::string, const json*>{"solid", &solid}, {"perforated", &holes}})
      write(figures / ("paper_" + name + "_" + t + ".png"), api::frame_png(*r, k, api::FrameStyle{"p", api::ScaleMode::Fixed, 720}, api::view_of_case((*r)["case"])));
    md << "| " << t << " | ![solid " << t << "](figures/paper_solid_" << t << ".png) | ![perforated " << t << "](figures/paper_perforated_" << t
       << ".png) |\n";
  }
  md << "\nParticles coloured by pressure on a fixed scale, from 0 (blue) to rho g H of the highest water (red); the colour bar gives Pa.\n\n";
  // The same pictures as an animation (what GET /jobs/{id}/results/animation.gif serves), at dx 0.01, a frame every 0.05 s.
  const json animated = runs.run_case("paper-obstacle-solid, animated", with(api::preset("paper-obstacle-solid"), {{"resolution.dx", 0.01}, {"outputs.frames.times", nullptr}, {"outputs.frames.every", 0.05}}));
  write(figures / "paper_solid_animation.gif", api::animation_gif(animated, api::FrameStyle{"p", api::ScaleMode::Fixed, 480}, api::view_of_case(animated["case"])));
  md << "The solid obstacle at dx = 0.01 m, a frame every 0.05 s: ![animation](figures/paper_solid_animation.gif)\n\n";
  // Fig. 9: pressure up the right wall near 0.9 s, both obstacles on one plot.
  auto profile = [](const json& r, const std::string& label, double at) {
    const json& w = r["wall_pressure"];
    std::size_t best = 0;
    for (std::size_t k = 1; k < w["t"].size(); ++k)
      if (std::abs(w["t"][k].get<double>() - at) < std::abs(w["t"][best].get<double>() - at)) best = k;
    api::Series s{label, {}, {}};
    for (std::size_t m = 0; m < w["y"].size(); ++m)
      if (!w["pressure"][best][m].is_null()) s.x.push_back(w["pressure"][best][m].get<double>() / 1000), s.y.push_back(w["y"][m].get<double>());
    return s;
  };
  write(figures / "paper_wall_pressure_0.9.svg",
        api::svg_plot({"Pressure up the right wall at t = 0.9 s (paper fig. 9)", "p [kPa]", "y [m]"},
                      {profile(solid, "solid", 0.9), profile(holes, "perforated", 0.9)}));
  auto energy_series = [](const json& r, const std::string& label) {
    return api::Series{label, r["energy"]["t"].get<std::vector<double>>(), r["energy"]["total"].get<std::vector<double>>()};
  };
  write(figures / "paper_energy.svg", api::svg_plot({"Energy of the fluid", "t [s]", "E [J per m]"},
                                                    {energy_series(solid, "solid"), energy_series(holes, "perforated")}));
  md << "![wall pressure](figures/paper_wall_pressure_0.9.svg)\n\n![energy](figures/paper_energy.svg)\n\n";
  md << "| observable | solid | perforated | perforated - solid |\n|---|---|---|---|\n";
  const char* rows[][3] = {{"splash height at 0.25 s [m] (highest water over x in [0.55, 0.75] m)", "splash_height", "0"},
                           {"enclosed air at 0.7 s [m^2 per m]", "cavity_area", "1"},
                           {"run-up on the right wall at 0.9 s [m]", "runup", "2"}};
  for (const auto& row : rows) {
    const std::size_t k = static_cast<std::size_t>(row[2][0] - '0');
    md << "| " << row[0] << " | " << format_number(cmp["a"]["at"][k][row[1]], "%.4f") << " | " << format_number(cmp["b"]["at"][k][row[1]], "%.4f") << " | "
       << format_number(cmp["difference_b_minus_a"]["at"][k][row[1]], "%+.4f") << " |\n";
  }
  auto peak = [](const json& p) { return p.is_object() ? p["pressure"] : json(nullptr); };
  md << "| peak right-wall pressure within 0.05 s of 0.9 s [Pa] | " << format_number(peak(cmp["a"]["at"][2]["peak_wall_pressure"]), "%.0f") << " | "
     << format_number(peak(cmp["b"]["at"][2]["peak_wall_pressure"]), "%.0f") << " | " << format_number(cmp["difference_b_minus_a"]["at"][2]["peak_wall_pressure"], "%+.0f")
     << " |\n"
     << "| mean force on the right wall below 0.3 m within 0.05 s of 0.9 s [N per m] | " << format_number(cmp["a"]["at"][2]["mean_wall_force"], "%.1f")
     << " | " << format_number(cmp["b"]["at"][2]["mean_wall_force"], "%.1f") << " | " << format_number(cmp["difference_b_minus_a"]["at"][2]["mean_wall_force"], "%+.1f")
     << " |\n"
     << "| energy dissipated by 1.0 s (fraction of the initial) | " << format_number(cmp["a"]["energy"]["dissipated_fraction"]) << " | "
     << format_number(cmp["b"]["energy"]["dissipated_fraction"]) << " | " << format_number(cmp["difference_b_minus_a"]["dissipated_fraction"], "%+.3f") << " |\n"
     << "| energy left in the fluid at 1.0 s (fraction) | " << format_number(cmp["a"]["energy"]["fraction_remaining"]) << " | "
     << format_number(cmp["b"]["energy"]["fraction_remaining"]) << " | |\n\n"
     << "Dissipated = E(0) + W_walls - E(1 s): energy lost inside the fluid (artificial viscosity, the density filter), "
        "net of the work the wall forces did on it.\n\n";
  // The paper's four claims, each judged by the numbers above.
  auto verdict = [&](const std::string& claim, const json& a, const json& b, bool perforated_should_be_lower) {
    if (!a.is_number() || !b.is_number()) return "- " + claim + ": not measured\n";
    const bool lower = b.get<double>() < a.get<double>();
    return "- " + claim + ": " + (lower == perforated_should_be_lower ? "agrees" : "**disagrees**") + " (solid " + format_number(a, "%.4g") +
           ", perforated " + format_number(b, "%.4g") + ")\n";
  };
  md << "The paper's claims against these numbers:\n\n"
     << verdict("splash lower with holes at 0.25 s", cmp["a"]["at"][0]["splash_height"], cmp["b"]["at"][0]["splash_height"], true)
     << verdict("an air cavity behind the solid obstacle at 0.7 s but not behind the perforated one (enclosed air)",
                cmp["a"]["at"][1]["cavity_area"], cmp["b"]["at"][1]["cavity_area"], true)
     << verdict("lower pressure on the right wall near 0.9 s with holes (mean wall force)", cmp["a"]["at"][2]["mean_wall_force"],
                cmp["b"]["at"][2]["mean_wall_force"], true)
     << verdict("the perforated obstacle dissipates more energy", cmp["a"]["energy"]["dissipated_fraction"],
                cmp["b"]["energy"]["dissipated_fraction"], false)
     << "\nThe peak pressure in the window is one particle's impact. Runs are now reproducible (the same case gives the same "
        "bytes on every run and any thread count), but the peak still moves with anything that changes the last bit of a sum "
        "(another compiler, another build's instruction set), since the flow is chaotic after the first impact: before the sums were "
        "ordered, two runs of this code gave 3337 against 2149 Pa and 2268 against 2397 Pa. The wall force averaged over the "
        "window is the measure judged.\n"
     << "\nEnclosed air is measured over the whole tank: with holes, the jets through the slots run under the overflow "
        "and close pockets of air between them, which the paper's snapshots do not show at its (unstated) slot sizes.\n\n";
  return md.str();
}

// Martin & Moyce and Buchner, then the sections that compare scheme variants on them.
std::string experiments_section(bool quick, const fs::path& figures, VariantRuns& runs) {
  std::ostringstream md;
  const json mm = runs.run_case("martin-moyce", with(api::preset("martin-moyce"), {}));
  write(figures / "martin_moyce_front.svg", api::front_svg(mm));
  const json bu = runs.run_case("buchner", with(api::preset("buchner"), {}));
  write(figures / "buchner_p1.svg", api::pressure_history_svg(bu));
  const json& cf = mm["validation"]["clock_fit"];
  const json& pf = bu["validation"]["pressure_fit"];
  md << "## Experiments\n\n| experiment | error | run |\n|---|---|---|\n"
     << "| Martin & Moyce (1952) surge front | RMS dZ " << format_number(cf["rms_dZ"]) << " after a clock shift dT = " << format_number(cf["shift_T"])
     << " (" << cf["points"] << " points) | dx = a/20, " << format_number(mm["stats"]["wall_seconds"], "%.1f") << " s |\n"
     << "| Buchner (2002) P1 | RMS dP " << format_number(pf["rms_dP"]) << "; impact at T = " << format_number(pf["impact_T_sim"], "%.2f") << " (data "
     << format_number(pf["impact_T_exp"], "%.2f") << "); first peak P = " << format_number(pf["peak_P_sim"], "%.2f") << " (data " << format_number(pf["peak_P_exp"], "%.2f")
     << ") | dx = 0.02 m, " << format_number(bu["stats"]["wall_seconds"], "%.1f") << " s |\n\n"
     << "![Martin & Moyce](figures/martin_moyce_front.svg)\n\n![Buchner P1](figures/buchner_p1.svg)\n\n"
     << wall_pressure_section(quick, runs) << wall_load_section(quick, runs) << impact_load_section(quick, runs) << surge_front_section(quick, runs)
     << defaults_section(quick, runs);
  return md.str();
}

// Ritter and Stoker at three spacings: the depth error against the run's wall time.
std::string error_against_run_time_section(bool quick, const fs::path& figures, VariantRuns& runs) {
  std::ostringstream md;
  md << "## Error against run time\n\n";
  std::vector<api::Series> cost_curves;
  for (const char* name : {"ritter", "stoker"}) {
    std::vector<StudyRun> study;
    for (double dx : quick ? std::vector<double>{0.04, 0.02} : std::vector<double>{0.04, 0.02, 0.01}) {
      std::ostringstream label;
      label << name << " dx " << dx;
      study.push_back({json::object(), dx, runs.run_case(label.str(), with(api::preset(name), {{"resolution.dx", dx}}))});
    }
    const json table = study_table(study);
    api::Series curve{name, {}, {}};
    for (const auto& r : table["runs"]) curve.x.push_back(r["wall_seconds"]), curve.y.push_back(r["errors"]["l1"]);
    cost_curves.push_back(curve);
    md << "### " << name << "\n\n" << study_markdown(table) << "\n";
  }
  write(figures / "error_vs_runtime.svg",
        api::svg_plot({"Depth error against run time", "wall time [s]", "L1 / h0", true, true}, cost_curves));
  md << "![error against run time](figures/error_vs_runtime.svg)\n\n"
     << "The accuracy anchor (DualSPHysics 5.4 on the same set-ups): Ritter L1 0.052, 0.047, 0.046 and Stoker 0.036, 0.027, 0.028 "
        "at dp = 0.02, 0.01, 0.005 m.\n\n";
  return md.str();
}

std::string differences_section() {
  std::ostringstream md;
  md << "## Where this project differs from the paper, and why\n\n"
     << "- Table 1 counts 4,770 fluid particles; a 0.4 x 0.5 m column at 0.005 m spacing holds 8,000. We follow the text.\n"
     << "- The paper gives neither the obstacle's width nor its holes; ours is 0.04 m wide with three 0.02 m slots.\n"
     << "- The paper judges the obstacles by eye. Measured here, the splash, the enclosed air, the wall pressure and the energy "
        "dissipated are numbers (table above); the paper's claim that the perforated obstacle dissipates more energy is checked "
        "by the energy budget, not by the wall pressure alone.\n"
     << "- Its validation compares with Stoker's solution on a 40 m channel by eye; our closed-form comparisons report L1 and "
        "L-infinity depth errors and the front position at each time, beside their run time.\n";
  return md.str();
}

}  // namespace

std::string paper_report(bool quick, const fs::path& figures, VariantRuns& runs) {
  fs::create_directories(figures);
  std::ostringstream md;
  md << "# Reproducing LIU & ZHANG (2017) and measuring it\n\n"
     << "Generated by `build/dambreak report" << (quick ? " --quick" : "") << "` (do not edit by hand; figures in `figures/`).\n\n";
  md << paper_obstacles_section(quick, figures, runs) << experiments_section(quick, figures, runs)
     << error_against_run_time_section(quick, figures, runs) << differences_section();
  return md.str();
}

}  // namespace dambreak::orchestration

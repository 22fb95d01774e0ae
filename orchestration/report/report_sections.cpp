#include "orchestration/report/report_sections.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <vector>

#include "engine/reference/buchner.hpp"

namespace dambreak::orchestration {

using nlohmann::json;

namespace {

std::string fmt(const json& v, const char* f = "%.3f") { return format_number(v, f); }

// Why the runs of a table that did not complete stopped, as lines under the table.
class StopReasons {
 public:
  void note(const json& run, const std::string& spacing, const char* label) {
    if (run["status"] != "completed") lines_ << "- " << spacing << ", " << label << ": " << run["status"].get<std::string>() << ", " << run.value("message", "") << "\n";
  }
  std::string str() const { return lines_.str().empty() ? "" : "Runs that did not complete (their figures cover the time they ran):\n\n" + lines_.str() + "\n"; }

 private:
  std::ostringstream lines_;
};

// A row of the Buchner P1 tables: the fit of the run's P1 (its first sensor) against the data.
const char* const kP1Header =
    "| dx [m] | variant | status | impact T | sustained rise T | first peak | mean T 3-5 | lowest after impact | RMS dP | noise | wall [s] |\n"
    "|---|---|---|---|---|---|---|---|---|---|---|\n";
std::string p1_row(double dx, const char* label, const json& r) {
  const json& f = r["validation"]["pressure_fit"];
  const json& s = r["wall_pressure"]["sensors"][0];
  std::ostringstream row;
  row << "| " << dx << " | " << label << " | " << r["status"].get<std::string>() << " | " << fmt(f["impact_T_sim"], "%.2f") << " | "
      << fmt(f["rise_T_sim"], "%.2f") << " | " << fmt(f["peak_P_sim"]) << " | " << fmt(f["mean_P_T3_5_sim"]) << " | " << fmt(f["lowest_P_after_impact_sim"])
      << " | " << fmt(f["rms_dP"]) << " | " << fmt(s["noise_rms_over_rho_g_H"]) << " | " << fmt(r["stats"]["wall_seconds"], "%.1f") << " |\n";
  return row.str();
}

}  // namespace

std::string wall_pressure_section(bool quick, VariantRuns& runs) {
  const std::vector<Variant> variants = {{"dynamic walls, artificial viscosity (default)", "dynamic", "artificial"},
                                         {"mDBC slip walls, artificial viscosity", "mdbc-slip", "artificial"},
                                         {"dynamic walls, laminar + SPS", "dynamic", "laminar-sps"},
                                         {"dynamic walls, artificial viscosity, shifting", "dynamic", "artificial", "fickian"},
                                         {"mDBC slip walls, artificial viscosity, shifting", "mdbc-slip", "artificial", "fickian"},
                                         {"dynamic walls, artificial viscosity alpha 0.02, shifting", "dynamic", "artificial", "fickian", 0.02},
                                         {"dynamic walls, artificial viscosity, sensor at 0.12 m", "dynamic", "artificial", "none", 0.1, 0.12},
                                         {"mDBC slip walls, artificial viscosity, sensor at 0.12 m", "mdbc-slip", "artificial", "none", 0.1, 0.12}};
  std::ostringstream md;
  md << "### Buchner P1, by wall, viscosity and shifting\n\n"
     << "T = t sqrt(g/H), P = p/(rho g H), H = 0.6 m; the data: impact (P first above 0.3) at T = 2.62, sustained rise (the mean over the "
        "next 0.04 in T, 10 ms, first above 0.3) at T = 2.62, first peak 0.69, mean 0.55 over T in [3, 5]. A first-contact spike can set the "
        "impact but not the sustained rise. The sensor sits on the wall face with mDBC walls, 2h into the water otherwise (docs/method.md). Noise: RMS of "
        "the series (every 5 ms) minus its 10 ms running mean after the impact. Runs to t = 1.25 s (T = 5.06). Artificial viscosity has alpha = 0.1 unless the row says otherwise. The sensor is at the data's stated height, "
        "y = 0.16 m, unless the row says 0.12 m (0.2 H, where SPHinXsys and PySPH set this curve; see the next section for why).\n\n"
     << kP1Header;
  StopReasons stops;
  for (double dx : quick ? std::vector<double>{0.02} : std::vector<double>{0.02, 0.01})
    for (const Variant& v : variants) {
      const json& r = runs.run("buchner", v, {{"resolution.dx", dx}, {"time.end", 1.25}});
      stops.note(r, "dx " + fmt(dx, "%g") + " m", v.label);
      md << p1_row(dx, v.label, r);
    }
  md << "\n" << stops.str();
  return md.str();
}

std::string wall_load_section(bool quick, VariantRuns& runs) {
  const std::vector<Variant> variants = {{"dynamic walls (default)", "dynamic", "artificial"}, {"mDBC slip walls", "mdbc-slip", "artificial"}};
  const auto reference = decourcy_wall_load();
  std::ostringstream md;
  md << "### Buchner P1: the sensor height\n\n"
     << "Why P1 reads about 0.6 of the data's load after the impact. The data (digitised from Marrone et al. 2011, Fig. 5) are given for a "
        "sensor at y = 0.16 m. A fine published 2D solution of the same tank, De Courcy et al. (2024, CMAME 420:116700; incompressible "
        "delta-SPH at H/400, 8.4 mm sensors on the wall face, series as digitised by TrixiParticles.jl), reads 0.60 of the data's mean over T in [3, 5] there too, "
        "and rises there only after T = 2.7; lower on the wall it reads what the data read. The table sets this engine's wall load beside "
        "it: mean P over T in [3, 4] / [4, 5] at each of the reference's heights, on 8.4 mm faces. The sensors are placed as everywhere "
        "in this engine: on the wall face with mDBC walls (as the reference's), 2h into the water with dynamic walls (their first fluid "
        "layer is rarefied), so only the mDBC rows measure at the reference's place. The data's mean over [3, 4] / [4, 5] is 0.55 / 0.54.\n\n"
     << "| dx [m] | walls | status |";
  for (const WallLoadReference& c : reference) md << " y = " << c.y << " m |";
  md << " wall [s] |\n|---|---|---|";
  for (std::size_t k = 0; k <= reference.size(); ++k) md << "---|";
  md << "\n| H/400 | De Courcy et al. (2024) | published |";
  for (const WallLoadReference& c : reference) md << " " << fmt(c.mean_T3_4) << " / " << fmt(c.mean_T4_5) << " |";
  md << " |\n";
  std::ostringstream p1;  // the same runs, read at P1 as in the first table, down to dx 0.005 m
  p1 << "### Buchner P1 at every dx\n\n"
     << "The measures of the first table on the runs of the table above (to t = 1.9 s; the wall time is theirs), at all three spacings: "
        "the two walls without shifting (the first table's other variants are not run at 0.005 m for their cost). The lowest sample, "
        "RMS dP and noise cover these runs' T up to 7.68 (the first table's, 5.06), so at equal dx only they differ from the first table's.\n\n"
     << kP1Header;
  std::ostringstream p2;  // the same runs, read at P2
  StopReasons stops;
  p2 << "### Buchner P2: the run-up at 0.584 m\n\n"
     << "P2 sees only the run-up on the impact wall. The data (Marrone et al. 2011, Fig. 5): P first above 0.1 at T = 4.87, a peak of "
        "0.236 at T = 5.59, mean 0.119 over T in [4.5, 6.5], back under 0.02 by T = 6.3. Measured on the runs of the table above (to t = 1.9 s, "
        "T = 7.68; the wall time is theirs), sensors placed as there. RMS dP over the data's 47 points.\n\n"
     << "| dx [m] | walls | status | P above 0.1 at T | sustained rise T | peak | peak at T | mean T 4.5-6.5 | lowest after | RMS dP | wall [s] |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (double dx : quick ? std::vector<double>{0.02} : std::vector<double>{0.02, 0.01, 0.005})
    for (const Variant& v : variants) {
      const json& r = runs.run("buchner", v, {{"resolution.dx", dx}, {"time.end", 1.9}});
      stops.note(r, "dx " + fmt(dx, "%g") + " m", v.label);
      const std::string status = r["status"], wall = fmt(r["stats"]["wall_seconds"], "%.1f");
      md << "| " << dx << " | " << v.label << " | " << status << " |";
      for (const json& c : r["validation"]["wall_load"]["sensors"]) md << " " << fmt(c["mean_P_T3_4_sim"]) << " / " << fmt(c["mean_P_T4_5_sim"]) << " |";
      md << " " << wall << " |\n";
      p1 << p1_row(dx, v.label, r);
      const json f = r["validation"].value("p2_fit", json::object());
      p2 << "| " << dx << " | " << v.label << " | " << status << " | " << fmt(f.value("impact_T_sim", json()), "%.2f") << " | "
         << fmt(f.value("rise_T_sim", json()), "%.2f") << " | " << fmt(f.value("peak_P_sim", json())) << " | " << fmt(f.value("peak_T_sim", json()), "%.2f")
         << " | " << fmt(f.value("mean_P_sim", json())) << " | " << fmt(f.value("lowest_P_after_impact_sim", json())) << " | "
         << fmt(f.value("rms_dP", json())) << " | " << wall << " |\n";
    }
  md << "\nRead the 0.16 m column against the reference row: a 2D flow reads well under the data there. The data's level and their "
        "rise at T = 2.5 are what a 2D flow gives lower on the wall, between 0.06 and 0.16 m; SPHinXsys (test_2d_dambreak) and PySPH "
        "(dam_break_2d, Buchner) compare this same curve with a sensor at 0.2 H = 0.12 m (the rows so marked in the table above). "
        "The open question is the data's sensor height, not the engine; `validation.sensor_y` sets the height compared.\n\n";
  p2 << "\nAt 0.584 m the run-up sheet is a few particles thick, so at coarse dx the dynamic walls' sensor, 2h into the water, "
        "sits at its edge; mDBC's sensor is on the face.\n\n";
  md << p1.str() << "\n" << p2.str() << stops.str();
  return md.str();
}

std::string surge_front_section(bool quick, VariantRuns& runs) {
  const std::vector<Variant> variants = {{"artificial viscosity, dynamic floor (default)", "dynamic", "artificial"},
                                         {"laminar, dynamic (no-slip) floor", "dynamic", "laminar"},
                                         {"laminar + SPS, dynamic (no-slip) floor", "dynamic", "laminar-sps"},
                                         {"artificial viscosity, mDBC slip floor", "mdbc-slip", "artificial"},
                                         {"artificial viscosity, dynamic floor, shifting", "dynamic", "artificial", "fickian"},
                                         {"artificial viscosity alpha 0.02, dynamic floor, shifting", "dynamic", "artificial", "fickian", 0.02}};
  std::ostringstream md;
  md << "### Martin & Moyce front, by viscosity, floor and shifting\n\n"
     << "RMS of Z_sim - Z_exp over the n^2 = 2 table after the best clock shift (Z = z/a, T = t sqrt(2g/a)). "
        "The table's point (T 4.02, Z 5.00) lies 0.216 behind the chord of its neighbours, where every other point but those two lies "
        "within 0.075 of its own: the front's speed dZ/dT reads 1.29 before it and 2.12 after it, 1.6-1.7 on either side. It is the "
        "experiment's (PySPH's digitisation of the paper's Fig. 3 reads 4.03, 4.94). The straight line closest to it and its two "
        "neighbours misses them by an RMS of 0.040 over 19 points: a front of steady speed there cannot score under about 0.04 however "
        "right it is elsewhere. The last two columns give, at the same shift, the RMS over the other points and the residual there.\n\n"
     << "| dx | variant | status | RMS dZ | shift dT | points | wall [s] | RMS dZ without (4.02, 5.00) | dZ at (4.02, 5.00) |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  const double a = 0.05715;
  StopReasons stops;
  for (int per : quick ? std::vector<int>{20} : std::vector<int>{20, 40})
    for (const Variant& v : variants) {
      const json& r = runs.run("martin-moyce", v, {{"resolution.dx", a / per}});
      stops.note(r, "a/" + std::to_string(per), v.label);
      // A run that stopped before the front reached the table has no clock fit: its figures read n/a.
      const json c = r.value("validation", json::object()).value("clock_fit", json::object());
      auto fit = [&](const char* key) { return c.value(key, json()); };
      md << "| a/" << per << " | " << v.label << " | " << r["status"].get<std::string>() << " | " << fmt(fit("rms_dZ")) << " | "
         << fmt(fit("shift_T")) << " | " << (c.contains("points") ? c["points"].dump() : "n/a") << " | " << fmt(r["stats"]["wall_seconds"], "%.1f")
         << " | " << fmt(fit("rms_dZ_without_off_trend_point")) << " | " << fmt(fit("dZ_at_off_trend_point"), "%+.3f") << " |\n";
    }
  md << "\n" << stops.str();
  return md.str();
}

}  // namespace dambreak::orchestration

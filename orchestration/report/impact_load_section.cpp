// The report's section on the load near the floor at impact: each wall and pressure-term variant
// on Buchner's tank against the converged 2D solution of De Courcy et al. (2024) at its four
// heights, as small ensembles (mean and spread of each measure), at three spacings with the
// observed order and Richardson estimate, and a scorecard of the goals on the ensembles' means.
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "engine/reference/buchner.hpp"
#include "orchestration/report/ensemble.hpp"
#include "orchestration/study/study_report.hpp"
#include "orchestration/report/report_sections.hpp"

namespace dambreak::orchestration {

using nlohmann::json;
using orchestration::Spread;

namespace {

constexpr std::size_t kSensors = 4;
constexpr double kH = 0.6, kGravity = 9.81, kRho0 = 1000;

// The wall sensors of the reference: 8.4 mm faces at its heights, sampled every 1.25 ms, on the
// face or 2h into the water.
json reference_sensors(const char* placement) {
  json y = json::array();
  for (const WallLoadReference& r : decourcy_wall_load()) y.push_back(r.y);
  return {{"wall", "right"}, {"y", y}, {"every", 0.00125}, {"diameter", 0.0084}, {"placement", placement}};
}

// One run's measures at each height (compare_impact_load on its wall-pressure series) and its noise.
struct RunMeasures {
  std::vector<ImpactLoadFit> fits;
  std::vector<double> noise;
  double wall_seconds = NAN, lost = NAN;
  bool completed = false;
  std::string stop;
};

RunMeasures measure(const json& r) {
  RunMeasures m;
  m.completed = r.value("status", "") == "completed";
  if (!m.completed) m.stop = r.value("status", "?") + ": " + r.value("message", "");
  m.wall_seconds = r["stats"].value("wall_seconds", NAN);
  m.lost = r["stats"].value("particles_lost", NAN);
  const json& w = r["wall_pressure"];
  const double T_of_t = std::sqrt(kGravity / kH), P_of_p = 1 / (kRho0 * kGravity * kH);
  for (std::size_t k = 0; k < kSensors; ++k) {
    std::vector<FrontPoint> series;
    for (std::size_t s = 0; s < w["t"].size(); ++s) {
      const json& p = w["pressure"][s][k];
      series.push_back({w["t"][s].get<double>() * T_of_t, p.is_number() ? p.get<double>() * P_of_p : 0.0});  // dry: no load
    }
    m.fits.push_back(compare_impact_load(k, series));
    m.noise.push_back(w["sensors"][k].value("noise_rms_over_rho_g_H", NAN));
  }
  return m;
}

// The measures of a table, each read off one sensor's fit.
struct Measure {
  const char* name;
  double (*of)(const ImpactLoadFit&);
  const char* format;
};
const Measure kMeasures[] = {{"mean T 3-5", [](const ImpactLoadFit& f) { return f.mean_sim; }, "%.3f"},
                             {"first peak", [](const ImpactLoadFit& f) { return f.peak_sim; }, "%.2f"},
                             {"first peak T", [](const ImpactLoadFit& f) { return f.peak_T_sim; }, "%.3f"},
                             {"lowest after rise", [](const ImpactLoadFit& f) { return f.lowest_sim; }, "%.2f"},
                             {"RMS dP", [](const ImpactLoadFit& f) { return f.rms; }, "%.3f"}};

// An ensemble of one variant at one spacing.
struct Ensemble {
  double dx;
  std::vector<RunMeasures> runs;
  Spread at(std::size_t sensor, const Measure& m) const {
    std::vector<double> v;
    for (const RunMeasures& r : runs) v.push_back(m.of(r.fits[sensor]));
    return orchestration::spread_of(v);
  }
  Spread noise(std::size_t sensor) const {
    std::vector<double> v;
    for (const RunMeasures& r : runs) v.push_back(r.noise[sensor]);
    return orchestration::spread_of(v);
  }
  Spread wall_seconds() const {
    std::vector<double> v;
    for (const RunMeasures& r : runs) v.push_back(r.wall_seconds);
    return orchestration::spread_of(v);
  }
  double lost() const {
    double n = 0;
    for (const RunMeasures& r : runs) n += std::isfinite(r.lost) ? r.lost : 0;
    return n;
  }
  bool all_completed() const {
    for (const RunMeasures& r : runs)
      if (!r.completed) return false;
    return true;
  }
};

std::string fmt(double v, const char* f) { return format_number(json(v), f); }
std::string spread_text(const Spread& s, const char* f) {
  if (s.count == 0) return "n/a";
  if (s.count == 1 || s.low == s.high) return fmt(s.mean, f);
  return fmt(s.mean, f) + " (" + fmt(s.low, f) + " to " + fmt(s.high, f) + ")";
}

struct VariantPlan {
  Variant variant;
  std::vector<double> spacings;
  int members;         // at the coarser spacings
  int finest_members;  // at the finest
  const char* placement = "face";
  double h_over_dx = 1.4;  // the paper's (Table 1); DualSPHysics' 2D default is 1.2 sqrt(2) = 1.7
};

// Issue 32's goals on one ensemble's means, each with its figure. The closed forms are held to
// today's default's L1 (its own, for the default itself).
struct Goal {
  std::string name;
  double value;
  bool met;
};
struct OtherCases {
  double martin_moyce_rms, ritter_l1, stoker_l1;
};
std::vector<Goal> goals_of(const Ensemble& e, const OtherCases& c, const OtherCases& bar) {
  std::vector<Goal> g;
  const auto reference = decourcy_wall_load();
  auto mm = [&](std::size_t k) { return fmt(reference[k].y * 1000, "%.0f") + " mm"; };
  for (std::size_t k = 0; k < kSensors; ++k) {
    const double mean = e.at(k, kMeasures[0]).mean, ref = e.runs.front().fits[k].mean_ref;
    g.push_back({"mean vs ref, " + mm(k), mean / ref - 1, std::abs(mean / ref - 1) <= 0.05});
  }
  for (std::size_t k = 0; k < 3; ++k) {
    const ImpactLoadFit& r = e.runs.front().fits[k];
    const double peak = e.at(k, kMeasures[1]).mean, when = e.at(k, kMeasures[2]).mean;
    g.push_back({"peak vs ref, " + mm(k), peak / r.peak_ref - 1, std::abs(peak / r.peak_ref - 1) <= 0.25});
    g.push_back({"peak T - ref, " + mm(k), when - r.peak_T_ref, std::abs(when - r.peak_T_ref) <= 0.05});
  }
  double lowest = INFINITY, rms = 0, noise = 0;
  for (std::size_t k = 0; k < kSensors; ++k) {
    lowest = std::min(lowest, e.at(k, kMeasures[3]).low);
    rms = std::max(rms, e.at(k, kMeasures[4]).mean);
    noise = std::max(noise, e.noise(k).mean);
  }
  g.push_back({"lowest", lowest, lowest >= -0.1});
  g.push_back({"worst RMS", rms, rms <= 0.15});
  g.push_back({"worst noise", noise, noise < 0.1});
  g.push_back({"M&M RMS dZ", c.martin_moyce_rms, c.martin_moyce_rms <= 0.03});
  g.push_back({"lost", e.lost(), e.lost() == 0 && e.all_completed()});
  g.push_back({"Ritter L1", c.ritter_l1, c.ritter_l1 <= bar.ritter_l1 * 1.01});
  g.push_back({"Stoker L1", c.stoker_l1, c.stoker_l1 <= bar.stoker_l1 * 1.01});
  return g;
}

double protocol_l1_at_03(const json& r) {
  if (r.contains("validation") && r["validation"].contains("profiles"))
    for (const json& p : r["validation"]["profiles"])
      if (std::abs(p.value("t", 0.0) - 0.3) < 1e-9) return p["protocol"].value("l1", NAN);
  return NAN;
}

}  // namespace

std::string impact_load_section(bool quick, VariantRuns& runs) {
  const std::vector<double> three = quick ? std::vector<double>{0.02} : std::vector<double>{0.02, 0.01, 0.005};
  const std::vector<double> two = quick ? std::vector<double>{0.02} : std::vector<double>{0.02, 0.01};
  // The first plan is today's default as main read it (the sensors 2h inside): the closed forms' bar.
  const int members = quick ? 2 : 5, finest = quick ? 2 : 3;
  const std::vector<VariantPlan> plans = {
      {{"dynamic walls, central + Fourtakas diffusion (former preset), sensors 2h inside", "dynamic", "artificial"}, three, members, finest, "inside"},
      {{"dynamic walls, central + Fourtakas diffusion (former preset), sensors on the face", "dynamic", "artificial"}, two, members, finest},
      {{"Adami slip walls, Riemann, shifting (the preset)", "adami-slip", "artificial", "fickian", 0.1, 0.16, "riemann", "none"}, three, members, finest},
      {{"Adami slip walls, central + Fourtakas diffusion", "adami-slip", "artificial"}, two, members, finest},
      {{"dynamic walls, Riemann, shifting", "dynamic", "artificial", "fickian", 0.1, 0.16, "riemann", "none"}, two, members, finest},
      {{"mDBC slip walls, central + Fourtakas diffusion", "mdbc-slip", "artificial"}, two, members, finest},
      {{"Adami slip walls, Riemann, no shifting", "adami-slip", "artificial", "none", 0.1, 0.16, "riemann", "none"}, two, members, finest},
      {{"Adami slip walls, Riemann, shifting, h = 1.7 dx", "adami-slip", "artificial", "fickian", 0.1, 0.16, "riemann", "none"}, two, members, finest, "face", 1.7}};
  const auto reference = decourcy_wall_load();
  std::ostringstream md, order_md, score_md, stops;
  md << "### Impact loads near the floor: against the converged 2D solution\n\n"
     << "The load on the impact wall at the four heights of De Courcy et al. (2024, CMAME 420:116700; H/400, 8.4 mm sensors on the "
        "face), with sensors of the same face on the wall face (or 2h into the water where a row says so), sampled every 1.25 ms, "
        "to t = 1.25 s (T = 5.06). T = t sqrt(g/H), "
        "P = p/(rho g H). Measures: mean over T in [3, 5]; first peak, the largest P within 0.3 in T of the first P > 0.3, and its T; "
        "the lowest P after that rise; RMS of P minus the reference over T in [2.4, 5]; noise, RMS of the series minus its 10 ms "
        "running mean. Each row is an ensemble: " << members << " runs with dx moved by k 1e-7 of itself (k = 0, 1, ...; " << finest
     << " at the finest dx), given as the mean (lowest to highest). Wall time is one run's, on this machine's 2 cores.\n\n"
     << "| reference (H/400) |";
  for (std::size_t k = 0; k < kSensors; ++k) {
    const ImpactLoadFit r = compare_impact_load(k, {});
    md << " " << reference[k].y * 1000 << " mm: mean " << fmt(r.mean_ref, "%.3f") << ", first peak " << fmt(r.peak_ref, "%.2f") << " at T "
       << fmt(r.peak_T_ref, "%.3f") << " |";
  }
  md << "\n|---|---|---|---|---|\n\n";
  score_md << "#### Goals on the ensembles' means\n\n"
              "Mean within 5 % of the reference at all four heights; first peak within 25 % and its T within 0.05 at 6, 30 and 60 mm; "
              "no member's sample below -0.1 after the rise; RMS at most 0.15 and noise under 0.1 at every height (the worst shown); "
              "Martin & Moyce at a/40 RMS dZ at most 0.03 without its off-trend point; no particle lost; the closed forms (protocol "
              "L1 at t = 0.3 s, dx 0.01 m) no worse than the former preset's (1 % allowed). Each variant's schemes run on every case; "
              "means and peaks as fractions off the reference (0.05 = 5 % over), peak T as T minus the reference's. A figure in bold "
              "meets its goal.\n\n";
  std::optional<OtherCases> bar;
  std::vector<std::string> goal_names;
  std::ostringstream score_rows;
  for (const VariantPlan& plan : plans) {
    const Variant& v = plan.variant;
    std::vector<Ensemble> ensembles;
    md << "#### " << v.label << "\n\n| dx [m] | measure |";
    for (const WallLoadReference& c : reference) md << " " << c.y * 1000 << " mm |";
    md << " wall [s] |\n|---|---|---|---|---|---|---|\n";
    for (std::size_t s = 0; s < plan.spacings.size(); ++s) {
      const double dx = plan.spacings[s];
      Ensemble e{dx, {}};
      const int n = s + 1 == plan.spacings.size() && plan.spacings.size() == 3 ? plan.finest_members : plan.members;
      for (double member_dx : orchestration::ensemble_spacings(dx, n)) {
        const json& r = runs.run("buchner", v, {{"resolution.dx", member_dx}, {"resolution.h_over_dx", plan.h_over_dx}, {"time.end", 1.25},
                                                {"outputs.wall_pressure", reference_sensors(plan.placement)}});
        e.runs.push_back(measure(r));
        if (!e.runs.back().completed) stops << "- " << v.label << ", dx " << member_dx << " m: " << e.runs.back().stop << "\n";
      }
      for (const Measure& m : kMeasures) {
        md << "| " << dx << " | " << m.name << " |";
        for (std::size_t k = 0; k < kSensors; ++k) md << " " << spread_text(e.at(k, m), m.format) << " |";
        md << (&m == &kMeasures[0] ? " " + spread_text(e.wall_seconds(), "%.1f") : std::string()) << " |\n";
      }
      md << "| " << dx << " | noise |";
      for (std::size_t k = 0; k < kSensors; ++k) md << " " << spread_text(e.noise(k), "%.3f") << " |";
      md << " |\n";
      ensembles.push_back(std::move(e));
    }
    md << "\n";
    if (ensembles.size() == 3) {  // the three spacings: observed order and Richardson estimate of each mean
      order_md << "| " << v.label << " | measure |";
      for (const WallLoadReference& c : reference) order_md << " " << c.y * 1000 << " mm |";
      order_md << "\n|---|---|---|---|---|---|\n";
      for (const Measure& m : {kMeasures[0], kMeasures[1], kMeasures[4]}) {
        order_md << "| | " << m.name << " |";
        for (std::size_t k = 0; k < kSensors; ++k) {
          const json rich = orchestration::richardson(ensembles[0].at(k, m).mean, ensembles[1].at(k, m).mean, ensembles[2].at(k, m).mean, 2.0);
          order_md << " " << (rich.contains("extrapolated") ? "order " + fmt(rich.value("order", NAN), "%.2f") + ", limit " + fmt(rich["extrapolated"], m.format)
                                                           : "no estimate (" + std::string(rich.value("reason", "").find("sign") != std::string::npos ? "not monotone" : "order out of [0.5, 6]") + ")")
                   << " |";
        }
        order_md << "\n";
      }
      order_md << "\n";
    }
    // The other cases once with the variant's schemes, for the goals beyond the wall.
    const json& mm = runs.run("martin-moyce", v, {{"resolution.dx", 0.05715 / (quick ? 20 : 40)}, {"resolution.h_over_dx", plan.h_over_dx}});
    const OtherCases other{mm["validation"].contains("clock_fit") ? mm["validation"]["clock_fit"].value("rms_dZ_without_off_trend_point", NAN) : NAN,
                           protocol_l1_at_03(runs.run("ritter", v, {{"resolution.dx", quick ? 0.02 : 0.01}, {"resolution.h_over_dx", plan.h_over_dx}})),
                           protocol_l1_at_03(runs.run("stoker", v, {{"resolution.dx", quick ? 0.02 : 0.01}, {"resolution.h_over_dx", plan.h_over_dx}}))};
    if (!bar) bar = other;
    for (const Ensemble& e : ensembles) {
      if (!quick && e.dx > 0.015) continue;  // the goals are the default's at dx 0.01 and 0.005
      const std::vector<Goal> g = goals_of(e, other, *bar);
      if (goal_names.empty())
        for (const Goal& goal : g) goal_names.push_back(goal.name);
      int met = 0;
      score_rows << "| " << v.label << " | " << e.dx << " |";
      for (const Goal& goal : g) {
        met += goal.met;
        const std::string shown = fmt(goal.value, "%.3f");
        score_rows << " " << (goal.met ? "**" + shown + "**" : shown) << " |";
      }
      score_rows << " " << met << " of " << g.size() << " |\n";
    }
  }
  score_md << "| variant | dx [m] |";
  for (const std::string& n : goal_names) score_md << " " << n << " |";
  score_md << " met |\n|---|---|";
  for (std::size_t k = 0; k <= goal_names.size(); ++k) score_md << "---|";
  score_md << "\n" << score_rows.str() << "\n";
  md << "#### Convergence: observed order and Richardson limit of the ensembles' means (dx 0.02, 0.01, 0.005 m)\n\n" << order_md.str()
     << score_md.str();
  return md.str() + "\n" + (stops.str().empty() ? "" : "Runs that did not complete:\n\n" + stops.str() + "\n");
}

}  // namespace dambreak::orchestration

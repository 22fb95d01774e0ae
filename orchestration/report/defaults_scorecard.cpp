// The scorecard of issue 8's goals: which boundary, viscosity and shifting a default should be,
// weighed on every measure at once (Buchner P1, the Martin & Moyce front, the closed forms,
// particles lost), on the runs the report's tables made (and the closed forms, run here).
#include <cmath>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

#include "orchestration/report/report_sections.hpp"

namespace dambreak::orchestration {

using nlohmann::json;

namespace {

const json kNone = json::object();  // what a run lacks: every figure read off it is NaN

// The object at a path of keys, or kNone where the run has none (a run that stopped early).
const json& at(const json& j, std::initializer_list<const char*> path) {
  const json* v = &j;
  for (const char* k : path) {
    const auto it = v->is_object() ? v->find(k) : v->end();
    v = v->is_object() && it != v->end() ? &*it : &kNone;
  }
  return *v;
}

double number(const json& j, const char* key) {
  const json& v = at(j, {key});
  return v.is_number() ? v.get<double>() : NAN;
}

const json& first_sensor(const json& r) {
  const json& sensors = at(r, {"wall_pressure", "sensors"});
  return sensors.is_array() && !sensors.empty() ? sensors[0] : kNone;
}

// The protocol L1 of the depth profile at t = 0.3 s (DualSPHysics' protocol, the figures);
// NaN when the run has none (it stopped before 0.3 s).
double protocol_l1_at_03(const json& r) {
  const json& profiles = at(r, {"validation", "profiles"});
  if (profiles.is_array())
    for (const json& p : profiles)
      if (std::abs(number(p, "t") - 0.3) < 1e-9) return number(at(p, {"protocol"}), "l1");
  return NAN;
}

bool finished(const json& r) { return r.is_object() && r.value("status", "") == "completed"; }
// A run that did not complete scores nothing: its figures cover only the time it ran.
const json& completed(const json& r) { return finished(r) ? r : kNone; }

}  // namespace

int VariantScore::met() const {
  int n = 0;
  for (const ScoredGoal& g : goals) n += g.met;
  return n;
}

VariantScore score_variant(const json& buchner, const json& martin_moyce, const json& stoker_run, const json& ritter_run,
                           const VariantScore* baseline) {
  const json &bu = completed(buchner), &mm = completed(martin_moyce), &st = completed(stoker_run), &ri = completed(ritter_run);
  const json& f = at(bu, {"validation", "pressure_fit"});
  // The data's own figures, as the run's fit read them off the data (engine/reference/buchner.cpp).
  const double peak = number(f, "peak_P_exp"), impact = number(f, "impact_T_exp"), mean = number(f, "mean_P_T3_5_exp");
  const double p = number(f, "peak_P_sim"), t = number(f, "impact_T_sim"), m = number(f, "mean_P_T3_5_sim");
  const double low = number(f, "lowest_P_after_impact_sim"), noise = number(first_sensor(bu), "noise_rms_over_rho_g_H");
  const double rms = number(at(mm, {"validation", "clock_fit"}), "rms_dZ");
  const double stoker = protocol_l1_at_03(st), ritter = protocol_l1_at_03(ri);
  // Today's closed-form errors are the bar (1 % allowed); the default's own are its bar.
  const double stoker_bar = baseline ? baseline->goals[6].value : stoker, ritter_bar = baseline ? baseline->goals[7].value : ritter;
  double lost = 0;  // counted in every run; a run that stopped early cannot vouch for the rest of its time
  bool all_completed = true;
  for (const json* r : {&buchner, &martin_moyce, &stoker_run, &ritter_run}) {
    const double n = number(at(*r, {"stats"}), "particles_lost");
    lost += std::isnan(n) ? 0 : n;
    all_completed = all_completed && finished(*r);
  }
  // NaN (a run without the figure) compares false: the goal is not met.
  return {{{"P1 first peak", p, std::abs(p / peak - 1) <= 0.15},
           {"P1 impact T", t, std::abs(t - impact) <= 0.05, "%.2f"},
           {"P1 mean T 3-5", m, std::abs(m / mean - 1) <= 0.10},
           {"P1 lowest after impact", low, low >= -0.1},
           {"P1 noise", noise, noise < 0.1},
           {"Martin & Moyce RMS dZ", rms, rms <= 0.04},
           {"Stoker L1", stoker, stoker <= stoker_bar * 1.01},
           {"Ritter L1", ritter, ritter <= ritter_bar * 1.01},
           {"particles lost", lost, lost == 0 && all_completed, "%.0f"}}};
}

std::string defaults_section(bool quick, VariantRuns& runs) {
  // The variants run both on Buchner and on Martin & Moyce; the first is today's default.
  const std::vector<Variant> variants = {{"dynamic walls, artificial viscosity (default)", "dynamic", "artificial"},
                                         {"mDBC slip walls, artificial viscosity", "mdbc-slip", "artificial"},
                                         {"dynamic walls, laminar + SPS", "dynamic", "laminar-sps"},
                                         {"dynamic walls, artificial viscosity, shifting", "dynamic", "artificial", "fickian"},
                                         {"dynamic walls, artificial viscosity alpha 0.02, shifting", "dynamic", "artificial", "fickian", 0.02}};
  // A goal counts where it is met at both spacings (one in quick mode): a P1 figure of one run sits
  // in a chaotic impact, and a variant that meets it at one dx only has not earned it by its physics.
  struct Spacing {
    double dx;
    int per;  // Martin & Moyce at a / per
  };
  const std::vector<Spacing> spacings = quick ? std::vector<Spacing>{{0.02, 20}} : std::vector<Spacing>{{0.02, 20}, {0.01, 40}};
  const double a = 0.05715;
  std::ostringstream table;
  std::string best_label;
  int best_met = -1, default_met = 0;
  std::vector<VariantScore> baselines(spacings.size());
  for (std::size_t k = 0; k < variants.size(); ++k) {
    const Variant& v = variants[k];
    std::vector<VariantScore> scores;
    for (std::size_t s = 0; s < spacings.size(); ++s) {
      const double dx = spacings[s].dx;
      scores.push_back(score_variant(runs.run("buchner", v, {{"resolution.dx", dx}, {"time.end", 1.25}}),
                                     runs.run("martin-moyce", v, {{"resolution.dx", a / spacings[s].per}}), runs.run("stoker", v, {{"resolution.dx", dx}}),
                                     runs.run("ritter", v, {{"resolution.dx", dx}}), k == 0 ? nullptr : &baselines[s]));
      if (k == 0) baselines[s] = scores.back();
    }
    const VariantScore& finest = scores.back();
    int met = 0;
    table << "| " << v.label << " |";
    for (std::size_t g = 0; g < finest.goals.size(); ++g) {
      bool everywhere = true;
      for (const VariantScore& sc : scores) everywhere = everywhere && sc.goals[g].met;
      met += everywhere;
      const std::string shown = format_number(json(finest.goals[g].value), finest.goals[g].format);
      table << " " << (everywhere ? "**" + shown + "**" : finest.goals[g].met ? "*" + shown + "*" : shown) << " |";
    }
    table << " " << met << " of " << finest.goals.size() << " |\n";
    if (k == 0) default_met = met;
    if (met > best_met) best_met = met, best_label = v.label;  // a tie keeps the earlier row: the default first
  }
  std::ostringstream md;
  md << "### Choosing the defaults: every goal at once\n\n"
     << "Issue 8's goals on one table, for the variants run both on Buchner and on Martin & Moyce, with the closed forms "
        "(DualSPHysics' protocol L1 at t = 0.3 s), each at dx " << (quick ? "0.02 m (a/20)" : "0.02 and 0.01 m (a/20 and a/40)")
     << ". The figures are the finest spacing's. A figure in bold meets its goal at every spacing, one in italics at the finest only; "
        "only the bold ones count. The goals: P1 first peak within 15 % of the data's 0.687, impact within 0.05 of T = 2.62, mean over T "
        "in [3, 5] within 10 % of 0.548, no sample below -0.1 after the impact, noise under 0.1; Martin & Moyce RMS dZ at most 0.04; "
        "Stoker and Ritter L1 no worse than the default's at the same dx (1 % allowed); no particle lost in any of the runs.\n\n"
     << "| variant | P1 first peak | P1 impact T | P1 mean T 3-5 | P1 lowest after impact | P1 noise | Martin & Moyce RMS dZ | Stoker L1 | "
        "Ritter L1 | particles lost | goals met |\n|---|---|---|---|---|---|---|---|---|---|---|\n"
     << table.str() << "\n"
     << "Most goals met: " << best_label << ", " << best_met << " (the default meets " << default_met << "; a tie keeps the default). "
     << "The P1 goals are the data's at 0.16 m, which the fine 2D solution of the section above reads at 0.6 of, and the Martin & Moyce "
        "goal sits at the floor that the table's point (4.02, 5.00) sets.\n\n";
  return md.str();
}

}  // namespace dambreak::orchestration

#pragma once
// Sections of `dambreak report` that compare scheme variants on the experiments.
#include <string>
#include <vector>

#include "orchestration/report/variant_runs.hpp"

namespace dambreak::orchestration {

// Buchner P1 for each wall and viscosity variant at each dx: impact, first peak, mean over
// T in [3, 5], lowest sample after the impact, RMS error, noise, run time.
std::string wall_pressure_section(bool quick, VariantRuns& runs);
// Martin & Moyce front for each viscosity and floor variant at a/20 and a/40 (RMS dZ after the
// best clock shift).
std::string surge_front_section(bool quick, VariantRuns& runs);

// Buchner's wall load at four heights beside a fine published 2D solution (De Courcy et al. 2024).
std::string wall_load_section(bool quick, VariantRuns& runs);

// The load near the floor at impact: each wall and pressure-term variant on Buchner against the
// converged 2D solution at its four heights, as ensembles at three spacings, with the observed
// order and Richardson limit, and a scorecard of issue 32's goals (impact_load_section.cpp).
std::string impact_load_section(bool quick, VariantRuns& runs);

// One goal of issue 8 on one variant's runs: its figure and whether it meets the goal.
struct ScoredGoal {
  const char* name;
  double value;  // NaN when the run has no such figure (it stopped early)
  bool met;
  const char* format = "%.3f";
};
struct VariantScore {
  std::vector<ScoredGoal> goals;  // P1 peak, impact, mean, lowest, noise; Martin & Moyce; Stoker; Ritter; lost
  int met() const;
};
// The goals on a variant's runs of Buchner, Martin & Moyce, Stoker and Ritter (result JSON).
// The closed forms must be no worse than the baseline's (today's default; null: the default itself).
VariantScore score_variant(const nlohmann::json& buchner, const nlohmann::json& martin_moyce, const nlohmann::json& stoker,
                           const nlohmann::json& ritter, const VariantScore* baseline);

// Issue 8's goals on one table for the variants run on Buchner and Martin & Moyce, with the
// closed forms: which one meets most, beside today's default.
std::string defaults_section(bool quick, VariantRuns& runs);

}  // namespace dambreak::orchestration

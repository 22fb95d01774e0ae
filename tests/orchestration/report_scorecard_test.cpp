// The report's scorecard of issue 8's goals, on result JSON made by hand: each goal's bounds,
// the closed forms judged against the default's, and a run that stopped early.
#include <gtest/gtest.h>

#include <cmath>

#include "orchestration/report/report_sections.hpp"

namespace dambreak::orchestration {
namespace {

using nlohmann::json;

json buchner(double peak, double impact, double mean, double lowest, double noise) {
  return {{"validation", {{"pressure_fit", {{"peak_P_sim", peak}, {"impact_T_sim", impact}, {"mean_P_T3_5_sim", mean}, {"lowest_P_after_impact_sim", lowest},
                                            {"peak_P_exp", 0.687}, {"impact_T_exp", 2.616}, {"mean_P_T3_5_exp", 0.548}}}}},
          {"wall_pressure", {{"sensors", json::array({{{"noise_rms_over_rho_g_H", noise}}})}}},
          {"stats", {{"particles_lost", 0}}}, {"status", "completed"}};
}
json front(double rms) { return {{"validation", {{"clock_fit", {{"rms_dZ", rms}}}}}, {"stats", {{"particles_lost", 0}}}, {"status", "completed"}}; }
json closed_form(double l1_at_03, int lost = 0) {  // a profile at 0.15 s, which must not be read, and the one at 0.3 s
  return {{"validation", {{"profiles", json::array({{{"t", 0.15}, {"protocol", {{"l1", 1.0}}}}, {{"t", 0.3}, {"protocol", {{"l1", l1_at_03}}}}})}}},
          {"stats", {{"particles_lost", lost}}}, {"status", "completed"}};
}
std::vector<bool> met(const VariantScore& s) {
  std::vector<bool> m;
  for (const ScoredGoal& g : s.goals) m.push_back(g.met);
  return m;
}

TEST(ReportScorecard, ARunOnTheDataMeetsEveryGoal) {
  const VariantScore s = score_variant(buchner(0.687, 2.616, 0.548, 0.0, 0.02), front(0.03), closed_form(0.027), closed_form(0.046), nullptr);
  ASSERT_EQ(s.goals.size(), 9u);
  EXPECT_EQ(s.met(), 9);
  EXPECT_DOUBLE_EQ(s.goals[6].value, 0.027);  // Stoker at 0.3 s
  EXPECT_DOUBLE_EQ(s.goals[7].value, 0.046);
  // The data's figures are the run's fit's: a peak judged against the fit's peak_P_exp.
  json other = buchner(1.0, 2.616, 0.548, 0.0, 0.02);
  EXPECT_FALSE(score_variant(other, front(0.03), closed_form(0.027), closed_form(0.046), nullptr).goals[0].met);
  other["validation"]["pressure_fit"]["peak_P_exp"] = 0.95;
  EXPECT_TRUE(score_variant(other, front(0.03), closed_form(0.027), closed_form(0.046), nullptr).goals[0].met);
}

TEST(ReportScorecard, EachGoalHasItsBounds) {
  // Just inside: peak +14 %, impact +0.04, mean -9 %, lowest -0.09, noise 0.099, RMS 0.04.
  EXPECT_EQ(score_variant(buchner(0.687 * 1.14, 2.656, 0.548 * 0.91, -0.09, 0.099), front(0.04), closed_form(0.027), closed_form(0.046), nullptr).met(), 9);
  // Just outside, one at a time.
  const std::vector<bool> all(9, true);
  auto without = [&](int k) {
    std::vector<bool> m = all;
    m[static_cast<std::size_t>(k)] = false;
    return m;
  };
  EXPECT_EQ(met(score_variant(buchner(0.687 * 0.84, 2.616, 0.548, 0, 0.02), front(0.03), closed_form(0.027), closed_form(0.046), nullptr)), without(0));
  EXPECT_EQ(met(score_variant(buchner(0.687, 2.56, 0.548, 0, 0.02), front(0.03), closed_form(0.027), closed_form(0.046), nullptr)), without(1));
  EXPECT_EQ(met(score_variant(buchner(0.687, 2.616, 0.548 * 1.11, 0, 0.02), front(0.03), closed_form(0.027), closed_form(0.046), nullptr)), without(2));
  EXPECT_EQ(met(score_variant(buchner(0.687, 2.616, 0.548, -0.11, 0.02), front(0.03), closed_form(0.027), closed_form(0.046), nullptr)), without(3));
  EXPECT_EQ(met(score_variant(buchner(0.687, 2.616, 0.548, 0, 0.1), front(0.03), closed_form(0.027), closed_form(0.046), nullptr)), without(4));
  EXPECT_EQ(met(score_variant(buchner(0.687, 2.616, 0.548, 0, 0.02), front(0.041), closed_form(0.027), closed_form(0.046), nullptr)), without(5));
  EXPECT_EQ(met(score_variant(buchner(0.687, 2.616, 0.548, 0, 0.02), front(0.03), closed_form(0.027, 1), closed_form(0.046), nullptr)), without(8));
}

TEST(ReportScorecard, ClosedFormsAreJudgedAgainstTheDefault) {
  const VariantScore today = score_variant(buchner(0.3, 3.5, 0.33, 0, 0.02), front(0.06), closed_form(0.0270), closed_form(0.0462), nullptr);
  EXPECT_EQ(met(today), (std::vector<bool>{false, false, false, true, true, false, true, true, true}));
  const VariantScore within = score_variant(buchner(0.3, 3.5, 0.33, 0, 0.02), front(0.06), closed_form(0.0272), closed_form(0.0400), &today);
  EXPECT_TRUE(within.goals[6].met);  // 0.7 % worse: within the 1 % allowed
  EXPECT_TRUE(within.goals[7].met);  // better
  const VariantScore worse = score_variant(buchner(0.3, 3.5, 0.33, 0, 0.02), front(0.06), closed_form(0.0275), closed_form(0.0470), &today);
  EXPECT_FALSE(worse.goals[6].met);
  EXPECT_FALSE(worse.goals[7].met);
}

// A run that stopped between its two profiles keeps the first (t = 0.15 s) and its P1 series so
// far: neither may score, nor may its runs vouch for no particle lost.
TEST(ReportScorecard, ARunThatStoppedEarlyScoresNothingFromWhatItRecorded) {
  json stoker = closed_form(0.010);
  stoker["status"] = "failed";
  stoker["validation"]["profiles"].erase(1);  // only the 0.15 s profile
  const VariantScore today = score_variant(buchner(0.3, 3.5, 0.33, 0, 0.02), front(0.06), closed_form(0.027), closed_form(0.046), nullptr);
  const VariantScore s = score_variant(buchner(0.3, 3.5, 0.33, 0, 0.02), front(0.06), stoker, closed_form(0.046), &today);
  EXPECT_TRUE(std::isnan(s.goals[6].value));
  EXPECT_FALSE(s.goals[6].met);
  EXPECT_FALSE(s.goals[8].met);  // no particle counted lost, but one run did not finish
  json p1 = buchner(0.687, 2.616, 0.548, 0.0, 0.02);
  p1["status"] = "failed";
  const VariantScore b = score_variant(p1, front(0.03), closed_form(0.027), closed_form(0.046), nullptr);
  for (std::size_t k = 0; k < 5; ++k) EXPECT_FALSE(b.goals[k].met) << b.goals[k].name;
  EXPECT_TRUE(b.goals[5].met);  // the other runs still count
}

TEST(ReportScorecard, ARunThatStoppedEarlyMeetsNothingItHasNoFigureFor) {
  const json failed = {{"status", "failed"}, {"stats", {{"particles_lost", 3}}}};
  const VariantScore s = score_variant(failed, failed, failed, failed, nullptr);
  ASSERT_EQ(s.goals.size(), 9u);
  EXPECT_EQ(s.met(), 0);
  for (std::size_t k = 0; k < 8; ++k) EXPECT_TRUE(std::isnan(s.goals[k].value)) << s.goals[k].name;
  EXPECT_DOUBLE_EQ(s.goals[8].value, 12);  // lost in all four runs
}

}  // namespace
}  // namespace dambreak::orchestration

// The study's own arithmetic against closed forms and its request against bad input: Richardson
// extrapolation recovers a known order and limit; a budget picks the finest ladder the cost model
// says fits, and no finer; every malformed request names its field.
#include <gtest/gtest.h>

#include <cmath>

#include "api/json/case_json.hpp"
#include "engine/cost/case_cost.hpp"
#include "api/presets/presets.hpp"
#include "orchestration/scaling_ladder.hpp"
#include "orchestration/study/study_plan.hpp"
#include "orchestration/study/study_report.hpp"

namespace dambreak {
namespace {

using nlohmann::json;
using orchestration::parse_study_spec;

TEST(Study, RichardsonRecoversAKnownOrderAndLimit) {
  auto q = [](double h) { return 2.0 + 3.0 * h * h; };  // converges at order 2 to 2
  const json e = orchestration::richardson(q(0.04), q(0.02), q(0.01), 2.0);
  EXPECT_NEAR(e["order"].get<double>(), 2.0, 1e-9);
  EXPECT_NEAR(e["extrapolated"].get<double>(), 2.0, 1e-12);
  EXPECT_NEAR(e["error_estimate"].get<double>(), 3.0 * 0.01 * 0.01, 1e-12);
  auto first = [](double h) { return 1.0 - 0.5 * h; };  // order 1, at a ratio of 3
  const json f = orchestration::richardson(first(0.09), first(0.03), first(0.01), 3.0);
  EXPECT_NEAR(f["order"].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(f["extrapolated"].get<double>(), 1.0, 1e-12);
  // Oscillating differences, a diverging ladder and an order beyond 6 are refused, with the reason.
  const json osc = orchestration::richardson(1.0, 1.2, 1.1, 2.0);
  EXPECT_FALSE(osc.contains("extrapolated"));
  EXPECT_NE(osc["reason"].get<std::string>().find("change sign"), std::string::npos);
  const json diverging = orchestration::richardson(1.0, 1.1, 1.3, 2.0);
  EXPECT_FALSE(diverging.contains("extrapolated"));
  EXPECT_NE(diverging["reason"].get<std::string>().find("outside [0.5, 6]"), std::string::npos);
  EXPECT_FALSE(orchestration::richardson(1.0, 1.0 - 1e-3, 1.0 - 1e-3 - 1e-9, 2.0).contains("extrapolated"));  // order 20
}

void expect_refused(const json& body, const std::string& pointer) {
  try {
    parse_study_spec(body);
    ADD_FAILURE() << body.dump() << " was accepted";
  } catch (const CaseError& e) {
    EXPECT_EQ(e.field, pointer) << body.dump() << ": " << e.what();
  }
}

TEST(Study, MalformedRequestsNameTheirField) {
  expect_refused(json::array(), "/");
  expect_refused({{"dx", {0.02, 0.01}}}, "/case");
  expect_refused({{"preset", "ritter"}, {"case", json::object()}, {"dx", {0.02, 0.01}}}, "/case");
  expect_refused({{"preset", "ritter"}}, "/dx");
  expect_refused({{"preset", "ritter"}, {"dx", {0.02, 0.01}}, {"budget_seconds", 10}}, "/dx");
  expect_refused({{"preset", "ritter"}, {"dx", {0.02}}}, "/dx");
  expect_refused({{"preset", "ritter"}, {"dx", {0.02, 0.03}}}, "/dx/1");
  expect_refused({{"preset", "ritter"}, {"dx", {0.02, -0.01}}}, "/dx/1");
  expect_refused({{"preset", "ritter"}, {"budget_seconds", 0}}, "/budget_seconds");
  expect_refused({{"preset", "ritter"}, {"budget_seconds", 1e9}}, "/budget_seconds");
  expect_refused({{"preset", "ritter"}, {"budget_seconds", 10}, {"rungs", 9}}, "/rungs");
  expect_refused({{"preset", "ritter"}, {"dx", {0.02, 0.01}}, {"rungs", 3}}, "/rungs");
  expect_refused({{"preset", "ritter"}, {"dx", {0.02, 0.01}}, {"variants", {{"colour", {"red"}}}}}, "/variants/colour");
  expect_refused({{"preset", "ritter"}, {"dx", {0.02, 0.01}}, {"variants", {{"kernel", json::array()}}}}, "/variants/kernel");
  expect_refused({{"preset", "ritter"}, {"dx", {0.02, 0.01}}, {"variants", {{"kernel", {1}}}}}, "/variants/kernel/0");
  expect_refused({{"preset", "ritter"}, {"dx", {0.04, 0.02, 0.01}},
                  {"variants", {{"kernel", {"a", "b", "c"}}, {"integrator", {"a", "b", "c", "d"}}}}}, "/variants");  // 36 runs
  expect_refused({{"preset", "ritter"}, {"dx", {0.02, 0.01}}, {"colour", 1}}, "/colour");
  // Long lists are refused one by one and their product never overflows: five axes of 8192 names
  // once wrapped the count of cases to zero.
  expect_refused({{"preset", "ritter"}, {"dx", {0.02, 0.01}}, {"variants", {{"kernel", std::vector<std::string>(8192, "a")}}}}, "/variants/kernel");
  json many = json::object();
  for (const auto& axis : orchestration::variant_axes()) many[axis.key] = std::vector<std::string>(8, "a");
  expect_refused({{"preset", "ritter"}, {"dx", {0.02, 0.01}}, {"variants", many}}, "/variants");
  expect_refused({{"preset", "nowhere"}, {"dx", {0.02, 0.01}}}, "/preset");
  const auto spec = parse_study_spec({{"preset", "ritter"}, {"set", {{"time.end", 0.2}}}, {"dx", {0.04, 0.02}},
                                      {"variants", {{"integrator", {"beeman", "symplectic"}}, {"kernel", {"wendland-c2"}}}}});
  EXPECT_EQ(spec.base_case["time"]["end"], 0.2);
  ASSERT_EQ(orchestration::variant_combinations(spec).size(), 2u);
  EXPECT_EQ(orchestration::variant_combinations(spec)[1], (json{{"integrator", "symplectic"}, {"kernel", "wendland-c2"}}));
  const json rung = orchestration::rung_case(spec, orchestration::variant_combinations(spec)[1], 0.02);
  EXPECT_EQ(rung["schemes"]["integrator"], "symplectic");
  EXPECT_EQ(rung["resolution"]["dx"], 0.02);
  // The pair precision is an axis too: error against run time for the single-precision lever.
  const auto by_precision = parse_study_spec({{"preset", "ritter"}, {"dx", {0.04, 0.02}}, {"variants", {{"precision", {"double", "single"}}}}});
  ASSERT_EQ(orchestration::variant_combinations(by_precision).size(), 2u);
  // Both rungs: single is also the default, so only the double rung shows the axis applied.
  const json in_double = orchestration::rung_case(by_precision, orchestration::variant_combinations(by_precision)[0], 0.02);
  const json in_single = orchestration::rung_case(by_precision, orchestration::variant_combinations(by_precision)[1], 0.02);
  EXPECT_EQ(api::parse_and_validate_case(in_double).schemes.pair_precision, PairPrecision::Double);
  EXPECT_EQ(api::parse_and_validate_case(in_single).schemes.pair_precision, PairPrecision::Single);
}

// With a fixed throughput the model is exact arithmetic: the ladder the budget picks fits it, and
// one 5 % finer would not; a particle limit stops the ladder first when it binds.
TEST(Study, ABudgetPicksTheFinestLadderThatFits) {
  const orchestration::Throughput fixed{5e6, 10000, 1};
  const auto meter = [&](const json&) { return fixed; };
  const auto spec = parse_study_spec({{"preset", "ritter"}, {"budget_seconds", 10}});
  const auto plan = orchestration::plan_study(spec, meter);
  ASSERT_EQ(plan.rungs.size(), 3u);
  EXPECT_EQ(plan.summary["limited_by"], "budget_seconds");
  double total = 0, finer = 0;
  for (const auto& r : plan.rungs) total += r.predicted_seconds;
  for (const auto& r : plan.rungs) finer += orchestration::predicted_seconds(orchestration::rung_case(spec, {}, r.dx / 1.05), fixed);
  EXPECT_LE(total, 10.0);
  EXPECT_GT(finer, 10.0);
  EXPECT_NEAR(plan.rungs[0].dx, 4 * plan.rungs[2].dx, 1e-12);
  EXPECT_NEAR(plan.rungs[1].dx, 2 * plan.rungs[2].dx, 1e-12);
  for (const auto& r : plan.rungs) EXPECT_FALSE(r.case_json["outputs"].contains("frames"));
  // A particle limit below what the budget allows: the finest rung keeps under it.
  const double finest = estimate_cost(api::parse_and_validate_case(plan.rungs.back().case_json)).particles, cap = 0.6 * finest;
  const auto capped = orchestration::plan_study(spec, meter, {cap});
  EXPECT_EQ(capped.summary["limited_by"], "max_particles");
  EXPECT_LE(estimate_cost(api::parse_and_validate_case(capped.rungs.back().case_json)).particles, cap);
  EXPECT_GT(capped.rungs.back().dx, plan.rungs.back().dx);
  // A budget below the coarsest ladder is refused with what it would need.
  try {
    orchestration::plan_study(parse_study_spec({{"preset", "ritter"}, {"budget_seconds", 1e-6}}), meter);
    ADD_FAILURE() << "a microsecond budget was accepted";
  } catch (const CaseError& e) {
    EXPECT_EQ(e.field, "/budget_seconds");
    EXPECT_NE(std::string(e.what()).find("give at least"), std::string::npos) << e.what();
  }
}

// A rung's errors that could not be measured are null in its stored result: left out of the
// table, its orders and estimates, never a type error.
TEST(Study, UnmeasuredErrorsAreLeftOut) {
  auto result = [](json rms) {
    return json{{"status", "completed"}, {"stats", {{"fluid_particles", 100}, {"wall_particles", 50}, {"steps", 10}, {"wall_seconds", 0.1}}},
                {"validation", {{"reference", "martin-moyce"}, {"clock_fit", {{"rms_dZ", rms}}}}}};
  };
  const std::vector<orchestration::StudyRun> runs = {{json::object(), 0.04, result(0.1)}, {json::object(), 0.02, result(nullptr)},
                                                      {json::object(), 0.01, result(0.05)}, {json::object(), 0.005, json(nullptr)}};
  const json table = orchestration::study_table(runs);
  ASSERT_EQ(table["runs"].size(), 4u);
  EXPECT_TRUE(table["runs"][1]["errors"].empty());
  EXPECT_EQ(table["runs"][3]["status"], "missing");
  EXPECT_EQ(table["orders"][0]["order"].size(), 1u);  // coarse has rms_dZ, the fine one none: no order
  EXPECT_TRUE(table["orders"][0]["order"]["rms_dZ"].is_null());
  EXPECT_NO_THROW(orchestration::study_markdown(table));
  EXPECT_NO_THROW(orchestration::study_svg(table));
}

// The real meter: it runs the case coarsened to about 5,000 particles and reports a throughput
// consistent with what it ran (no bound on the time it took: timings are not unit tests).
TEST(Study, ThroughputIsMeasuredOnTheCaseItself) {
  const auto spec = parse_study_spec({{"preset", "ritter"}, {"dx", {0.04, 0.02}}});
  const auto t = orchestration::measure_throughput(spec.base_case);
  EXPECT_NEAR(t.calibration_particles, 5000, 1500);
  ASSERT_GT(t.calibration_seconds, 0);
  EXPECT_GT(t.particle_steps_per_second, 0);
  EXPECT_NEAR(t.particle_steps_per_second * t.calibration_seconds, t.calibration_particles * 60, 0.02 * t.calibration_particles * 60);  // 60 acoustic steps (61 if rounding adds one)
}

// bench --scaling: every 2D preset, the paper case at 4x, 16x and 64x its particles, and the 3D
// ladder (spheric-test2 at dx 0.04, 0.02, 0.015, 0.01 m), each rung cut to the same particle-steps
// (CaseCost's estimate), outputs off, never run past its own end.
TEST(Scaling, EveryRungCostsTheSameParticleStepsWithItsOutputsOff) {
  const double budget = 5e7;
  const auto ladder = orchestration::scaling_ladder(budget);
  const std::size_t two_d = api::preset_names().size() - 1;  // all but spheric-test2
  ASSERT_EQ(ladder.size(), two_d + 3 + 4);
  const double paper_dx = api::preset("paper-obstacle-solid")["resolution"]["dx"].get<double>();
  for (std::size_t k = 0; k < ladder.size(); ++k) {
    const json& body = ladder[k].case_json;
    EXPECT_FALSE(body.contains("outputs")) << ladder[k].label;
    EXPECT_FALSE(body.contains("validation")) << ladder[k].label;
    const CaseConfig config = api::parse_and_validate_case(body);
    const CaseCost cost = estimate_cost(config);
    const std::string source = k < two_d ? ladder[k].label : k < two_d + 3 ? "paper-obstacle-solid" : "spheric-test2";
    if (k < two_d) {
      EXPECT_NE(ladder[k].label, "spheric-test2") << "the 3D preset runs in its own ladder";
    }
    const double preset_end = api::parse_and_validate_case(api::preset(source)).time.end;
    EXPECT_LE(config.time.end, preset_end) << ladder[k].label;
    if (config.time.end < preset_end) {  // cut: within a step of the budget
      EXPECT_NEAR(cost.particles * cost.min_steps, budget, cost.particles + 0.02 * budget) << ladder[k].label;
    }
  }
  for (int k = 0; k < 3; ++k) {
    const CaseConfig refined = api::parse_and_validate_case(ladder[two_d + k].case_json);
    EXPECT_DOUBLE_EQ(refined.resolution.dx, paper_dx / (2 << k));
  }
  EXPECT_GT(estimate_cost(api::parse_and_validate_case(ladder[two_d + 2].case_json)).particles, 5e5);
  const double three_d_dx[] = {0.04, 0.02, 0.015, 0.01};
  for (int k = 0; k < 4; ++k) {
    const CaseConfig rung = api::parse_and_validate_case(ladder[two_d + 3 + k].case_json);
    EXPECT_EQ(rung.dimension, 3);
    EXPECT_DOUBLE_EQ(rung.resolution.dx, three_d_dx[k]);
  }
  EXPECT_GT(estimate_cost(api::parse_and_validate_case(ladder.back().case_json)).particles, 1e6);  // the 3D rung at dx 0.01 m
}

// bench --scaling --set key=value: the override reaches every rung, refined ones included.
TEST(Scaling, OverridesReachEveryRung) {
  const auto ladder = orchestration::scaling_ladder(5e7, {{"schemes.pair_precision", "double"}});  // not the default
  ASSERT_EQ(ladder.size(), api::preset_names().size() - 1 + 3 + 4);
  for (const auto& rung : ladder)
    EXPECT_EQ(api::parse_and_validate_case(rung.case_json).schemes.pair_precision, PairPrecision::Double) << rung.label;
  EXPECT_THROW(orchestration::scaling_ladder(5e7, {{"schemes.pair_precision", "half"}}), std::exception);
}

}  // namespace
}  // namespace dambreak

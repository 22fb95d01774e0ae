#pragma once
// The rungs a study runs, each with its predicted wall time. A budget picks the finest ladder
// (each spacing half the one before) whose rungs, run one after another, fit it, by a cost model
// calibrated on this machine: the case itself, coarsened and shortened, run for a moment.
#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <vector>

#include "orchestration/study/study_spec.hpp"

namespace dambreak::orchestration {

// Particles x acoustic steps (CFL h / c0) a second: what the cost model divides by.
struct Throughput {
  double particle_steps_per_second = 0;
  double calibration_particles = 0, calibration_seconds = 0;
};
// Runs the case at about 5,000 particles for 60 acoustic steps, outputs off (about 0.05 s here).
// Throws CaseError if even that case is invalid.
Throughput measure_throughput(const nlohmann::json& case_json);
// The model's prediction for a case: its particles x acoustic steps (CaseCost) / throughput.
double predicted_seconds(const nlohmann::json& case_json, const Throughput& throughput);

struct PlannedRung {
  nlohmann::json variant;  // {} or e.g. {"integrator": "symplectic"}
  double dx = 0;
  nlohmann::json case_json;  // validated
  double predicted_seconds = 0;
};
struct StudyPlan {
  std::vector<PlannedRung> rungs;  // per variant, coarse to fine
  nlohmann::json summary;          // budget, per-variant throughput, predicted total
};

using ThroughputMeter = std::function<Throughput(const nlohmann::json& case_json)>;
// What a budget's ladder may not pass besides the budget: a server's particle limit.
struct PlanLimits {
  double max_particles = INFINITY;
};
// Throws CaseError (a pointer into the study request) for a rung case that is invalid, or a
// budget too small for the coarsest ladder (the detail says what it would need).
StudyPlan plan_study(const StudySpec& spec, const ThroughputMeter& measure = measure_throughput, PlanLimits limits = {});

}  // namespace dambreak::orchestration

#include "orchestration/study/study_plan.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "api/json/case_json.hpp"
#include "engine/cost/case_cost.hpp"
#include "engine/sim/simulation.hpp"
#include "engine/text/printf_string.hpp"

namespace dambreak::orchestration {

using nlohmann::json;

namespace {

double particle_steps(const json& case_json) {
  const CaseCost cost = estimate_cost(api::parse_and_validate_case(case_json));
  return cost.particles * cost.min_steps;
}

std::string seconds_text(double s) {
  return printf_string("%.3g", s);
}

// Rounds a spacing up to three significant digits: a ladder a person can read, never finer
// (so never dearer) than the one the budget allows.
double round_up(double dx) {
  const double unit = std::pow(10, std::floor(std::log10(dx)) - 2);
  // printed and read back: 0.0564, not 0.056400000000000006
  return std::strtod(printf_string("%.3g", std::ceil(dx / unit - 1e-9) * unit).c_str(), nullptr);
}

// A calibration runs in the request: never more than this many particles.
constexpr double kMaxCalibrationParticles = 20000;

}  // namespace

Throughput measure_throughput(const json& case_json) {
  json c = case_json;
  c["outputs"] = json::object();
  c.erase("validation");
  const CaseConfig base = api::parse_and_validate_case(c);
  const double particles = estimate_cost(base).particles;
  c["resolution"]["dx"] = base.resolution.dx * std::sqrt(particles / 5000.0);
  CaseConfig cfg;
  try {
    cfg = api::parse_and_validate_case(c);
  } catch (const CaseError&) {  // too coarse for the geometry (a slot, a thin layer): calibrate at the case's own spacing
    if (particles > kMaxCalibrationParticles)
      throw CaseError("/resolution/dx", "cannot calibrate the cost model: coarsened to about 5,000 particles the case is not valid, and at its own spacing it has " +
                                            seconds_text(particles) + " particles (at most " + seconds_text(kMaxCalibrationParticles) + " for a calibration)");
    c["resolution"]["dx"] = base.resolution.dx;
    cfg = api::parse_and_validate_case(c);
  }
  cfg.time.end = 60 * acoustic_time_step(cfg);
  const CaseCost cost = estimate_cost(cfg);
  Simulation sim(cfg);
  const auto start = std::chrono::steady_clock::now();
  sim.run();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {cost.particles * cost.min_steps / std::max(wall, 1e-6), cost.particles, wall};
}

double predicted_seconds(const json& case_json, const Throughput& t) { return particle_steps(case_json) / t.particle_steps_per_second; }

namespace {

// A rung's case, parsed and costed once.
struct RungCase {
  json case_json;
  CaseConfig config;
  CaseCost cost;
};

RungCase typed_rung(const StudySpec& spec, const json& variant, double dx) {
  json c = rung_case(spec, variant, dx);
  CaseConfig config = api::parse_and_validate_case(c);
  const CaseCost cost = estimate_cost(config);
  return {std::move(c), std::move(config), cost};
}

double seconds_at(const CaseCost& cost, const Throughput& t) { return cost.particles * cost.min_steps / t.particle_steps_per_second; }

// Each variant's throughput on this machine, measured on its case at `dx`; `speeds` says what was measured.
std::vector<Throughput> calibrate(const StudySpec& spec, const std::vector<json>& variants, double dx, const ThroughputMeter& measure, json& speeds) {
  std::vector<Throughput> speed;
  for (const json& v : variants) {
    try {
      speed.push_back(measure(rung_case(spec, v, dx)));
    } catch (const CaseError& e) {
      throw CaseError(v.empty() ? e.field : "/variants", (v.empty() ? "" : "variant " + v.dump() + ": ") + e.what());
    }
    speeds.push_back({{"variant", v}, {"particle_steps_per_second", speed.back().particle_steps_per_second},
                      {"calibration_particles", speed.back().calibration_particles}, {"calibration_seconds", speed.back().calibration_seconds}});
  }
  return speed;
}

// The ladder of `spec.rungs` spacings halving down to `fine`, without binary noise in the spacings shown.
std::vector<double> ladder_of(int rungs, double fine) {
  std::vector<double> l;
  for (int k = rungs - 1; k >= 0; --k) l.push_back(std::strtod(printf_string("%.12g", fine * std::pow(2.0, k)).c_str(), nullptr));
  return l;
}

// The finest ladder whose rungs, every variant's one after another, fit the budget; `summary`
// says which bound stopped the refinement: the budget, the particle limit, or the case itself.
std::vector<double> budget_ladder(const StudySpec& spec, const std::vector<json>& variants, const std::vector<Throughput>& speed,
                                  const CaseConfig& base, PlanLimits limits, json& summary) {
  const int n = spec.rungs;
  // Sequential wall time of every variant's ladder; infinite where a rung is invalid.
  auto total = [&](double fine) -> double {
    double sum = 0;
    for (std::size_t v = 0; v < variants.size(); ++v)
      for (double dx : ladder_of(n, fine)) {
        try {
          const RungCase rung = typed_rung(spec, variants[v], dx);
          if (rung.cost.particles > limits.max_particles) return INFINITY;
          sum += seconds_at(rung.cost, speed[v]);
        } catch (const CaseError&) {
          return INFINITY;
        }
      }
    return sum;
  };
  // The coarsest ladder worth running: at least 6 particles across the shallowest water.
  double shallowest = INFINITY;
  for (const auto& w : base.water) shallowest = std::min(shallowest, w.depth);
  const double coarsest_fine = shallowest / 6 / std::pow(2.0, n - 1);
  const double cheapest = total(coarsest_fine);
  if (!(cheapest <= *spec.budget_seconds))
    throw CaseError("/budget_seconds", std::isfinite(cheapest)
                                           ? "the coarsest ladder (finest dx " + seconds_text(coarsest_fine) + " m) would take about " +
                                                 seconds_text(cheapest) + " s here; give at least that"
                                           : "no ladder of " + std::to_string(n) + " rungs is valid for this case with at least 6 particles across its shallowest water at the coarsest" +
                                                 (std::isfinite(limits.max_particles) ? " and at most " + seconds_text(limits.max_particles) + " particles at the finest" : ""));
  double lo = std::log(coarsest_fine) - std::log(1000.0), hi = std::log(coarsest_fine);  // total(exp(hi)) fits
  for (int it = 0; it < 50; ++it) {
    const double mid = 0.5 * (lo + hi);
    (total(std::exp(mid)) <= *spec.budget_seconds ? hi : lo) = mid;
  }
  double fine = round_up(std::exp(hi));
  if (total(fine) > *spec.budget_seconds) fine = std::exp(hi);  // rounding crossed the budget: keep the exact value
  const double finer = fine / 1.05;
  double finest_particles = 0;
  bool finer_invalid = false;
  for (const json& v : variants) {
    try {
      finest_particles = std::max(finest_particles, typed_rung(spec, v, finer).cost.particles);
    } catch (const CaseError&) {  // a finer ladder is not a valid case: that, not the budget, stopped it
      finer_invalid = true;
    }
  }
  summary["limited_by"] = finer_invalid ? "case" : finest_particles > limits.max_particles ? "max_particles" : "budget_seconds";
  return ladder_of(n, fine);
}

}  // namespace

StudyPlan plan_study(const StudySpec& spec, const ThroughputMeter& measure, PlanLimits limits) {
  StudyPlan plan;
  CaseConfig base;
  try {
    base = api::parse_and_validate_case(spec.base_case);
  } catch (const CaseError& e) {
    throw CaseError(e.field, std::string("the study's case is not valid: ") + e.what());
  }
  const std::vector<json> variants = variant_combinations(spec);
  json speeds = json::array();
  const std::vector<Throughput> speed = calibrate(spec, variants, spec.dx.empty() ? base.resolution.dx : spec.dx.back(), measure, speeds);
  const std::vector<double> ladder = spec.budget_seconds ? budget_ladder(spec, variants, speed, base, limits, plan.summary) : spec.dx;
  double predicted_total = 0;
  for (std::size_t v = 0; v < variants.size(); ++v)
    for (std::size_t k = 0; k < ladder.size(); ++k) {
      RungCase rung;
      try {
        rung = typed_rung(spec, variants[v], ladder[k]);
      } catch (const CaseError& e) {
        throw CaseError(spec.budget_seconds ? "/budget_seconds" : "/dx/" + std::to_string(k),
                        "the rung at dx " + seconds_text(ladder[k]) + " m" + (variants[v].empty() ? "" : " of variant " + variants[v].dump()) +
                            " is not a valid case: " + e.field + ": " + e.what());
      }
      PlannedRung r{variants[v], ladder[k], std::move(rung.case_json), seconds_at(rung.cost, speed[v])};
      predicted_total += r.predicted_seconds;
      plan.rungs.push_back(std::move(r));
    }
  plan.summary["throughput"] = speeds, plan.summary["predicted_seconds"] = predicted_total, plan.summary["ladder"] = ladder;
  plan.summary["model"] = "predicted wall time = particles x acoustic steps (CFL h / c0) / the throughput measured on this machine, rungs one after another";
  if (spec.budget_seconds) plan.summary["budget_seconds"] = *spec.budget_seconds;
  return plan;
}

}  // namespace dambreak::orchestration

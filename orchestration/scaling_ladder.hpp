#pragma once
// The throughput ladder of `dambreak bench --scaling` (issue 9): every preset at its own spacing,
// and the paper case refined to 4, 16 and 64 times its particles, each with its outputs off and
// its simulated time cut so that every rung costs about the same number of particle-steps. The
// cost per particle-step should then be flat from ten thousand to half a million particles.
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace dambreak::orchestration {

struct ScalingRung {
  std::string label;         // "stoker" or "paper-obstacle-solid dx/4"
  nlohmann::json case_json;  // validated, outputs and validation off
};

// particle_steps: what each rung should cost (particles x acoustic steps CFL h / c0); the
// simulated time of each rung is cut to that, never lengthened past the preset's own end.
// overrides (dotted key, value), e.g. {"schemes.pair_precision", "single"}: set on every rung
// before it is refined and cut.
std::vector<ScalingRung> scaling_ladder(double particle_steps, const std::vector<std::pair<std::string, std::string>>& overrides = {});

// The engine's speed levers as built and run: SIMD width, cell columns, thread count...
nlohmann::json engine_levers();

}  // namespace dambreak::orchestration

#pragma once
// The throughput ladder of `dambreak bench --scaling` (issue 9): every preset at its own spacing,
// and the paper case refined to 4, 16 and 64 times its particles, each with its outputs off and
// its simulated time cut so that every rung costs about the same number of particle-steps. The
// cost per particle-step should then be flat from ten thousand to half a million particles.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace dambreak::orchestration {

struct ScalingRung {
  std::string label;         // "stoker" or "paper-obstacle-solid dx/4"
  nlohmann::json case_json;  // validated, outputs and validation off
};

// particle_steps: what each rung should cost (particles x acoustic steps CFL h / c0); the
// simulated time of each rung is cut to that, never lengthened past the preset's own end.
std::vector<ScalingRung> scaling_ladder(double particle_steps);

// The engine's speed levers as built and run: SIMD width, cell columns, thread count...
nlohmann::json engine_levers();

}  // namespace dambreak::orchestration

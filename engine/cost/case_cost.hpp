#pragma once
// What a case will cost, known before it runs, so a service can refuse it up front.
#include "engine/scene/case_config.hpp"

namespace dambreak {

struct CaseCost {
  double particles = 0;   // fluid + wall particles the scene will generate (estimate within a few %)
  double min_steps = 0;   // the acoustic limit dt <= CFL h / c0 gives at least this many steps
  double frames = 0;      // frames the outputs ask for
  double stored_bytes = 0;  // size of the result JSON it will produce, about 20 bytes a number
  // Memory the job may hold at its peak: its particles and their neighbour structures, and its
  // results (recorded, as a JSON snapshot, and as text while stored). An upper bound, from
  // peak RSS measured on the paper case (see case_cost.cpp).
  double memory_bytes = 0;
  double particle_memory_bytes = 0;  // the particles' part of it
};

CaseCost estimate_cost(const CaseConfig& config);

}  // namespace dambreak

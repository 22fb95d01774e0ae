#include "orchestration/scaling_ladder.hpp"

#include <algorithm>
#include <string>

#include "api/json/case_json.hpp"
#include "api/presets/presets.hpp"
#include "engine/neighbours/cell_grid.hpp"
#include "engine/neighbours/lane_chunks.hpp"
#include "engine/parallel/threads.hpp"
#include "engine/parallel/vector_dispatch.hpp"
#include "engine/physics/twin_pair_terms.hpp"
#include "engine/cost/case_cost.hpp"

namespace dambreak::orchestration {

namespace {
constexpr const char* kPaperCase = "paper-obstacle-solid";
constexpr const char* kThreeDCase = "spheric-test2";

ScalingRung rung(std::string label, nlohmann::json body, double particle_steps) {
  body.erase("outputs");
  body.erase("validation");
  const CaseConfig config = api::parse_and_validate_case(body);
  const CaseCost cost = estimate_cost(config);
  // min_steps is the acoustic step count of the whole run: scale the end time to the budget.
  const double steps = std::max(10.0, particle_steps / cost.particles);
  body["time"]["end"] = std::min(config.time.end, config.time.end * steps / cost.min_steps);
  api::parse_and_validate_case(body);
  return {std::move(label), std::move(body)};
}
}  // namespace

std::vector<ScalingRung> scaling_ladder(double particle_steps, const std::vector<std::pair<std::string, std::string>>& overrides) {
  auto preset = [&](const std::string& name) {
    nlohmann::json body = api::preset(name);
    for (const auto& [key, value] : overrides) api::apply_override(body, key, value);
    return body;
  };
  std::vector<ScalingRung> ladder;
  for (const std::string& name : api::preset_names())
    if (name != kThreeDCase) ladder.push_back(rung(name, preset(name), particle_steps));  // (3D: its own ladder below)
  const nlohmann::json paper = preset(kPaperCase);
  const double dx = paper["resolution"]["dx"].get<double>();
  for (const int refine : {2, 4, 8}) {  // 4x, 16x and 64x the particles
    nlohmann::json body = paper;
    body["resolution"]["dx"] = dx / refine;
    ladder.push_back(rung(std::string(kPaperCase) + " dx/" + std::to_string(refine), std::move(body), particle_steps));
  }
  // 3D: SPHERIC test 2 from about 40 thousand to a million particles.
  for (const char* dx : {"0.04", "0.02", "0.015", "0.01"}) {
    nlohmann::json body = preset(kThreeDCase);
    body["resolution"]["dx"] = std::stod(dx);
    ladder.push_back(rung(std::string(kThreeDCase) + " dx " + dx, std::move(body), particle_steps));
  }
  return ladder;
}

nlohmann::json engine_levers() {
  return {{"threads", max_threads()},
          {"parallel_regions", "own thread team (spins " + std::to_string(ThreadTeam::kSpin.count()) + " us, then sleeps)"},
          {"vector_isa", vector_isa()},
          {"simd_chunk_lanes", kLanes},
          // twin_pair_terms.hpp
          {"fluid_pairs_per_register", twin_lanes_available() ? "two particles i (AVX-512; single precision, Wendland C2)" : "one particle i"},
          {"cell_columns_per_support", CellGrid::kColumnsPerRadius},
          {"chunks_out_of_reach_skipped", true},  // for_each_lane_within (engine/neighbours/lane_chunks.hpp)
          {"wall_cells_marked_reachable", true},  // CellList::Density::Sparse (engine/neighbours/cell_list.hpp)
          {"cell_rows_indexed", "occupied"},      // from the lowest particle's row to the highest's
          {"pair_blocks", "own share first"},     // then the others' leftovers (engine/parallel/block_claims.hpp)
          {"parallel_passes_from_particles", kParallelMin}};
}

}  // namespace dambreak::orchestration

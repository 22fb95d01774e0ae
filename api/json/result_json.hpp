#pragma once
// RunResult -> JSON. Each part appears only if the case asked for it.
#include <nlohmann/json.hpp>

#include "engine/observe/run_result.hpp"

namespace dambreak::api {

nlohmann::json stats_json(const RunStats& stats);
nlohmann::json front_json(const FrontSeries& front);
nlohmann::json gauges_json(const GaugeSeries& gauges);
nlohmann::json probes_json(const ProbeSeries& probes);
nlohmann::json energy_json(const EnergySeries& energy);
nlohmann::json height_json(const HeightSeries& heights);
nlohmann::json wall_pressure_json(const WallPressureSeries& series);
nlohmann::json face_pressure_json(const FacePressureSeries& series);
nlohmann::json cavities_json(const CavitySeries& series);
nlohmann::json frame_json(const Frame& frame, const std::vector<std::string>& fields = {});
// Errors against the reference beside what the run cost (wall time, particles, steps, the dx it ran at).
nlohmann::json validation_json(const ValidationResult& v, const RunStats& stats);
nlohmann::json result_json(const RunResult& result);

}  // namespace dambreak::api

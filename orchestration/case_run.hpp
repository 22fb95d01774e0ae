#pragma once
// One case JSON run to its end: the one way orchestration (comparisons, reports, variant runs)
// turns a case into a result, so that each reads the same result JSON the service serves.
#include <functional>
#include <nlohmann/json.hpp>

#include "engine/sim/simulation.hpp"

namespace dambreak::orchestration {

using ProgressSink = std::function<void(const Progress&)>;

// The result JSON with the case in it (as the run read it); a case that does not validate throws
// CaseError naming the field.
nlohmann::json run_case_json(const nlohmann::json& body, const ProgressSink& on_progress = nullptr);

}  // namespace dambreak::orchestration

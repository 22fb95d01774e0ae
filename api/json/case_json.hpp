#pragma once
// The case schema: JSON <-> CaseConfig. Parsing is strict: unknown fields, wrong types and
// impossible values throw dambreak::CaseError with the JSON pointer of the field at fault.
#include <nlohmann/json.hpp>

#include "engine/scene/case_config.hpp"

namespace dambreak::api {

CaseConfig parse_case(const nlohmann::json& body);
// Parses, then checks the case as the engine would (validate_case), so a bad case is refused
// before anything is queued.
CaseConfig parse_and_validate_case(const nlohmann::json& body);
nlohmann::json case_to_json(const CaseConfig& config);

}  // namespace dambreak::api

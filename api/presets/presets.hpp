#pragma once
// Built-in cases, as case JSON (the same a user would POST or pass to `dambreak run`).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace dambreak::api {

std::vector<std::string> preset_names();
// The preset's case JSON; throws CaseError("/preset", ...) if there is no such preset.
nlohmann::json preset(const std::string& name);
// The case a request body describes: the body itself, or {"preset": NAME, "set": {"dotted.key":
// value}} resolved. Throws CaseError naming the field at fault.
nlohmann::json case_from_body(const nlohmann::json& body);
// Sets "a.b.c" in the body; throws CaseError naming the path if it cannot be set.
void set_by_dotted_path(nlohmann::json& body, const std::string& dotted_key, nlohmann::json value);
// Applies "a.b.c" = value from a command line (value parsed as JSON, else taken as a string).
void apply_override(nlohmann::json& body, const std::string& dotted_key, const std::string& value);

}  // namespace dambreak::api

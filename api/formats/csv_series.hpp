#pragma once
// A result's time series as CSV, for pandas and spreadsheets: one header row naming each column
// with its unit, one row per sample, the same numbers as the JSON (shortest round-trip form),
// an empty cell where the JSON has null (a dry probe). Parts: front, gauges, pressure, energy,
// splash, runup, wall_pressure, cavities, validation (closed forms in long form: t, x, depths).
#include <nlohmann/json.hpp>
#include <string>

namespace dambreak::api {

// `part` is the route name; `series` that part of the result JSON. Throws std::invalid_argument
// for a part that is not a time series.
std::string series_csv(const std::string& part, const nlohmann::json& series);

bool has_csv(const std::string& part);

}  // namespace dambreak::api

#pragma once
// A job's changes of state as log events (logger.hpp): its id and status as fields, with what else
// the change knows (the case, the attempt, the run's steps and seconds, the reason).
#include <spdlog/fmt/fmt.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "server/service/job.hpp"
#include "server/service/logger.hpp"

namespace dambreak::service {

// extra: an object whose members join the event's fields.
void log_job(const Logger& log, spdlog::level::level_enum level, const std::string& job, std::string_view status, std::string_view text,
             const nlohmann::json& extra = nlohmann::json::object());

// The fields of a run's end: steps, simulated time, the run's wall seconds and the reason, if any.
nlohmann::json run_fields(const JobRecord& r, std::chrono::steady_clock::duration wall);

}  // namespace dambreak::service

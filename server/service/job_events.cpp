#include "server/service/job_events.hpp"

namespace dambreak::service {

void log_job(const Logger& log, spdlog::level::level_enum level, const std::string& job, std::string_view status, std::string_view text,
             const nlohmann::json& extra) {
  LogEvent event("job");
  event.with("job", job).with("status", std::string(status));
  for (const auto& [key, value] : extra.items()) event.with(key, value);
  event.write(log, level, text);
}

nlohmann::json run_fields(const JobRecord& r, std::chrono::steady_clock::duration wall) {
  nlohmann::json f{{"steps", r.steps}, {"simulated_time", r.simulated_time}, {"seconds", std::chrono::duration<double>(wall).count()}};
  if (!r.message.empty()) f["message"] = r.message;
  return f;
}

}  // namespace dambreak::service

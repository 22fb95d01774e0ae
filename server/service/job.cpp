#include "server/service/job.hpp"
#include "engine/text/printf_string.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>

namespace dambreak::service {

namespace {
constexpr std::pair<JobStatus, const char*> kNames[] = {{JobStatus::Accepted, "accepted"},
                                                        {JobStatus::Running, "running"},
                                                        {JobStatus::Successful, "successful"},
                                                        {JobStatus::Failed, "failed"},
                                                        {JobStatus::Dismissed, "dismissed"}};
}

const char* status_name(JobStatus s) {
  for (const auto& [st, name] : kNames)
    if (st == s) return name;
  return "unknown";
}

std::optional<JobStatus> status_from_name(const std::string& name) {
  for (const auto& [st, n] : kNames)
    if (name == n) return st;
  return std::nullopt;
}

bool is_terminal(JobStatus s) { return s == JobStatus::Successful || s == JobStatus::Failed || s == JobStatus::Dismissed; }

std::string utc_now() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[40];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return printf_string("%s.%03dZ", buf, static_cast<int>(ms));
}

std::optional<std::chrono::system_clock::time_point> parse_utc(const std::string& text) {
  std::tm tm{};
  int ms = 0, used = 0;
  if (std::sscanf(text.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d%n", &tm.tm_year, &tm.tm_mon, &tm.tm_mday, &tm.tm_hour, &tm.tm_min, &tm.tm_sec, &used) != 6)
    return std::nullopt;
  std::string rest = text.substr(static_cast<std::size_t>(used));
  if (rest.size() == 5 && rest[0] == '.' && rest[4] == 'Z' && std::sscanf(rest.c_str(), ".%3dZ", &ms) == 1) rest = "Z";
  if (rest != "Z") return std::nullopt;
  tm.tm_year -= 1900, tm.tm_mon -= 1;
  const std::time_t t = timegm(&tm);
  if (t == static_cast<std::time_t>(-1)) return std::nullopt;
  return std::chrono::system_clock::from_time_t(t) + std::chrono::milliseconds(ms);
}

std::string numbered_id(const std::string& prefix, long number) {
  return prefix + printf_string("%06ld", number);
}

std::string job_id(long number) { return numbered_id("job-", number); }

bool is_numbered_id(const std::string& id, const std::string& prefix) {
  return id.size() > prefix.size() && id.size() <= prefix.size() + 20 && id.compare(0, prefix.size(), prefix) == 0 &&
         id.find_first_not_of("0123456789", prefix.size()) == std::string::npos;
}

nlohmann::json record_json(const JobRecord& r) {
  auto text_or_null = [](const std::string& s) { return s.empty() ? nlohmann::json(nullptr) : nlohmann::json(s); };
  return {{"jobID", r.id},
          {"case", r.case_name},
          {"status", status_name(r.status)},
          {"progress", r.progress},
          {"simulated_time", r.simulated_time},
          {"end_time", r.end_time},
          {"steps", r.steps},
          {"created", r.created},
          {"started", text_or_null(r.started)},
          {"finished", text_or_null(r.finished)},
          {"updated", r.updated},
          {"message", r.message},
          {"server", text_or_null(r.server)},
          {"attempts", r.attempts}};
}

JobRecord record_from_json(const nlohmann::json& j) {
  JobRecord r;
  auto str = [&](const char* k) { return j.contains(k) && j[k].is_string() ? j[k].get<std::string>() : std::string(); };
  r.id = j.at("jobID").get<std::string>();
  r.case_name = str("case");
  r.status = status_from_name(j.at("status").get<std::string>()).value_or(JobStatus::Failed);
  r.progress = j.value("progress", 0.0);
  r.simulated_time = j.value("simulated_time", 0.0);
  r.end_time = j.value("end_time", 0.0);
  r.steps = j.value("steps", 0L);
  r.created = str("created"), r.started = str("started"), r.finished = str("finished"), r.updated = str("updated");
  r.message = str("message");
  r.server = str("server");
  r.attempts = j.value("attempts", 0);
  return r;
}

}  // namespace dambreak::service

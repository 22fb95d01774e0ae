#include "server/service/accepted_case.hpp"

#include "api/json/case_json.hpp"
#include "api/json/result_json.hpp"
#include "engine/observe/recorders.hpp"

namespace dambreak::service {

AcceptedCase accept_case(nlohmann::json case_json) {
  CaseConfig config = api::parse_and_validate_case(case_json);
  const CaseCost cost = estimate_cost(config);
  return {std::move(case_json), std::move(config), cost};
}

AcceptedCase accept_submission(const nlohmann::json& case_json) {
  AcceptedCase accepted = accept_case(case_json);
  accepted.case_json = api::case_to_json(accepted.config);
  return accepted;
}

std::shared_ptr<Job> job_of(const std::string& id, AcceptedCase accepted) {
  return std::make_shared<Job>(id, std::move(accepted.case_json), std::move(accepted.config), accepted.cost.memory_bytes);
}

std::shared_ptr<Job> new_job(const std::string& id, AcceptedCase accepted, const std::string& now) {
  auto job = job_of(id, std::move(accepted));
  job->update([&](JobRecord& r) {
    r.id = id;
    r.case_name = job->config.name;
    r.end_time = job->config.time.end;
    r.created = r.updated = now;
  });
  return job;
}

nlohmann::json empty_results(const CaseConfig& config) { return api::result_json(initial_result(config)); }

}  // namespace dambreak::service

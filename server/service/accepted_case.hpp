#pragma once
// A case checked once, where it enters the service: parsed, validated and costed. The routes make
// one and the job managers take it as it is; both managers build their jobs from it here.
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/cost/case_cost.hpp"
#include "server/service/job.hpp"

namespace dambreak::service {

struct AcceptedCase {
  nlohmann::json case_json;  // as the job keeps and serves it
  CaseConfig config;
  CaseCost cost;
};

// Parses, validates (throws CaseError naming the field) and costs a case JSON, kept as given.
AcceptedCase accept_case(nlohmann::json case_json);
// The same for a submitted case, kept with every default written out (what GET /jobs/{id} shows).
AcceptedCase accept_submission(const nlohmann::json& case_json);

// The job of an accepted case, its record not yet filled (a restored job's comes from its store).
std::shared_ptr<Job> job_of(const std::string& id, AcceptedCase accepted);
// The job of a case accepted now: its record says so.
std::shared_ptr<Job> new_job(const std::string& id, AcceptedCase accepted, const std::string& now);
// The results a new job can answer with before its first step: each part it will produce, empty.
nlohmann::json empty_results(const CaseConfig& config);

}  // namespace dambreak::service

// Jobs: submit, list, read, dismiss.
// Engine headers (Eigen) before httplib.h, whose macros upset Eigen's templates.
#include "api/json/case_json.hpp"
#include "api/presets/presets.hpp"
#include "api/json/result_json.hpp"
#include "server/service/http_api.hpp"
#include "server/service/http_request.hpp"
#include "server/service/problem.hpp"

namespace dambreak::service {

using nlohmann::json;

json status_document(const Job& job) {
  const JobRecord r = job.record();
  json doc = record_json(r);
  doc["type"] = "process";
  doc["links"] = json::array({{{"href", job_href(r.id)}, {"rel", "self"}, {"type", "application/json"}},
                              {{"href", job_href(r.id) + "/results"}, {"rel", "http://www.opengis.net/def/rel/ogc/1.0/results"},
                               {"type", "application/json"}}});
  return doc;
}

void HttpApi::post_job(const httplib::Request& req, httplib::Response& res) const {
  const auto parsed = body_or_400(req, res);
  if (!parsed) return;
  const json& body = *parsed;
  std::optional<AcceptedCase> accepted;
  try {
    accepted = accept_submission(api::case_from_body(body));
  } catch (const CaseError& e) {
    send_case_error(req, res, e, "Invalid case");
    return;
  }
  if (auto problem = over_a_limit(accepted->config, accepted->cost)) {
    send_problem(res, *problem, req.path);
    return;
  }
  if (refuse_when_full(req, res, 1)) return;
  submit_or_503(req, res, [&] {
    auto job = jobs_.submit(std::move(*accepted));
    res.set_header("Location", job_href(job->id));
    send_json(res, status_document(*job), 201);
  });
}

void HttpApi::list_jobs(const httplib::Request& req, httplib::Response& res) const {
  std::optional<JobStatus> filter;
  if (req.has_param("status")) {
    filter = status_from_name(req.get_param_value("status"));
    if (!filter) {
      send_problem(res, {400, "Invalid parameter", "status must be accepted, running, successful, failed or dismissed", "", "status"}, req.path);
      return;
    }
  }
  const auto limit_param = integer_param(req, res, "limit", 100, 1, 1000);
  if (!limit_param) return;
  const long limit = *limit_param;
  const std::string after = req.has_param("next") ? req.get_param_value("next") : "";
  json list = json::array();
  std::string last;
  bool more = false;
  for (const auto& job : jobs_.list()) {
    if (!after.empty() && job->id <= after) continue;
    if (filter && job->record().status != *filter) continue;
    if (static_cast<long>(list.size()) == limit) {
      more = true;
      break;
    }
    list.push_back(status_document(*job));
    last = job->id;
  }
  const std::string query = filter ? std::string("&status=") + status_name(*filter) : std::string();
  json links = json::array({{{"href", "/jobs?limit=" + std::to_string(limit) + query}, {"rel", "self"}}});
  if (more) links.push_back({{"href", "/jobs?limit=" + std::to_string(limit) + query + "&next=" + last}, {"rel", "next"}});
  send_json(res, {{"jobs", list}, {"links", links}});
}

std::shared_ptr<Job> HttpApi::job_or_404(const httplib::Request& req, httplib::Response& res) const {
  auto job = jobs_.find(req.matches[1]);
  if (!job) send_problem(res, {404, "Unknown job", "no job '" + std::string(req.matches[1]) + "'", "", "id"}, req.path);
  return job;
}

void HttpApi::get_job(const httplib::Request& req, httplib::Response& res) const {
  if (auto job = job_or_404(req, res)) send_json(res, status_document(*job));
}

void HttpApi::delete_job(const httplib::Request& req, httplib::Response& res) const {
  auto job = job_or_404(req, res);
  if (!job) return;
  if (jobs_.dismiss(job)) {  // queued or running: dismissed, its results so far kept
    send_json(res, status_document(*job));
    return;
  }
  // Ended: deleted with its results, unless a study still needs it.
  if (const auto study = studies_.needing(job->id)) {
    send_problem(res, {409, "Job needed by a study", "job " + job->id + " is a rung of study " + *study + ", whose table is not built yet; "
                       "delete it once the study has ended, or cancel the study", "", "id"}, req.path);
    return;
  }
  if (!jobs_.remove(job)) {
    send_problem(res, {409, "Job still finishing", "job " + job->id + " is writing its last results; try again in a moment", "", "id"}, req.path);
    return;
  }
  res.status = 204;
}

}  // namespace dambreak::service

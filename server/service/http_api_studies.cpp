// Studies: submit, list, read, cancel, and their plot.
// Engine headers (Eigen) before httplib.h, whose macros upset Eigen's templates.
#include "api/json/case_json.hpp"
#include "api/render/pictures.hpp"
#include "orchestration/study/study_plan.hpp"
#include "orchestration/study/study_report.hpp"
#include "server/service/http_api.hpp"
#include "server/service/http_request.hpp"
#include "server/service/problem.hpp"

namespace dambreak::service {

using nlohmann::json;

void HttpApi::post_study(const httplib::Request& req, httplib::Response& res) const {
  const auto parsed = body_or_400(req, res);
  if (!parsed) return;
  const json& body = *parsed;
  orchestration::StudySpec spec;
  orchestration::StudyPlan plan;
  // A rung over one of this server's limits refuses the whole study, with the rung's place in it.
  auto over_for_rung = [&](const json& rung_case, const json& variant, double dx, const std::string& pointer) {
    const AcceptedCase rung = accept_case(rung_case);
    auto problem = over_a_limit(rung.config, rung.cost);
    if (!problem) return false;
    problem->detail = "the rung at dx " + approximately(dx) + " m" + (variant.empty() ? "" : " of variant " + variant.dump()) + ": " + problem->detail;
    problem->pointer = pointer;
    send_problem(res, *problem, req.path);
    return true;
  };
  try {
    spec = orchestration::parse_study_spec(body);
    // Refused before the calibration runs when its rungs could not be queued anyway.
    const auto variants = orchestration::variant_combinations(spec);
    const std::size_t rungs = variants.size() * (spec.dx.empty() ? static_cast<std::size_t>(spec.rungs) : spec.dx.size());
    if (refuse_when_full(req, res, rungs)) return;
    if (jobs_.queued() + rungs > jobs_.max_queue()) {
      res.set_header("Retry-After", "30");
      send_problem(res, {503, "Queue full", std::to_string(jobs_.queued()) + " jobs are queued and the study needs " + std::to_string(rungs) +
                                                " more; the queue holds " + std::to_string(jobs_.max_queue()) + " (--max-queue)"}, req.path);
      return;
    }
    // A given ladder is checked against the limits before anything runs, the calibration included.
    for (const json& v : variants)
      for (std::size_t k = 0; k < spec.dx.size(); ++k) {
        json c = orchestration::rung_case(spec, v, spec.dx[k]);
        try {
          api::parse_and_validate_case(c);
        } catch (const CaseError& e) {
          throw CaseError(v.empty() ? "/dx/" + std::to_string(k) : "/variants", "the rung at dx " + approximately(spec.dx[k]) + " m" +
                                                                                    (v.empty() ? "" : " of variant " + v.dump()) + " is not a valid case: " + e.field + ": " + e.what());
        }
        if (over_for_rung(c, v, spec.dx[k], "/dx/" + std::to_string(k))) return;
      }
    plan = orchestration::plan_study(spec, [this](const json& c) { return calibration_.measure(c); }, {limits_.max_particles});
  } catch (const CaseError& e) {
    send_case_error(req, res, e, "Invalid study");
    return;
  }
  const std::size_t ladder = plan.summary["ladder"].size();
  for (std::size_t k = 0; k < plan.rungs.size(); ++k) {
    const auto& rung = plan.rungs[k];
    if (over_for_rung(rung.case_json, rung.variant, rung.dx, spec.budget_seconds ? "/budget_seconds" : "/dx/" + std::to_string(k % ladder))) return;
  }
  if (refuse_when_full(req, res, plan.rungs.size())) return;
  submit_or_503(req, res, [&] {
    const std::string id = studies_.submit(body, plan);
    res.set_header("Location", "/studies/" + id);
    send_json(res, *studies_.document(id), 201);
  });
}

void HttpApi::list_studies(const httplib::Request&, httplib::Response& res) const {
  json list = json::array();
  for (const auto& id : studies_.ids())
    if (auto doc = studies_.document(id))
      list.push_back({{"studyID", id}, {"status", (*doc)["status"]}, {"progress", (*doc)["progress"]}, {"href", "/studies/" + id}});
  send_json(res, {{"studies", list}});
}

void HttpApi::get_study(const httplib::Request& req, httplib::Response& res) const {
  if (auto doc = studies_.document(req.matches[1])) return send_json(res, *doc);
  send_problem(res, {404, "Unknown study", "no study '" + std::string(req.matches[1]) + "'", "", "id"}, req.path);
}

void HttpApi::delete_study(const httplib::Request& req, httplib::Response& res) const {
  if (studies_.cancel(req.matches[1])) return send_json(res, *studies_.document(req.matches[1]));
  send_problem(res, {404, "Unknown study", "no study '" + std::string(req.matches[1]) + "'", "", "id"}, req.path);
}

void HttpApi::get_study_plot(const httplib::Request& req, httplib::Response& res) const {
  const auto doc = studies_.document(req.matches[1]);
  if (!doc) return send_problem(res, {404, "Unknown study", "no study '" + std::string(req.matches[1]) + "'", "", "id"}, req.path);
  if (!doc->contains("result"))
    return send_problem(res, {404, "Not produced", "the study's table comes once every rung has ended (" + (*doc)["progress"].dump() + " % have)", "", "id"}, req.path);
  res.set_content(orchestration::study_svg((*doc)["result"]), "image/svg+xml");
}

}  // namespace dambreak::service

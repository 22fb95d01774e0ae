// A job's results: the index, each part (JSON or CSV), the frames, and two jobs compared.
// Engine headers (Eigen) before httplib.h, whose macros upset Eigen's templates.
#include "orchestration/comparison.hpp"
#include "api/formats/csv_series.hpp"
#include "server/service/http_api.hpp"
#include "server/service/http_request.hpp"
#include "server/service/problem.hpp"

#include <sstream>

namespace dambreak::service {

using nlohmann::json;

void HttpApi::get_results(const httplib::Request& req, httplib::Response& res) const {
  auto job = job_or_404(req, res);
  if (!job) return;
  json links = json::array();
  for (const auto& part : outputs_of(job->config))
    links.push_back({{"name", part}, {"href", job_href(job->id) + "/results/" + part}, {"type", "application/json"}});
  send_json(res, {{"jobID", job->id}, {"status", status_name(job->record().status)}, {"outputs", links}});
}

namespace {
bool produces(const CaseConfig& c, const std::string& part) {
  const auto parts = outputs_of(c);
  return std::find(parts.begin(), parts.end(), part) != parts.end();
}
}  // namespace

void HttpApi::get_result_part(const httplib::Request& req, httplib::Response& res, const std::string& part) const {
  auto job = job_or_404(req, res);
  if (!job) return;
  if (!produces(job->config, part)) {
    send_problem(res, {404, "Not produced", "this job's case does not ask for '" + part + "' (see its /results index)"}, req.path);
    return;
  }
  // CSV on ?format=csv or Accept: text/csv; JSON otherwise.
  const std::string format = req.has_param("format") ? req.get_param_value("format")
                             : req.get_header_value("Accept").find("text/csv") != std::string::npos ? "csv" : "json";
  if (format != "json" && format != "csv") {
    send_problem(res, {400, "Invalid parameter", "format must be json or csv, not '" + format + "'", "", "format"}, req.path);
    return;
  }
  if (format == "csv" && !api::has_csv(part)) {
    send_problem(res, {400, "Invalid parameter", "'" + part + "' is not a time series and has no CSV form", "", "format"}, req.path);
    return;
  }
  // The status before the results: the final snapshot is set before the status says so, so a
  // "successful" body always carries the final results.
  const std::string status = status_name(job->record().status);
  const auto results = jobs_.results(*job);
  auto make = [&] {
    json body = results && results->contains(result_key(part)) ? (*results)[result_key(part)] : json::object();
    if (format == "csv") return api::series_csv(part, body);
    body["job_status"] = status;
    return json_text(body);
  };
  // The same snapshot, part, format and status give the same bytes: made once (result_bodies.hpp).
  const auto text = results ? result_bodies_.get(results, part + ' ' + format + ' ' + status, make) : std::make_shared<const std::string>(make());
  if (format == "csv") {
    res.set_header("X-Job-Status", status);
    res.set_content(*text, "text/csv; charset=utf-8");
    return;
  }
  send_json_text(res, *text);
}

void HttpApi::get_frames(const httplib::Request& req, httplib::Response& res) const {
  auto job = job_or_404(req, res);
  if (!job) return;
  if (!produces(job->config, "frames")) {
    send_problem(res, {404, "Not produced", "this job's case does not ask for frames"}, req.path);
    return;
  }
  const auto results = jobs_.results(*job);
  json times = json::array(), links = json::array();
  if (results && results->contains("frames"))
    for (std::size_t k = 0; k < (*results)["frames"].size(); ++k) {
      times.push_back((*results)["frames"][k]["t"]);
      links.push_back({{"href", job_href(job->id) + "/results/frames/" + std::to_string(k)}, {"rel", "item"}});
    }
  send_json(res, {{"times", times}, {"fields", job->config.outputs.frames->fields}, {"links", links},
                  {"job_status", status_name(job->record().status)}});
}

namespace {
// The frame number in the path (req.matches[2]), or a 404 naming how many frames exist.
std::optional<std::size_t> frame_index_or_404(const httplib::Request& req, httplib::Response& res, const json* results) {
  const std::string ks = req.matches[2];
  char* end = nullptr;
  const long k = std::strtol(ks.c_str(), &end, 10);
  const std::size_t count = results && results->contains("frames") ? (*results)["frames"].size() : 0;
  if (ks.empty() || *end != '\0' || k < 0 || static_cast<std::size_t>(k) >= count) {
    send_problem(res, {404, "Unknown frame", "frame '" + ks + "' does not exist; " + std::to_string(count) + " recorded so far", "", "k"}, req.path);
    return std::nullopt;
  }
  return static_cast<std::size_t>(k);
}
}  // namespace

std::optional<HttpApi::FrameRequest> HttpApi::frame_or_404(const httplib::Request& req, httplib::Response& res) const {
  auto job = job_or_404(req, res);
  if (!job) return std::nullopt;
  auto results = jobs_.results(*job);
  const auto k = frame_index_or_404(req, res, results.get());
  if (!k) return std::nullopt;
  return FrameRequest{std::move(job), std::move(results), *k};
}

void HttpApi::get_frame(const httplib::Request& req, httplib::Response& res) const {
  const auto f = frame_or_404(req, res);
  if (!f) return;
  const auto& [job, results, k] = *f;
  const json& frame = (*results)["frames"][k];
  json fields = frame["fields"];
  if (req.has_param("fields")) {
    json chosen = json::object();
    std::stringstream list(req.get_param_value("fields"));
    for (std::string name; std::getline(list, name, ',');) {
      if (!fields.contains(name)) {
        send_problem(res, {400, "Invalid parameter", "field '" + name + "' is not in this frame (has: " +
                           [&] { std::string s; for (const auto& [n, _] : fields.items()) s += (s.empty() ? "" : ", ") + n; return s; }() + ")", "", "fields"}, req.path);
        return;
      }
      chosen[name] = fields[name];
    }
    fields = chosen;
  }
  send_json(res, {{"t", frame["t"]}, {"particles", frame["particles"]}, {"fields", fields}});
}

void HttpApi::get_comparison(const httplib::Request& req, httplib::Response& res) const {
  std::shared_ptr<const json> results[2];
  std::string ids[2];
  const char* params[2] = {"a", "b"};
  for (int k = 0; k < 2; ++k) {
    ids[k] = req.has_param(params[k]) ? req.get_param_value(params[k]) : "";
    auto job = jobs_.find(ids[k]);
    if (!job) {
      send_problem(res, {ids[k].empty() ? 400 : 404, ids[k].empty() ? "Missing parameter" : "Unknown job",
                         ids[k].empty() ? std::string("give ?a=JOB_ID&b=JOB_ID") : "no job '" + ids[k] + "'", "", params[k]}, req.path);
      return;
    }
    results[k] = jobs_.results(*job);
  }
  send_json(res, orchestration::compare_results(ids[0], results[0] ? *results[0] : json::object(), ids[1], results[1] ? *results[1] : json::object()));
}

}  // namespace dambreak::service

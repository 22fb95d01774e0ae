// Engine headers (Eigen) before httplib.h, whose macros upset Eigen's templates.
#include "api/json/case_json.hpp"
#include "orchestration/comparison.hpp"
#include "api/formats/csv_series.hpp"
#include "api/formats/vtk_frames.hpp"
#include "api/json/json_input.hpp"
#include "api/render/frame_picture.hpp"
#include "api/render/pictures.hpp"
#include "api/presets/presets.hpp"
#include "api/json/result_json.hpp"
#include "engine/observe/recorders.hpp"
#include "engine/scene/case_cost.hpp"
#include "orchestration/study/study_plan.hpp"
#include "orchestration/study/study_report.hpp"
#include "server/service/http_api.hpp"
#include "server/service/problem.hpp"

#include <spdlog/logger.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <regex>
#include <sstream>
#include <thread>

namespace dambreak::service {

using nlohmann::json;

namespace {

std::string job_href(const std::string& id) { return "/jobs/" + id; }

// An integer query parameter in [lo, hi], `fallback` when absent; nullopt after a 400 naming it.
std::optional<long> integer_param(const httplib::Request& req, httplib::Response& res, const char* name, long fallback, long lo, long hi) {
  if (!req.has_param(name)) return fallback;
  const std::string v = req.get_param_value(name);
  char* end = nullptr;
  errno = 0;
  const long n = std::strtol(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || errno == ERANGE || n < lo || n > hi) {
    send_problem(res, {400, "Invalid parameter", std::string(name) + " must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], not '" + v + "'", "", name}, req.path);
    return std::nullopt;
  }
  return n;
}

// The request body as JSON; nullopt after a 400 saying what did not parse.
std::optional<json> body_or_400(const httplib::Request& req, httplib::Response& res) {
  try {
    return api::parse_json_input(req.body);
  } catch (const api::JsonInputError& e) {
    send_problem(res, {400, "Malformed JSON", e.what(), "/"}, req.path);
    return std::nullopt;
  }
}

// A case or study the engine refused: 404 for an unknown preset, 422 naming the field otherwise.
void send_case_error(const httplib::Request& req, httplib::Response& res, const CaseError& e, const char* title) {
  const bool unknown_preset = e.field == "/preset" && std::string(e.what()).rfind("unknown preset", 0) == 0;
  send_problem(res, {unknown_preset ? 404 : 422, unknown_preset ? "Unknown preset" : title, e.what(), e.field}, req.path);
}

// Runs a submission; a full queue or memory budget answers 503 with Retry-After.
template <class Submit>
void submit_or_503(const httplib::Request& req, httplib::Response& res, Submit&& submit) {
  try {
    submit();
  } catch (const QueueFull& e) {
    res.set_header("Retry-After", "30");
    send_problem(res, {503, "Queue full", e.what()}, req.path);
  } catch (const OverMemoryBudget& e) {
    res.set_header("Retry-After", "30");
    send_problem(res, {503, "Memory budget full", e.what()}, req.path);
  }
}

// ?color, ?scale and ?width of a particle picture; nullopt after a 400 naming the bad one.
std::optional<api::FrameStyle> frame_style_or_400(const httplib::Request& req, httplib::Response& res) {
  api::FrameStyle style;
  if (req.has_param("color")) style.field = req.get_param_value("color");
  if (req.has_param("scale")) {
    try {
      style.scale = api::scale_mode(req.get_param_value("scale"));
    } catch (const std::invalid_argument& e) {
      send_problem(res, {400, "Invalid parameter", e.what(), "", "scale"}, req.path);
      return std::nullopt;
    }
  }
  const auto width = integer_param(req, res, "width", style.width, 100, 4000);
  if (!width) return std::nullopt;
  style.width = static_cast<int>(*width);
  return style;
}

// A count or size for a message: whole below 1e15, else in exponent form, "unbounded" if infinite.
std::string approximately(double v) {
  if (!std::isfinite(v)) return "unbounded";
  char buf[32];
  std::snprintf(buf, sizeof buf, v < 1e15 ? "%.0f" : "%.3g", v);
  return buf;
}

// The results a case produces, and only those (by the name of their route).
std::vector<std::string> outputs_of(const CaseConfig& c) {
  std::vector<std::string> out;
  if (c.outputs.front) out.push_back("front");
  if (c.outputs.gauges) out.push_back("gauges");
  if (c.outputs.probes) out.push_back("pressure");
  if (c.outputs.energy) out.push_back("energy");
  if (c.outputs.splash) out.push_back("splash");
  if (c.outputs.runup) out.push_back("runup");
  if (c.outputs.wall_pressure) out.push_back("wall_pressure");
  if (c.outputs.cavities) out.push_back("cavities");
  if (c.outputs.frames) out.push_back("frames");
  if (c.validation) out.push_back("validation");
  out.push_back("stats");
  return out;
}

// Route name -> key of the result JSON.
std::string result_key(const std::string& part) { return part == "pressure" ? "probes" : part; }

std::string to_regex(const std::string& path) {
  const std::string escaped = std::regex_replace(path, std::regex(R"(\.)"), R"(\.)");
  return std::regex_replace(escaped, std::regex(R"(\{[a-z]+\})"), "([^/]+?)");
}


}  // namespace

json status_document(const Job& job) {
  const JobRecord r = job.record();
  json doc = record_json(r);
  doc["type"] = "process";
  doc["links"] = json::array({{{"href", job_href(r.id)}, {"rel", "self"}, {"type", "application/json"}},
                              {{"href", job_href(r.id) + "/results"}, {"rel", "http://www.opengis.net/def/rel/ogc/1.0/results"},
                               {"type", "application/json"}}});
  return doc;
}

HttpApi::HttpApi(JobManager& jobs, StudyManager& studies, ServiceLimits limits, Logger log, BearerTokens tokens, orchestration::ThroughputMeter meter)
    : jobs_(jobs), studies_(studies), limits_(limits), log_(std::move(log)), tokens_(std::move(tokens)), calibration_(std::move(meter)),
      pacer_(limits_.pacing) {
  auto bind = [this](auto method) { return [this, method](const httplib::Request& q, httplib::Response& s) { (this->*method)(q, s); }; };
  routes_ = {
      {"GET", "/health", "Liveness, workers and queue length",
       [this](const httplib::Request&, httplib::Response& res) {
         send_json(res, {{"status", "ok"}, {"workers", jobs_.workers()}, {"queued", jobs_.queued()}, {"jobs", jobs_.list().size()}});
       }},
      {"GET", "/openapi.json", "This OpenAPI 3 description",
       [this](const httplib::Request&, httplib::Response& res) { send_json(res, openapi()); }},
      {"GET", "/presets", "The built-in cases",
       [](const httplib::Request&, httplib::Response& res) {
         json list = json::array();
         for (const auto& name : api::preset_names()) list.push_back({{"name", name}, {"href", "/presets/" + name}});
         send_json(res, {{"presets", list}});
       }},
      {"GET", "/presets/{name}", "One preset's case JSON",
       [](const httplib::Request& req, httplib::Response& res) {
         try {
           send_json(res, api::preset(req.matches[1]));
         } catch (const CaseError& e) {
           send_problem(res, {404, "Unknown preset", e.what(), "", "name"}, req.path);
         }
       }},
      {"POST", "/jobs", "Submit a case (or a preset with overrides) as a job", bind(&HttpApi::post_job)},
      {"GET", "/jobs", "List jobs (filter by status; limit; next)", bind(&HttpApi::list_jobs)},
      {"GET", "/jobs/{id}", "A job's status document", bind(&HttpApi::get_job)},
      {"DELETE", "/jobs/{id}", "Dismiss a queued job or stop a running one", bind(&HttpApi::delete_job)},
      {"GET", "/jobs/{id}/results", "Index of the results this job's case produces", bind(&HttpApi::get_results)},
      {"GET", "/jobs/{id}/results/frames", "Times of the recorded frames", bind(&HttpApi::get_frames)},
      {"GET", "/compare", "Two jobs side by side (?a=ID&b=ID): observables at 0.25, 0.7, 0.9 s and energy dissipated",
       bind(&HttpApi::get_comparison)},
      {"GET", "/jobs/{id}/results/frames/{k}.png",
       "Frame k as a picture, coloured by ?color=p|rho|speed|vx|vy on a ?scale=fixed|percentile colour scale, ?width=960 pixels across the tank",
       bind(&HttpApi::get_frame_png)},
      {"GET", "/jobs/{id}/results/animation.gif", "Every frame as a looping GIF at ?fps=10, with the PNG's color, scale and width",
       bind(&HttpApi::get_animation)},
      {"GET", "/jobs/{id}/results/frames/{k}.vtu", "Frame k for ParaView: VTK XML UnstructuredGrid, raw binary appended", bind(&HttpApi::get_frame_vtu)},
      {"GET", "/jobs/{id}/results/frames/{k}", "Frame k, fields selectable with ?fields=x,y,p", bind(&HttpApi::get_frame)},
      {"GET", "/jobs/{id}/results/{plot}.svg", "A plot: front, energy, wall_pressure (?t=0.9), pressure_history", bind(&HttpApi::get_plot)},
      {"POST", "/studies", "Error against run time: a case over a ladder of dx (or a budget_seconds the ladder must fit) and variants, each rung a job",
       bind(&HttpApi::post_study)},
      {"GET", "/studies", "List studies", bind(&HttpApi::list_studies)},
      {"GET", "/studies/{id}", "A study's status, rungs and, once every rung ended, its table, orders and error estimates", bind(&HttpApi::get_study)},
      {"DELETE", "/studies/{id}", "Cancel a study's queued and running rungs", bind(&HttpApi::delete_study)},
      {"GET", "/studies/{id}/plot.svg", "Each error against wall time, log-log", bind(&HttpApi::get_study_plot)},
  };
  for (const char* part : {"front", "gauges", "pressure", "energy", "splash", "runup", "wall_pressure", "cavities", "validation", "stats"})
    routes_.push_back({"GET", std::string("/jobs/{id}/results/") + part,
                       std::string("The ") + part + " results so far" + (api::has_csv(part) ? " (CSV with ?format=csv or Accept: text/csv)" : ""),
                       [this, p = std::string(part)](const httplib::Request& q, httplib::Response& s) { get_result_part(q, s, p); }});
}

void lower_thread_priority(int nice_increment) {
  thread_local bool done = false;
  if (done || nice_increment <= 0) return;
  done = true;
  setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), nice_increment);  // best effort
}

void HttpApi::install(httplib::Server& server) const {
  for (const Route& r : routes_) {
    const std::string pattern = to_regex(r.path);
    auto handler = [h = r.handler, nice = limits_.http_nice](const httplib::Request& q, httplib::Response& s) {
      lower_thread_priority(nice);
      h(q, s);
    };
    if (r.method == "GET") server.Get(pattern, handler);
    else if (r.method == "POST") server.Post(pattern, handler);
    else if (r.method == "DELETE") server.Delete(pattern, handler);
  }
  server.set_payload_max_length(limits_.max_body_bytes);
  // Before routing, so an unknown path without a token learns nothing either; paced first, so
  // that answering a client without a token costs no more CPU than answering one with it.
  server.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    if (refuse_when_too_fast(req, res)) return httplib::Server::HandlerResponse::Handled;
    if (tokens_.empty() || req.path == "/health" || tokens_.accepts(req.get_header_value("Authorization")))
      return httplib::Server::HandlerResponse::Unhandled;
    const bool given = req.has_header("Authorization");
    res.set_header("WWW-Authenticate", given ? R"(Bearer realm="dambreak", error="invalid_token")" : R"(Bearer realm="dambreak")");
    send_problem(res, {401, "Unauthorized", given ? "the bearer token is not one this server accepts"
                                                  : "this server needs a bearer token: send Authorization: Bearer TOKEN"}, req.path);
    return httplib::Server::HandlerResponse::Handled;
  });
  server.set_error_handler([this](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return;  // a handler already answered
    if (res.status == 413 && req.get_header_value("Content-Type") == "application/x-www-form-urlencoded" &&
        req.get_header_value<uint64_t>("Content-Length") <= limits_.max_body_bytes)
      // cpp-httplib parses form bodies and caps them at 8 KiB, below this server's own limit.
      send_problem(res, {413, "Form body too large", "this body came as application/x-www-form-urlencoded (curl -d's default), "
                         "which the HTTP library takes only up to 8192 bytes; send the case as JSON: -H 'Content-Type: application/json'"}, req.path);
    else if (res.status == 413)
      send_problem(res, {413, "Request body too large", "the body exceeds this server's limit of " + std::to_string(limits_.max_body_bytes) + " bytes"}, req.path);
    else if (res.status == 404)
      send_problem(res, {404, "Not found", "no route " + req.method + " " + req.path + " (see /openapi.json)"}, req.path);
    else
      send_problem(res, {res.status, "Request not served", "the request could not be served (status " + std::to_string(res.status) + ")"}, req.path);
  });
  server.set_exception_handler([log = log_](const httplib::Request& req, httplib::Response& res, std::exception_ptr ep) {
    std::string what = "unknown error";
    try {
      std::rethrow_exception(ep);
    } catch (const StoreUnavailable& e) {  // the database is down, say: not the request's fault, and not for ever
      log->warn("{} {}: {}", req.method, req.path, e.what());
      res.set_header("Retry-After", "5");
      send_problem(res, {503, "Store unavailable", std::string("the job store cannot be reached: ") + e.what()}, req.path);
      return;
    } catch (const std::exception& e) {
      what = e.what();
    } catch (...) {
    }
    log->error("{} {}: {}", req.method, req.path, what);
    send_problem(res, {500, "Internal error", what, "", ""}, req.path);
  });
  server.set_logger([log = log_](const httplib::Request& req, const httplib::Response& res) {
    log->info("{} {} -> {} ({} bytes)", req.method, req.path, res.status, res.body.size());
  });
}

std::optional<Problem> HttpApi::over_a_limit(const CaseConfig& config) const {
  const CaseCost cost = estimate_cost(config);
  // Values may be far beyond any integer type (dx = 1e-308): printed, never converted.
  auto over = [&](double value, double limit, const char* what, const char* pointer, const char* flag) -> std::optional<Problem> {
    if (value <= limit) return std::nullopt;
    return Problem{422, "Case over a limit", std::string(what) + ": " + approximately(value) + "; this server's limit is " + approximately(limit) + " (" + flag + ")",
                   pointer};
  };
  for (auto problem : {over(cost.particles, limits_.max_particles, "particles the case would need", "/resolution/dx", "--max-particles"),
                       over(config.time.end, limits_.max_end_time, "simulated time in seconds", "/time/end", "--max-end-time"),
                       over(cost.min_steps, limits_.max_steps, "time steps the case would need at least", "/time/end", "--max-steps"),
                       over(cost.frames, limits_.max_frames, "frames the outputs ask for", "/outputs/frames", "--max-frames"),
                       over(cost.stored_bytes, limits_.max_stored_bytes, "bytes of results the case would store", "/outputs", "--max-stored-bytes")})
    if (problem) return problem;
  if (cost.memory_bytes > jobs_.memory_budget()) {
    const bool particles = cost.particle_memory_bytes > cost.memory_bytes / 2;  // which part to change
    return Problem{422, "Case over a limit", "memory the case would need at its peak: about " + approximately(cost.memory_bytes / 1e6) +
                                                 " MB; this server's memory budget for the jobs that run at once is " + approximately(jobs_.memory_budget() / 1e6) +
                                                 " MB (--memory-budget)", particles ? "/resolution/dx" : "/outputs"};
  }
  return std::nullopt;
}

bool HttpApi::refuse_when_full(const httplib::Request& req, httplib::Response& res, std::size_t adding) const {
  std::size_t open = 0;
  for (const auto& j : jobs_.list()) open += !is_terminal(j->record().status);
  if (open + adding <= limits_.max_open_jobs) return false;
  res.set_header("Retry-After", "60");
  send_problem(res, {503, "Too many open jobs", std::to_string(open) + " jobs are accepted or running" + (adding > 1 ? " and this asks for " + std::to_string(adding) + " more" : "") +
                                                    "; this server's limit is " + std::to_string(limits_.max_open_jobs) + " (--max-open-jobs)"}, req.path);
  return true;
}

bool HttpApi::refuse_when_too_fast(const httplib::Request& req, httplib::Response& res) const {
  const ClientPacer::Turn turn = pacer_.admit(req.remote_addr, ClientPacer::Clock::now());
  if (!turn.refused) {
    if (turn.wait > ClientPacer::Clock::duration::zero()) std::this_thread::sleep_for(turn.wait);
    return false;
  }
  const auto wait_s = std::chrono::duration<double>(turn.wait).count();
  res.set_header("Retry-After", std::to_string(static_cast<long>(std::ceil(wait_s))));
  send_problem(res, {429, "Too many requests", "this client (" + req.remote_addr + ") asks faster than this server's limit of " + approximately(limits_.pacing.rate) +
                                                   " requests a second, after a burst of " + approximately(limits_.pacing.burst) + " (--client-rate, --client-burst); its turn would come in " +
                                                   approximately(wait_s) + " s"}, req.path);
  return true;
}

void HttpApi::post_job(const httplib::Request& req, httplib::Response& res) const {
  const auto parsed = body_or_400(req, res);
  if (!parsed) return;
  const json& body = *parsed;
  json case_json;
  CaseConfig config;
  try {
    case_json = api::case_from_body(body);
    config = api::parse_and_validate_case(case_json);
  } catch (const CaseError& e) {
    send_case_error(req, res, e, "Invalid case");
    return;
  }
  if (auto problem = over_a_limit(config)) {
    send_problem(res, *problem, req.path);
    return;
  }
  if (refuse_when_full(req, res, 1)) return;
  submit_or_503(req, res, [&] {
    auto job = jobs_.submit(api::case_to_json(config), config);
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
  if (!jobs_.dismiss(job)) {
    send_problem(res, {409, "Job already ended", "job " + job->id + " is " + status_name(job->record().status) + "; its results are kept", "", "id"}, req.path);
    return;
  }
  send_json(res, status_document(*job));
}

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

// The frames of this job carry no positions (outputs.frames.fields without x and y): nothing to draw.
bool frames_without_positions(const httplib::Request& req, httplib::Response& res, const json& results) {
  const json& fields = results["frames"][0]["fields"];
  if (fields.contains("x") && fields.contains("y")) return false;
  send_problem(res, {404, "Not produced", "this job's frames have no x and y to draw (outputs.frames.fields)", "", "id"}, req.path);
  return true;
}

bool HttpApi::picture_too_large(const httplib::Request& req, httplib::Response& res, const api::TankView& view, const api::FrameStyle& style,
                                double top, double frames) const {
  // About 70 ns a pixel here: the limit keeps one request's drawing to tens of seconds.
  auto pixels_at = [&](int width) {
    const api::FrameLayout l = api::frame_layout(view, top, width);
    return frames * l.width * l.height;
  };
  std::string detail;
  try {
    const double pixels = pixels_at(style.width);
    if (pixels <= limits_.max_animation_pixels) return false;
    detail = approximately(frames) + (frames > 1 ? " frames make " : " frame makes ") + approximately(pixels / 1e6) +
             " M pixels; this server draws at most " + approximately(limits_.max_animation_pixels / 1e6) + " M in one request (--max-animation-pixels)";
  } catch (const api::PictureTooLarge& e) {
    detail = e.what();
  }
  // Pixels grow about as width^2 (the margins do not), so step down until it fits.
  int width = style.width;
  auto fits = [&](int w) {
    try {
      return pixels_at(w) <= limits_.max_animation_pixels;
    } catch (const api::PictureTooLarge&) {
      return false;
    }
  };
  while (width > 100 && !fits(width)) width = std::max(100, static_cast<int>(width * 0.9));
  send_problem(res, {400, "Picture too large", detail + ": " + (fits(width) ? "ask for width=" + std::to_string(width) + " or less" :
                                                                             "even width=100 is over it (too many frames, or a tank too tall for its length)"), "", "width"}, req.path);
  return true;
}

void HttpApi::get_frame_png(const httplib::Request& req, httplib::Response& res) const {
  const auto style = frame_style_or_400(req, res);
  if (!style) return;
  const auto f = frame_or_404(req, res);
  if (!f) return;
  const auto& [job, results, k] = *f;
  if (frames_without_positions(req, res, *results)) return;
  try {
    const api::TankView view = api::view_of_case(job->case_json);
    if (picture_too_large(req, res, view, *style, api::highest_particle(*results, k), 1)) return;
    res.set_content(api::frame_png(*results, k, *style, view), "image/png");
  } catch (const std::invalid_argument& e) {
    send_problem(res, {400, "Invalid parameter", e.what(), "", "color"}, req.path);
  }
}

void HttpApi::get_animation(const httplib::Request& req, httplib::Response& res) const {
  const auto style = frame_style_or_400(req, res);
  if (!style) return;
  const auto fps = integer_param(req, res, "fps", 10, 1, 50);
  if (!fps) return;
  auto job = job_or_404(req, res);
  if (!job) return;
  const auto results = jobs_.results(*job);
  if (!results || !results->contains("frames") || (*results)["frames"].empty()) {
    send_problem(res, {404, "Not produced", "this job has no frames yet: ask for outputs.frames in the case", "", "id"}, req.path);
    return;
  }
  if (frames_without_positions(req, res, *results)) return;
  try {
    const api::TankView view = api::view_of_case(job->case_json);
    if (picture_too_large(req, res, view, *style, api::highest_particle(*results), static_cast<double>((*results)["frames"].size()))) return;
    const int delay = static_cast<int>(std::lround(100.0 / static_cast<double>(*fps)));
    res.set_content(api::animation_gif(*results, *style, view, delay), "image/gif");
  } catch (const std::invalid_argument& e) {
    send_problem(res, {400, "Invalid parameter", e.what(), "", "color"}, req.path);
  }
}

void HttpApi::get_frame_vtu(const httplib::Request& req, httplib::Response& res) const {
  const auto f = frame_or_404(req, res);
  if (!f) return;
  const auto& [job, results, k] = *f;
  try {
    res.set_header("Content-Disposition", "attachment; filename=\"" + job->id + "_frame_" + std::to_string(k) + ".vtu\"");
    res.set_content(api::frame_vtu(*results, k), "application/octet-stream");
  } catch (const std::invalid_argument& e) {
    send_problem(res, {404, "Not produced", e.what(), "", "k"}, req.path);
  }
}

void HttpApi::get_plot(const httplib::Request& req, httplib::Response& res) const {
  auto job = job_or_404(req, res);
  if (!job) return;
  const std::string plot = req.matches[2];
  const auto results = jobs_.results(*job);
  const json empty = json::object();
  const json& r = results ? *results : empty;
  try {
    std::string svg;
    if (plot == "front") svg = api::front_svg(r);
    else if (plot == "energy") svg = api::energy_svg(r);
    else if (plot == "pressure_history") svg = api::pressure_history_svg(r);
    else if (plot == "wall_pressure") {
      double t = 0.9;
      if (req.has_param("t")) {
        const std::string v = req.get_param_value("t");
        char* end = nullptr;
        t = std::strtod(v.c_str(), &end);
        if (v.empty() || *end != '\0' || !std::isfinite(t)) {
          send_problem(res, {400, "Invalid parameter", "t must be a finite number of seconds, not '" + v + "'", "", "t"}, req.path);
          return;
        }
      }
      svg = api::wall_pressure_svg(r, t);
    }
    else {
      send_problem(res, {404, "Unknown plot", "plots: front, energy, wall_pressure, pressure_history", "", "plot"}, req.path);
      return;
    }
    res.set_content(svg, "image/svg+xml");
  } catch (const std::invalid_argument& e) {
    send_problem(res, {404, "Not produced", e.what(), "", "plot"}, req.path);
  }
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

json HttpApi::openapi() const {
  json paths = json::object();
  for (const Route& r : routes_) {
    json op{{"summary", r.summary}, {"responses", {{"200", {{"description", "OK"}}}, {"4XX", {{"description", "application/problem+json (RFC 9457)"}}}}}};
    json params = json::array();
    for (const char* p : {"id", "name", "k"})
      if (r.path.find(std::string("{") + p + "}") != std::string::npos)
        params.push_back({{"name", p}, {"in", "path"}, {"required", true}, {"schema", {{"type", "string"}}}});
    if (!params.empty()) op["parameters"] = params;
    if (r.method == "POST") {
      op["requestBody"] = {{"required", true}, {"content", {{"application/json", {{"schema", {{"type", "object"}}}}}}}};
      op["responses"]["201"] = {{"description", "Created; Location names the job"}};
    }
    std::string method = r.method;
    std::transform(method.begin(), method.end(), method.begin(), ::tolower);
    paths[r.path][method] = op;
  }
  return {{"openapi", "3.0.3"},
          {"info", {{"title", "dambreak"}, {"version", "1.0"}, {"description", "2D SPH dam-break simulations as jobs (OGC API - Processes style)"}}},
          {"paths", paths}};
}


void HttpApi::post_study(const httplib::Request& req, httplib::Response& res) const {
  const auto parsed = body_or_400(req, res);
  if (!parsed) return;
  const json& body = *parsed;
  orchestration::StudySpec spec;
  orchestration::StudyPlan plan;
  // A rung over one of this server's limits refuses the whole study, with the rung's place in it.
  auto over_for_rung = [&](const json& rung_case, const json& variant, double dx, const std::string& pointer) {
    auto problem = over_a_limit(api::parse_and_validate_case(rung_case));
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

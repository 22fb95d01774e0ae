// The route table, the handlers around every route (tokens, pacing, errors, logging), the
// limits a case is held to, and the OpenAPI description. Each resource's handlers: http_api_*.cpp.
// Engine headers (Eigen) before httplib.h, whose macros upset Eigen's templates.
#include "api/json/case_json.hpp"
#include "api/formats/csv_series.hpp"
#include "api/formats/vtk_frames.hpp"
#include "api/render/frame_picture.hpp"
#include "api/presets/presets.hpp"
#include "engine/cost/case_cost.hpp"
#include "engine/observe/output_table.hpp"
#include "server/service/http_api.hpp"
#include "server/service/http_request.hpp"
#include "server/service/problem.hpp"

#include <spdlog/logger.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <optional>
#include <thread>

namespace dambreak::service {

using nlohmann::json;

namespace {
// When this thread began routing the request it is answering: set before routing, read and
// cleared by the logger, which cpp-httplib calls on the same thread once the answer is written.
// Empty for a request that never reached routing (a head the parser refused).
thread_local std::optional<std::chrono::steady_clock::time_point> routing_began;
}  // namespace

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
      {"GET", "/metrics", "Prometheus text metrics: jobs by status, queue, workers, HTTP requests, store errors, run histograms",
       [this](const httplib::Request&, httplib::Response& res) {
         JobGauges gauges;
         for (const auto& job : jobs_.list()) ++gauges.by_status[job->record().status];
         gauges.queued = jobs_.queued(), gauges.workers = jobs_.workers();
         res.set_content(metrics_.exposition(gauges, server_ ? server_->connections() : ConnectionCounts{}), "text/plain; version=0.0.4; charset=utf-8");
       }},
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
      {"DELETE", "/jobs/{id}", "Dismiss a queued job, stop a running one, or delete an ended one and its results", bind(&HttpApi::delete_job)},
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
  std::vector<std::string> parts;  // each output served whole, by the output table, and the run's figures
  for (const OutputSpec& o : output_table())
    if (o.part_route) parts.emplace_back(o.route);
  parts.emplace_back("stats");
  for (const std::string& part : parts)
    routes_.push_back({"GET", "/jobs/{id}/results/" + part,
                       "The " + part + " results so far" + (api::has_csv(part) ? " (CSV with ?format=csv or Accept: text/csv)" : ""),
                       [this, part](const httplib::Request& q, httplib::Response& s) { get_result_part(q, s, part); }});
  for (const Route& r : routes_) matchers_.push_back({r.method, r.path, std::regex(to_regex(r.path))});
  observer_ = jobs_.observe_runs([this](const Job&, const RunStats& stats) { metrics_.observe_run(stats); });
}

HttpApi::~HttpApi() { jobs_.forget_observer(observer_); }

std::string HttpApi::route_of(const httplib::Request& req) const {
  for (const RouteMatcher& m : matchers_)
    if (m.method == req.method && std::regex_match(req.path, m.pattern)) return m.path;
  return "";
}

void lower_thread_priority(int nice_increment) {
  thread_local bool done = false;
  if (done || nice_increment <= 0) return;
  done = true;
  setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), nice_increment);  // best effort
}

void HttpApi::install(HttpServer& server) {
  server_ = &server;
  for (const Route& r : routes_) {
    const std::string pattern = to_regex(r.path);
    // Counted before the answer is written, so a client that has its answer finds it counted.
    auto handler = [this, h = r.handler, route = r.path, nice = limits_.http_nice](const httplib::Request& q, httplib::Response& s) {
      lower_thread_priority(nice);
      h(q, s);
      metrics_.count_request(q.method, route, s.status == -1 ? 200 : s.status);  // -1: the library answers 200
    };
    if (r.method == "GET") server.Get(pattern, handler);
    else if (r.method == "POST") server.Post(pattern, handler);
    else if (r.method == "DELETE") server.Delete(pattern, handler);
  }
  server.set_payload_max_length(limits_.max_body_bytes);
  // Before routing, so an unknown path without a token learns nothing either; paced first, so
  // that answering a client without a token costs no more CPU than answering one with it.
  server.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    routing_began = std::chrono::steady_clock::now();
    if (refuse_when_too_fast(req, res)) {
      metrics_.count_request(req.method, route_of(req), res.status);
      return httplib::Server::HandlerResponse::Handled;
    }
    if (tokens_.empty() || req.path == "/health" || tokens_.accepts(req.get_header_value("Authorization")))
      return httplib::Server::HandlerResponse::Unhandled;
    const bool given = req.has_header("Authorization");
    res.set_header("WWW-Authenticate", given ? R"(Bearer realm="dambreak", error="invalid_token")" : R"(Bearer realm="dambreak")");
    send_problem(res, {401, "Unauthorized", given ? "the bearer token is not one this server accepts"
                                                  : "this server needs a bearer token: send Authorization: Bearer TOKEN"}, req.path);
    metrics_.count_request(req.method, route_of(req), res.status);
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
    metrics_.count_request(req.method, route_of(req), res.status);
  });
  server.set_exception_handler([this, log = log_](const httplib::Request& req, httplib::Response& res, std::exception_ptr ep) {
    std::string what = "unknown error";
    try {
      std::rethrow_exception(ep);
    } catch (const StoreUnavailable& e) {  // the database is down, say: not the request's fault, and not for ever
      LogEvent("store").with("method", req.method).with("path", req.path).with("error", e.what())
          .write(log, spdlog::level::warn, fmt::format("{} {}: {}", req.method, req.path, e.what()));
      metrics_.count_store_error();
      metrics_.count_request(req.method, route_of(req), 503);
      res.set_header("Retry-After", "5");
      send_problem(res, {503, "Store unavailable", std::string("the job store cannot be reached: ") + e.what()}, req.path);
      return;
    } catch (const std::exception& e) {
      what = e.what();
    } catch (...) {
    }
    LogEvent("internal_error").with("method", req.method).with("path", req.path).with("error", what)
        .write(log, spdlog::level::err, fmt::format("{} {}: {}", req.method, req.path, what));
    send_problem(res, {500, "Internal error", what, "", ""}, req.path);
    metrics_.count_request(req.method, route_of(req), 500);
  });
  server.set_logger([log = log_](const httplib::Request& req, const httplib::Response& res) {
    LogEvent event("request");
    event.with("method", req.method).with("path", req.path).with("status", res.status).with("bytes", res.body.size()).with("client", req.remote_addr);
    if (routing_began) event.with("ms", std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - *routing_began).count());
    routing_began.reset();
    event.write(log, spdlog::level::info, fmt::format("{} {} -> {} ({} bytes)", req.method, req.path, res.status, res.body.size()));
  });
}

std::optional<Problem> HttpApi::over_a_limit(const CaseConfig& config, const CaseCost& cost) const {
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

}  // namespace dambreak::service

#pragma once
// The REST API (modelled on OGC API - Processes): jobs, their results, presets, health and the
// OpenAPI description. Handlers only validate, queue and read snapshots; physics runs on the
// JobManager's workers.
#include <httplib.h>

#include <functional>
#include <optional>
#include <regex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "api/render/frame_picture.hpp"
#include "server/service/bearer_tokens.hpp"
#include "server/service/calibration_thread.hpp"
#include "server/service/client_pacer.hpp"
#include "server/service/http_server.hpp"
#include "server/service/result_bodies.hpp"
#include "server/service/job_manager.hpp"
#include "server/service/metrics.hpp"
#include "server/service/problem.hpp"
#include "server/service/study_manager.hpp"

namespace dambreak::service {

struct ServiceLimits;
// Lowers the calling thread's scheduling priority once (Linux per-thread nice): HTTP threads
// then yield the cores to the simulation workers when both want them.
void lower_thread_priority(int nice_increment);

struct ServiceLimits {
  double max_particles = 300000;   // fluid + wall particles of one case
  double max_steps = 20000000;     // lower bound on a case's time steps
  double max_frames = 500;         // frames one case may ask for
  double max_animation_pixels = 3e8;  // frames x pixels one animation.gif may draw
  double max_end_time = 100;       // simulated seconds of one case
  double max_stored_bytes = 2.5e8; // estimated size of one job's results
  std::size_t max_open_jobs = 256; // jobs accepted or running at once
  std::size_t max_body_bytes = 1 << 20;
  int http_nice = 19;              // nice increment of HTTP threads (0: same priority as the workers)
  PacerSettings pacing;            // requests a second per client address (--client-rate, --client-burst)
};

struct Route {
  std::string method, path, summary;  // path as in OpenAPI: /jobs/{id}
  std::function<void(const httplib::Request&, httplib::Response&)> handler;
};

class HttpApi {
 public:
  // With tokens, every route but /health asks for one (401 otherwise).
  // `meter` calibrates a study's cost model (the real one runs the case for a moment).
  HttpApi(JobManager& jobs, StudyManager& studies, ServiceLimits limits, Logger log, BearerTokens tokens = {},
          orchestration::ThroughputMeter meter = orchestration::measure_throughput);
  ~HttpApi();  // stops the job manager telling it of runs
  HttpApi(const HttpApi&) = delete;
  HttpApi& operator=(const HttpApi&) = delete;
  void install(HttpServer& server);  // routes, error and exception handlers, logging; its connection counts in /metrics
  const std::vector<Route>& routes() const { return routes_; }
  const ClientPacer& pacer() const { return pacer_; }
  nlohmann::json openapi() const;

 private:
  void post_job(const httplib::Request& req, httplib::Response& res) const;
  void list_jobs(const httplib::Request& req, httplib::Response& res) const;
  void get_job(const httplib::Request& req, httplib::Response& res) const;
  void delete_job(const httplib::Request& req, httplib::Response& res) const;
  void get_results(const httplib::Request& req, httplib::Response& res) const;
  void get_result_part(const httplib::Request& req, httplib::Response& res, const std::string& part) const;
  void get_frames(const httplib::Request& req, httplib::Response& res) const;
  void get_frame(const httplib::Request& req, httplib::Response& res) const;
  void get_comparison(const httplib::Request& req, httplib::Response& res) const;
  void get_frame_png(const httplib::Request& req, httplib::Response& res) const;
  void get_animation(const httplib::Request& req, httplib::Response& res) const;
  void get_frame_vtu(const httplib::Request& req, httplib::Response& res) const;
  void get_plot(const httplib::Request& req, httplib::Response& res) const;
  void post_study(const httplib::Request& req, httplib::Response& res) const;
  void list_studies(const httplib::Request& req, httplib::Response& res) const;
  void get_study(const httplib::Request& req, httplib::Response& res) const;
  void delete_study(const httplib::Request& req, httplib::Response& res) const;
  void get_study_plot(const httplib::Request& req, httplib::Response& res) const;
  std::shared_ptr<Job> job_or_404(const httplib::Request& req, httplib::Response& res) const;
  // The 422 a case over one of this server's limits (or alone over the memory budget) gets.
  std::optional<Problem> over_a_limit(const CaseConfig& config, const CaseCost& cost) const;
  // Sends a 400 naming `width` (and the width that fits) and returns true when `frames` pictures
  // whose particles reach `top` would pass --max-animation-pixels or the largest side.
  bool picture_too_large(const httplib::Request& req, httplib::Response& res, const api::TankView& view, const api::FrameStyle& style,
                         double top, double frames) const;
  // Sends a 503 and returns true when `adding` more open jobs would pass --max-open-jobs.
  bool refuse_when_full(const httplib::Request& req, httplib::Response& res, std::size_t adding) const;
  // Holds a request past its client's rate until its turn; sends a 429 and returns true when the
  // turn is further off than the pacer holds a request.
  bool refuse_when_too_fast(const httplib::Request& req, httplib::Response& res) const;
  struct FrameRequest {  // the job, its results and the frame number {k} in the path
    std::shared_ptr<Job> job;
    std::shared_ptr<const nlohmann::json> results;
    std::size_t k;
  };
  std::optional<FrameRequest> frame_or_404(const httplib::Request& req, httplib::Response& res) const;  // else a 404 is sent

  JobManager& jobs_;
  StudyManager& studies_;
  ServiceLimits limits_;
  Logger log_;
  BearerTokens tokens_;
  mutable CalibrationThread calibration_;  // runs meter() off the HTTP threads' low priority
  mutable ResultBodies result_bodies_;      // serialised result parts, once a snapshot
  mutable ClientPacer pacer_;               // each client address's request rate
  mutable Metrics metrics_;                 // GET /metrics
  const HttpServer* server_ = nullptr;      // the one installed on, for its connection counts
  int observer_ = 0;                        // its key with the job manager, told of runs for the metrics
  std::vector<Route> routes_;
  struct RouteMatcher {
    std::string method, path;
    std::regex pattern;
  };
  std::vector<RouteMatcher> matchers_;  // the routes' patterns, to name the route of a request in the metrics
  // The route template a request matched ("" for none), as the metrics label it.
  std::string route_of(const httplib::Request& req) const;
};

nlohmann::json status_document(const Job& job);

}  // namespace dambreak::service

#pragma once
// What the HTTP routes share: links, query parameters, the request body, and the problem+json
// answers for bad input, a refused case and a full queue.
// Engine headers (Eigen) before httplib.h, whose macros upset Eigen's templates.
#include "api/render/frame_picture.hpp"
#include "engine/scene/case_config.hpp"
#include "server/service/job_manager.hpp"
#include "server/service/problem.hpp"

#include <httplib.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace dambreak::service {

std::string job_href(const std::string& id);

// An integer query parameter in [lo, hi], `fallback` when absent; nullopt after a 400 naming it.
std::optional<long> integer_param(const httplib::Request& req, httplib::Response& res, const char* name, long fallback, long lo, long hi);

// The request body as JSON; nullopt after a 400 saying what did not parse.
std::optional<nlohmann::json> body_or_400(const httplib::Request& req, httplib::Response& res);

// A case or study the engine refused: 404 for an unknown preset, 422 naming the field otherwise.
void send_case_error(const httplib::Request& req, httplib::Response& res, const CaseError& e, const char* title);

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
std::optional<api::FrameStyle> frame_style_or_400(const httplib::Request& req, httplib::Response& res);

// A count or size for a message: whole below 1e15, else in exponent form, "unbounded" if infinite.
std::string approximately(double v);

// The results a case produces, and only those (by the name of their route).
std::vector<std::string> outputs_of(const CaseConfig& c);

// Route name -> key of the result JSON.
std::string result_key(const std::string& part);

// An OpenAPI path (/jobs/{id}) as the regular expression cpp-httplib matches.
std::string to_regex(const std::string& path);

}  // namespace dambreak::service

// Engine headers (Eigen) before httplib.h, whose macros upset Eigen's templates.
#include "engine/observe/output_table.hpp"
#include "server/service/http_request.hpp"

#include "api/json/json_input.hpp"
#include "engine/text/printf_string.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <regex>

namespace dambreak::service {

using nlohmann::json;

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
  return printf_string(v < 1e15 ? "%.0f" : "%.3g", v);
}

// The results a case produces, and only those (by the name of their route).
std::vector<std::string> outputs_of(const CaseConfig& c) {
  std::vector<std::string> out;
  for (const OutputSpec& o : output_table())
    if (o.requested(c)) out.emplace_back(o.route);
  out.push_back("stats");
  return out;
}

std::string result_key(const std::string& part) {
  const OutputSpec* o = output_by_route(part);
  return o ? std::string(o->name) : part;
}

std::string to_regex(const std::string& path) {
  const std::string escaped = std::regex_replace(path, std::regex(R"(\.)"), R"(\.)");
  return std::regex_replace(escaped, std::regex(R"(\{[a-z]+\})"), "([^/]+?)");
}

}  // namespace dambreak::service

#pragma once
// RFC 9457 problem details: every error answer is application/problem+json with status, title,
// detail and, where a field or parameter is at fault, its JSON pointer or name.
#include <httplib.h>

#include <nlohmann/json.hpp>
#include <string>

namespace dambreak::service {

struct Problem {
  int status;
  std::string title, detail;
  std::string pointer = {};    // JSON pointer into the request body, if a body field is at fault
  std::string parameter = {};  // query or path parameter at fault
};

inline void send_problem(httplib::Response& res, const Problem& p, const std::string& instance = "") {
  nlohmann::json j{{"type", "about:blank"}, {"title", p.title}, {"status", p.status}, {"detail", p.detail}};
  if (!instance.empty()) j["instance"] = instance;
  if (!p.pointer.empty()) j["pointer"] = p.pointer, j["errors"] = {{{"pointer", p.pointer}, {"detail", p.detail}}};
  if (!p.parameter.empty()) j["parameter"] = p.parameter;
  res.status = p.status;
  // Paths and parameters echoed back may hold any bytes: invalid UTF-8 is replaced, not thrown.
  res.set_content(j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace), "application/problem+json");
}

// A JSON answer's bytes (compact; invalid UTF-8 replaced, not thrown), and the answer.
inline std::string json_text(const nlohmann::json& body) { return body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace); }
inline void send_json_text(httplib::Response& res, const std::string& text, int status = 200) {
  res.status = status;
  res.set_content(text, "application/json");
}
inline void send_json(httplib::Response& res, const nlohmann::json& body, int status = 200) { send_json_text(res, json_text(body), status); }

}  // namespace dambreak::service

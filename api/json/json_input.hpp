#pragma once
// JSON text from outside (request bodies, case files, query values) read with a nesting limit:
// nlohmann's DOM copies and prints recursively, so a body of 150,000 nested arrays overflows a
// thread's stack. A SAX pass counts the depth first; only text within the limit becomes a DOM.
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace dambreak::api {

// Deep enough for any case (the deepest field, /obstacles/0/slots/0/y_min, is 4 levels).
constexpr int kMaxJsonDepth = 64;

// Malformed JSON, a number outside the double range, or nesting over the limit; `byte` is the
// offset where the reader stopped (0 when unknown).
struct JsonInputError : std::runtime_error {
  JsonInputError(const std::string& what, std::size_t at) : std::runtime_error(what), byte(at) {}
  std::size_t byte;
};

nlohmann::json parse_json_input(const std::string& text, int max_depth = kMaxJsonDepth);

}  // namespace dambreak::api

#pragma once
// The files of api/presets/cases/, compiled in: a preset's name (its file's) and its text.
#include <string_view>
#include <vector>

namespace dambreak::api {

struct EmbeddedCase {
  std::string_view name;  // the file's name without .json
  std::string_view json;  // the file's text
};

const std::vector<EmbeddedCase>& embedded_cases();

}  // namespace dambreak::api

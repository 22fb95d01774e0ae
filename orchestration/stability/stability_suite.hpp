#pragma once
// The stiff and extreme cases of the stability sweep, as case JSON. Each case must either
// complete within its checks or be stopped by the guard with a precise reason.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace dambreak::orchestration {

enum class Expect { Completes, Stops, Either };

struct StabilityCase {
  std::string group, name;  // e.g. "sound speed", "c0 = 10 sqrt(gH)"
  nlohmann::json case_json;
  Expect expect = Expect::Either;
  bool fast = false;        // in the quick subset the default test suite runs
};

// The whole sweep, or only its quick subset.
std::vector<StabilityCase> stability_suite(bool fast_only);
const char* expect_name(Expect e);

}  // namespace dambreak::orchestration

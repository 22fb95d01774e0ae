// The quick subset of the stability sweep (the whole sweep: `dambreak stability`): every case
// completes within its checks or is stopped by the guard with a reason; none loses a particle;
// energy never grows (fixed walls do no work on the fluid).
#include <gtest/gtest.h>

#include "orchestration/stability/stability_report.hpp"

namespace dambreak {
namespace orchestration {
void PrintTo(const StabilityCase& c, std::ostream* os) { *os << c.group << ": " << c.name; }
}  // namespace orchestration
namespace {

class QuickStability : public ::testing::TestWithParam<orchestration::StabilityCase> {};

TEST_P(QuickStability, CompletesOrStopsWithAReason) {
  const orchestration::StabilityCase& sc = GetParam();
  const orchestration::StabilityRow row = orchestration::run_stability_case(sc);
  EXPECT_TRUE(row.as_expected) << sc.name << ": expected " << row.expected << ", got " << row.status << " " << row.reason;
  EXPECT_EQ(row.lost, 0u) << row.reason;
  if (row.status == "completed") {
    EXPECT_TRUE(row.reason.empty());
    // Internal (acoustic) energy exchanges a little with the mechanical part: 0.2 % of E0 at most.
    EXPECT_LT(row.energy_growth, 0.002) << sc.name;
  } else {
    EXPECT_EQ(row.status, "failed");
    EXPECT_NE(row.reason.find("(step "), std::string::npos) << row.reason;  // says when
  }
}

INSTANTIATE_TEST_SUITE_P(Sweep, QuickStability, ::testing::ValuesIn(orchestration::stability_suite(true)),
                         [](const ::testing::TestParamInfo<orchestration::StabilityCase>& info) {
                           std::string n = info.param.group + "_" + std::to_string(info.index);
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

}  // namespace
}  // namespace dambreak

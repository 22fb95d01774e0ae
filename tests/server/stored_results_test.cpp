// Results stored in parts: the frames apart, each once, and the rest; read back as one document.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "server/service/stored_results.hpp"

namespace dambreak::test {
namespace {

using nlohmann::json;

TEST(StoredResults, TheRestCountsTheFramesAndReadingPutsThemBack) {
  const json results{{"status", "running"}, {"front", {{"t", {0.1, 0.2}}}}, {"frames", {{{"t", 0.1}}, {{"t", 0.2}}, {{"t", 0.3}}}}};
  EXPECT_EQ(service::frames_of(results).size(), 3u);
  const json rest = json::parse(service::results_without_frames(results));
  EXPECT_FALSE(rest.contains("frames"));
  EXPECT_EQ(rest["front"], results["front"]);
  EXPECT_EQ(service::frames_kept_apart(rest), 3u);
  std::vector<json> frames(service::frames_of(results).begin(), service::frames_of(results).end());
  EXPECT_EQ(service::results_with_frames(rest, frames), results);  // the same document, every member
}

TEST(StoredResults, ResultsWithoutFramesOrNoneYetPassThrough) {
  const json plain{{"status", "successful"}, {"stats", {{"steps", 10}}}};
  EXPECT_TRUE(service::frames_of(plain).empty());
  const json rest = json::parse(service::results_without_frames(plain));
  EXPECT_EQ(service::frames_kept_apart(rest), 0u);
  EXPECT_EQ(service::results_with_frames(rest, {}), plain);
  EXPECT_EQ(service::results_without_frames(json()), "null");
  EXPECT_EQ(service::results_with_frames(json(), {}), json());
  EXPECT_EQ(service::results_with_frames(json::parse(service::results_without_frames(json::object())), {}), json::object());
}

}  // namespace
}  // namespace dambreak::test

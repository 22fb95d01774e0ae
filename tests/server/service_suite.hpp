#pragma once
// What the service suites share: the stores they run on (the file store, and PostgreSQL shared
// by servers), a small case with every output, and submitting it.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <condition_variable>
#include <cstring>
#include <fstream>
#include <mutex>
#include <regex>
#include <sstream>
#include <tuple>

#include "api/json/case_json.hpp"
#include "api/presets/presets.hpp"
#include "api/render/gif_animation.hpp"
#include "api/render/png_image.hpp"
#include "engine/parallel/threads.hpp"
#include "engine/cost/case_cost.hpp"
#include "support/postgres_cluster.hpp"
#include "server/service/elastic_thread_pool.hpp"
#include "support/service_fixture.hpp"

namespace dambreak::test {

using nlohmann::json;

// The API suite runs once on each store: the file store, and PostgreSQL shared by servers
// (skipped, saying why, where PostgreSQL's server is not installed).
class Service : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (GetParam() != "postgresql" || test_cluster().available()) return;
    if (test_cluster().not_installed()) GTEST_SKIP() << "PostgreSQL store not tested: " << test_cluster().why_not();
    FAIL() << test_cluster().why_not();
  }
  TestStore store(const std::string& name) const {
    const auto dir = fresh_dir(name + "-" + GetParam());
    if (GetParam() == "files") return dir;
    return {dir, test_cluster().database(name)};
  }
};

// A small paper case with every output, about 1 s of work.
inline json small_paper_case(double end = 0.3) {
  return {{"preset", "paper-obstacle-solid"}, {"set", {{"resolution.dx", 0.02}, {"time.end", end}, {"outputs.frames.times", {0.1, 0.2}}}}};
}

inline std::string submit(httplib::Client& c, const json& body) {
  auto r = c.Post("/jobs", body.dump(), "application/json");
  EXPECT_EQ(r->status, 201) << r->body;
  EXPECT_EQ(r->get_header_value("Location"), "/jobs/" + body_of(r)["jobID"].get<std::string>());
  return body_of(r)["jobID"];
}

}  // namespace dambreak::test

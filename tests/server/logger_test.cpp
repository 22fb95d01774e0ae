// The service's log lines: text for a person, or one JSON object a line (--log-format json) whose
// fields a log collector reads, read back here by nlohmann's parser.
#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>

#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "server/service/job_events.hpp"
#include "server/service/logger.hpp"

namespace dambreak::test {
namespace {

using nlohmann::json;
using service::LogEvent;
using service::LogFormat;

struct Captured {
  std::ostringstream out;
  service::Logger log;
  Captured(LogFormat format) : log(service::logger_into(std::make_shared<spdlog::sinks::ostream_sink_mt>(out), "test", format, "box-7")) {}
  std::vector<std::string> lines() const {
    std::vector<std::string> v;
    std::istringstream in(out.str());
    for (std::string line; std::getline(in, line);) v.push_back(line);
    return v;
  }
};

TEST(JsonLogs, AnEventIsOneObjectALineWithItsFieldsServerAndTime) {
  Captured c(LogFormat::Json);
  service::log_job(c.log, spdlog::level::info, "job-000001", "successful", "job job-000001 successful", {{"steps", 120}, {"seconds", 1.5}});
  c.log->warn("a sentence with \"quotes\",\nnew lines and \xff bytes");
  LogEvent("request").with("method", "GET").with("status", 200).with("ms", 0.25).write(c.log, spdlog::level::info, "GET /health -> 200");
  const auto lines = c.lines();
  ASSERT_EQ(lines.size(), 3u) << c.out.str();
  const json job = json::parse(lines[0]);
  EXPECT_EQ(job["event"], "job");
  EXPECT_EQ(job["job"], "job-000001");
  EXPECT_EQ(job["status"], "successful");
  EXPECT_EQ(job["steps"], 120);
  EXPECT_EQ(job["seconds"], 1.5);
  EXPECT_EQ(job["server"], "box-7");
  EXPECT_EQ(job["logger"], "test");
  EXPECT_EQ(job["level"], "info");
  EXPECT_EQ(job["message"], "job job-000001 successful");
  EXPECT_TRUE(std::regex_match(job["time"].get<std::string>(), std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}Z)"))) << job["time"];
  const json plain = json::parse(lines[1]);  // a line without fields is an object too
  EXPECT_EQ(plain["level"], "warning");
  EXPECT_EQ(plain["message"].get<std::string>().rfind("a sentence with \"quotes\",\nnew lines and ", 0), 0u);
  EXPECT_FALSE(plain.contains("event"));
  const json request = json::parse(lines[2]);
  EXPECT_EQ(request["event"], "request");
  EXPECT_EQ(request["status"], 200);
  EXPECT_EQ(request["ms"], 0.25);
}

TEST(TextLogs, ShowTheSentenceAloneAsBefore) {
  Captured c(LogFormat::Text);
  service::log_job(c.log, spdlog::level::info, "job-000001", "running", "job job-000001 running", {{"attempt", 1}});
  c.log->info("restored {} jobs", 3);
  const auto lines = c.lines();
  ASSERT_EQ(lines.size(), 2u) << c.out.str();
  EXPECT_TRUE(std::regex_match(lines[0], std::regex(R"(\[\d{4}-\d\d-\d\d \d\d:\d\d:\d\d\.\d{3}\] \[test\] \[info\] job job-000001 running)"))) << lines[0];
  EXPECT_NE(lines[1].find("] restored 3 jobs"), std::string::npos) << lines[1];
  EXPECT_EQ(c.out.str().find('\x1e'), std::string::npos);
}

TEST(LogFormat, IsNamedTextOrJson) {
  EXPECT_EQ(service::log_format_named("json"), LogFormat::Json);
  EXPECT_EQ(service::log_format_named("text"), LogFormat::Text);
  EXPECT_THROW(service::log_format_named("xml"), std::invalid_argument);
}

}  // namespace
}  // namespace dambreak::test

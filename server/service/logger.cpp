#include "server/service/logger.hpp"

#include <spdlog/pattern_formatter.h>
#include <spdlog/sinks/stdout_color_sinks.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <stdexcept>

namespace dambreak::service {

namespace {

using nlohmann::json;

// A message with fields travels through spdlog as FIELDS_START, the fields' JSON, TEXT_START and
// the sentence, so that each sink's formatter picks what it shows.
constexpr char kFieldsStart = '\x1e', kTextStart = '\x1f';

struct Parts {
  std::string_view fields, text;  // fields: a JSON object, or empty
};

Parts parts_of(const spdlog::details::log_msg& msg) {
  const std::string_view payload(msg.payload.data(), msg.payload.size());
  if (payload.empty() || payload.front() != kFieldsStart) return {{}, payload};
  const std::size_t split = payload.find(kTextStart);
  if (split == std::string_view::npos) return {{}, payload.substr(1)};
  return {payload.substr(1, split - 1), payload.substr(split + 1)};
}

std::string json_string(std::string_view text) { return json(std::string(text)).dump(-1, ' ', false, json::error_handler_t::replace); }

void append(spdlog::memory_buf_t& dest, std::string_view s) { dest.append(s.data(), s.data() + s.size()); }

// %* in a text pattern: the sentence alone.
class SentenceFlag final : public spdlog::custom_flag_formatter {
 public:
  void format(const spdlog::details::log_msg& msg, const std::tm&, spdlog::memory_buf_t& dest) override { append(dest, parts_of(msg).text); }
  std::unique_ptr<custom_flag_formatter> clone() const override { return std::make_unique<SentenceFlag>(); }
};

class JsonLines final : public spdlog::formatter {
 public:
  explicit JsonLines(std::string server) : server_(std::move(server)) {}
  void format(const spdlog::details::log_msg& msg, spdlog::memory_buf_t& dest) override {
    const auto since_epoch = msg.time.time_since_epoch();
    const std::time_t seconds = std::chrono::duration_cast<std::chrono::seconds>(since_epoch).count();
    const auto millis = std::chrono::duration_cast<std::chrono::milliseconds>(since_epoch).count() % 1000;
    std::tm utc{};
    gmtime_r(&seconds, &utc);
    char time[80];  // room for any int the fields could hold, as -Wformat-truncation asks
    std::snprintf(time, sizeof time, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", utc.tm_year + 1900, utc.tm_mon + 1, utc.tm_mday, utc.tm_hour,
                  utc.tm_min, utc.tm_sec, static_cast<int>(millis));
    const Parts p = parts_of(msg);
    const auto level = spdlog::level::to_string_view(msg.level);
    append(dest, "{\"time\":\"");
    append(dest, time);
    append(dest, "\",\"level\":");
    append(dest, json_string(std::string_view(level.data(), level.size())));
    append(dest, ",\"logger\":");
    append(dest, json_string(std::string_view(msg.logger_name.data(), msg.logger_name.size())));
    if (!server_.empty()) append(dest, ",\"server\":" + json_string(server_));
    if (p.fields.size() > 2) {  // "{...}": its members, after the common ones
      append(dest, ",");
      append(dest, p.fields.substr(1, p.fields.size() - 2));
    }
    append(dest, ",\"message\":");
    append(dest, json_string(p.text));
    append(dest, "}\n");
  }
  std::unique_ptr<spdlog::formatter> clone() const override { return std::make_unique<JsonLines>(server_); }

 private:
  std::string server_;
};

}  // namespace

LogFormat log_format_named(const std::string& name) {
  if (name == "text") return LogFormat::Text;
  if (name == "json") return LogFormat::Json;
  throw std::invalid_argument("--log-format takes text or json, not '" + name + "'");
}

Logger console_logger(const std::string& name, LogFormat format, const std::string& server) {
  return logger_into(std::make_shared<spdlog::sinks::stdout_color_sink_mt>(), name, format, server);
}

Logger logger_into(spdlog::sink_ptr sink, const std::string& name, LogFormat format, const std::string& server) {
  if (format == LogFormat::Json) {
    sink->set_formatter(std::make_unique<JsonLines>(server));
  } else {
    auto text = std::make_unique<spdlog::pattern_formatter>();
    text->add_flag<SentenceFlag>('*').set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%n] [%^%l%$] %*");  // spdlog's default, %v's sentence
    sink->set_formatter(std::move(text));
  }
  return std::make_shared<spdlog::logger>(name, std::move(sink));
}

LogEvent::LogEvent(std::string_view kind) : fields_{{"event", std::string(kind)}} {}

LogEvent& LogEvent::with(std::string_view key, json value) {
  fields_[std::string(key)] = std::move(value);
  return *this;
}

void LogEvent::write(const Logger& log, spdlog::level::level_enum level, std::string_view text) const {
  if (!log->should_log(level)) return;
  std::string payload(1, kFieldsStart);
  payload += fields_.dump(-1, ' ', false, json::error_handler_t::replace);
  payload += kTextStart;
  payload += text;
  log->log(level, "{}", payload);
}

}  // namespace dambreak::service

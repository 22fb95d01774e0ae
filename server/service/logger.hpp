#pragma once
// The service's log, passed to the parts that write to it rather than taken from spdlog's
// global registry: no hidden singleton, and no registry built lazily by whichever thread logs
// first (ThreadSanitizer cannot see the uninstrumented library's guard and flags it).
//
// Lines are text for a person (as the service always wrote) or, with --log-format json, one JSON
// object a line for a log collector: time, level, logger, server, the event's fields and the text.
// Events with fields (a request, a job's change of state, a store error) are written with LogEvent.
#include <spdlog/logger.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace dambreak::service {

using Logger = std::shared_ptr<spdlog::logger>;

enum class LogFormat { Text, Json };
LogFormat log_format_named(const std::string& name);  // "text" or "json"; std::invalid_argument else

// Lines on stdout, safe to share between threads: coloured text, or JSON lines naming `server`.
Logger console_logger(const std::string& name = "dambreak", LogFormat format = LogFormat::Text, const std::string& server = "");
// The same lines into any sink (the tests read them back).
Logger logger_into(spdlog::sink_ptr sink, const std::string& name, LogFormat format, const std::string& server);

// One event: its kind ("request", "job", "store"), its fields, and the sentence a person reads.
// Text lines show the sentence; JSON lines carry the fields as well.
class LogEvent {
 public:
  explicit LogEvent(std::string_view kind);
  LogEvent& with(std::string_view key, nlohmann::json value);
  void write(const Logger& log, spdlog::level::level_enum level, std::string_view text) const;

 private:
  nlohmann::json fields_;
};

}  // namespace dambreak::service

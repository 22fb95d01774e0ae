#include "server/service/logger.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>

namespace dambreak::service {

Logger console_logger(const std::string& name) {
  return std::make_shared<spdlog::logger>(name, std::make_shared<spdlog::sinks::stdout_color_sink_mt>());
}

}  // namespace dambreak::service

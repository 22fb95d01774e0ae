#pragma once
// The service's log, passed to the parts that write to it rather than taken from spdlog's
// global registry: no hidden singleton, and no registry built lazily by whichever thread logs
// first (ThreadSanitizer cannot see the uninstrumented library's guard and flags it).
#include <spdlog/logger.h>

#include <memory>
#include <string>

namespace dambreak::service {

using Logger = std::shared_ptr<spdlog::logger>;

// Coloured lines on stdout (as the service always wrote), safe to share between threads.
Logger console_logger(const std::string& name = "dambreak");

}  // namespace dambreak::service

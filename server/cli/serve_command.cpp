#include <stdexcept>

#include "server/cli/commands.hpp"

namespace dambreak::cli {

int serve_command(const Args&) { throw std::runtime_error("serve: not built yet"); }

}  // namespace dambreak::cli

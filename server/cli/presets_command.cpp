#include <iostream>
#include <stdexcept>

#include "api/presets/presets.hpp"
#include "server/cli/commands.hpp"

namespace dambreak::cli {

int presets_command(const Args& args) {
  if (args.size() > 1) throw std::invalid_argument("usage: dambreak presets [NAME]");
  if (args.empty()) {
    for (const auto& name : api::preset_names()) std::cout << name << "\n";
    return 0;
  }
  std::cout << api::preset(args.front()).dump(2) << "\n";
  return 0;
}

}  // namespace dambreak::cli

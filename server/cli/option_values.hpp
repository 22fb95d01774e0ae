#pragma once
// Command-line values read whole and strictly: "12x", "" or "1e999" are refused with the option's
// name, never read as a prefix or clamped.
#include <string>

namespace dambreak::cli {

double number_option(const std::string& option, const std::string& value, double lo, double hi);
int integer_option(const std::string& option, const std::string& value, int lo, int hi);

}  // namespace dambreak::cli

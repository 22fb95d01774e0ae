#include "server/cli/option_values.hpp"
#include "engine/text/printf_string.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace dambreak::cli {

namespace {
std::string bound(double v) {
  return printf_string("%.6g", v);
}
}  // namespace

double number_option(const std::string& option, const std::string& value, double lo, double hi) {
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(x) || x < lo || x > hi)
    throw std::invalid_argument(option + " must be a number" + (std::isfinite(lo) || std::isfinite(hi) ? " in [" + bound(lo) + ", " + bound(hi) + "]" : "") +
                                ", not '" + value + "'");
  return x;
}

int integer_option(const std::string& option, const std::string& value, int lo, int hi) {
  double x = NAN;
  try {
    x = number_option(option, value, lo, hi);
  } catch (const std::invalid_argument&) {  // said below, as an integer
  }
  if (!(x == std::floor(x)))
    throw std::invalid_argument(option + " must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], not '" + value + "'");
  return static_cast<int>(x);
}

}  // namespace dambreak::cli

#pragma once
// printf into a std::string of whatever length it needs: the one number formatter of the project
// (messages, tables, SVG, CSV headers), so that no caller sizes a buffer of its own.
#include <string>

namespace dambreak {

[[gnu::format(printf, 1, 2)]] std::string printf_string(const char* format, ...);

// The shortest text that reads back as the same double (std::to_chars): CSV and metrics values.
std::string shortest_text(double v);

}  // namespace dambreak

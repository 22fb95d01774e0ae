#include "server/service/request_arrival.hpp"

#include <cctype>
#include <charconv>

namespace dambreak::service {

namespace {

bool same_name(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

}  // namespace

Arrival arrival(std::string_view bytes, std::size_t head_limit, std::size_t body_limit) {
  const std::size_t end = bytes.find("\r\n\r\n");
  if (end == std::string_view::npos) return bytes.size() > head_limit ? Arrival::Complete : Arrival::Partial;
  const std::string_view head = bytes.substr(0, end + 2);  // each header line ends with CRLF
  std::size_t length = 0;
  for (std::size_t at = head.find("\r\n"); at != std::string_view::npos && at + 2 < head.size();) {
    const std::size_t next = head.find("\r\n", at + 2);
    const std::string_view line = head.substr(at + 2, next - at - 2);
    at = next;
    const std::size_t colon = line.find(':');
    if (colon == std::string_view::npos) continue;
    const std::string_view name = line.substr(0, colon), value = trimmed(line.substr(colon + 1));
    if (same_name(name, "transfer-encoding")) return Arrival::Head;  // chunked: its length is unknown here
    if (same_name(name, "content-length")) {
      const auto [p, ec] = std::from_chars(value.data(), value.data() + value.size(), length);
      if (ec != std::errc() || p != value.data() + value.size()) return Arrival::Complete;  // the parser refuses it
    }
  }
  if (length > body_limit) return Arrival::Head;
  return bytes.size() - (end + 4) >= length ? Arrival::Complete : Arrival::Partial;
}

}  // namespace dambreak::service

#pragma once
// Bearer tokens (RFC 6750) guarding a server reachable from other machines. Compared in time
// that does not depend on how much of a guess is right, so a client cannot find a token byte
// by byte from response times.
#include <filesystem>
#include <string>
#include <vector>

namespace dambreak::service {

class BearerTokens {
 public:
  static constexpr std::size_t kMinLength = 16;

  BearerTokens() = default;  // none: every request is served
  // Throws std::invalid_argument for a token shorter than kMinLength or holding spaces.
  explicit BearerTokens(std::vector<std::string> tokens);
  // One token a line; blank lines and lines starting with '#' are skipped. Throws
  // std::invalid_argument naming the file when it cannot be read or holds no token.
  static BearerTokens from_file(const std::filesystem::path& file);

  bool empty() const { return tokens_.empty(); }
  std::size_t size() const { return tokens_.size(); }
  // Whether an Authorization header value ("Bearer TOKEN") carries one of the tokens.
  bool accepts(const std::string& authorization) const;

 private:
  std::vector<std::string> tokens_;
};

// Whether a --host value only listens on this machine (127.0.0.0/8, ::1, localhost).
bool is_loopback_host(const std::string& host);

}  // namespace dambreak::service

#include "server/service/bearer_tokens.hpp"

#include <arpa/inet.h>

#include <cctype>
#include <fstream>
#include <stdexcept>

namespace dambreak::service {

namespace {

// Equal in time that depends only on the stored token's length, not on where a guess differs.
bool equal_in_constant_time(const std::string& guess, const std::string& token) {
  unsigned char diff = guess.size() == token.size() ? 0 : 1;
  for (std::size_t i = 0; i < token.size(); ++i)
    diff |= static_cast<unsigned char>((i < guess.size() ? guess[i] : 0) ^ token[i]);
  return diff == 0;
}

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

}  // namespace

BearerTokens::BearerTokens(std::vector<std::string> tokens) : tokens_(std::move(tokens)) {
  for (std::size_t i = 0; i < tokens_.size(); ++i) {
    if (tokens_[i].size() < kMinLength)
      throw std::invalid_argument("token " + std::to_string(i + 1) + " is shorter than " + std::to_string(kMinLength) + " characters");
    if (tokens_[i].find_first_of(" \t") != std::string::npos)
      throw std::invalid_argument("token " + std::to_string(i + 1) + " holds a space");
  }
}

BearerTokens BearerTokens::from_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::invalid_argument("cannot read token file '" + file.string() + "'");
  std::vector<std::string> tokens;
  for (std::string line; std::getline(in, line);) {
    line = trimmed(line);
    if (!line.empty() && line[0] != '#') tokens.push_back(line);
  }
  if (tokens.empty()) throw std::invalid_argument("token file '" + file.string() + "' holds no token");
  try {
    return BearerTokens(std::move(tokens));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("token file '" + file.string() + "': " + e.what());
  }
}

bool BearerTokens::accepts(const std::string& authorization) const {
  static const std::string scheme = "Bearer ";
  if (authorization.size() <= scheme.size()) return false;
  for (std::size_t i = 0; i < scheme.size(); ++i)  // the scheme is case-insensitive (RFC 9110)
    if (std::tolower(static_cast<unsigned char>(authorization[i])) != std::tolower(static_cast<unsigned char>(scheme[i]))) return false;
  const std::string guess = trimmed(authorization.substr(scheme.size()));
  bool any = false;
  for (const auto& t : tokens_) any |= equal_in_constant_time(guess, t);  // every token, no early exit
  return any;
}

bool is_loopback_host(const std::string& host) {
  if (host == "localhost" || host == "::1") return true;
  in_addr v4{};  // an IPv4 literal in 127.0.0.0/8; names other than localhost are not trusted
  return inet_pton(AF_INET, host.c_str(), &v4) == 1 && (ntohl(v4.s_addr) >> 24) == 127;
}

}  // namespace dambreak::service

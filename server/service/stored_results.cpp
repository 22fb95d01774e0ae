#include "server/service/stored_results.hpp"

namespace dambreak::service {

namespace {
constexpr const char* kFrames = "frames";
constexpr const char* kKeptApart = "frames_kept_apart";  // in the stored rest only; never served
}  // namespace

const nlohmann::json& frames_of(const nlohmann::json& results) {
  static const nlohmann::json none = nlohmann::json::array();
  const auto it = results.find(kFrames);
  return it != results.end() && it->is_array() ? *it : none;
}

std::string results_without_frames(const nlohmann::json& results) {
  if (!results.is_object()) return results.dump();  // none yet (null)
  // Written member by member, so that the frames are not copied to be left out.
  std::string out = "{";
  for (const auto& [key, value] : results.items()) {
    if (key == kFrames) continue;
    if (out.size() > 1) out += ',';
    out += nlohmann::json(key).dump() + ':' + value.dump();
  }
  if (out.size() > 1) out += ',';
  return out + '"' + kKeptApart + "\":" + std::to_string(frames_of(results).size()) + '}';
}

std::size_t frames_kept_apart(const nlohmann::json& stored_rest) {
  const auto it = stored_rest.find(kKeptApart);
  return it != stored_rest.end() && it->is_number_unsigned() ? it->get<std::size_t>() : 0;
}

nlohmann::json results_with_frames(nlohmann::json stored_rest, std::vector<nlohmann::json> frames) {
  if (!stored_rest.is_object()) return stored_rest;
  const bool had_frames = frames_kept_apart(stored_rest) > 0;
  stored_rest.erase(kKeptApart);
  if (had_frames) stored_rest[kFrames] = nlohmann::json(std::move(frames));
  return stored_rest;
}

}  // namespace dambreak::service

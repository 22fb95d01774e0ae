#pragma once
// How a job's results are stored while it runs: each frame once, when it is first seen (a file or
// a row of its own), and the rest of the results rewritten with each snapshot. Written whole, a
// job of a few hundred frames wrote all of them again with every snapshot (issue 36).
// The stored rest names how many frames are kept apart; reading puts them back, so that every
// reader sees the results document as the run made it.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace dambreak::service {

// The results' frames (an empty array when they have none).
const nlohmann::json& frames_of(const nlohmann::json& results);

// The results less their frames, as text, with the count of frames kept apart.
std::string results_without_frames(const nlohmann::json& results);

// How many frames a stored rest keeps apart (0 when none).
std::size_t frames_kept_apart(const nlohmann::json& stored_rest);

// The results document again: the stored rest with its frames (frames[k] the k-th) put back.
nlohmann::json results_with_frames(nlohmann::json stored_rest, std::vector<nlohmann::json> frames);

}  // namespace dambreak::service

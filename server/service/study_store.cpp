#include "server/service/study_store.hpp"

#include <spdlog/logger.h>

#include <algorithm>
#include <cstdio>
#include <fstream>

#include "server/service/job_store.hpp"

namespace dambreak::service {

std::string study_id(long number) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "study-%06ld", number);
  return buf;
}

FileStudyStore::FileStudyStore(const std::filesystem::path& data_dir, Logger log) : dir_(data_dir / "studies"), log_(std::move(log)) {
  std::filesystem::create_directories(dir_);
  for (const auto& entry : std::filesystem::directory_iterator(dir_)) {
    long number = 0;
    if (std::sscanf(entry.path().filename().c_str(), "study-%ld.json", &number) == 1) next_number_ = std::max(next_number_, number + 1);
  }
}

std::string FileStudyStore::next_id() { return study_id(next_number_++); }

void FileStudyStore::save(const std::string& id, const nlohmann::json& study) { write_atomically(dir_ / (id + ".json"), study.dump()); }

std::optional<nlohmann::json> FileStudyStore::load(const std::string& id) const {
  std::ifstream in(dir_ / (id + ".json"));
  if (!in) return std::nullopt;
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded()) return std::nullopt;
  return j;
}

std::vector<nlohmann::json> FileStudyStore::load_all() const {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir_))
    if (entry.path().extension() == ".json") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  std::vector<nlohmann::json> out;
  for (const auto& f : files) {
    std::ifstream in(f);
    nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded() || !j.is_object()) {
      log_->warn("study file {} unreadable; skipped", f.string());
      continue;
    }
    out.push_back(std::move(j));
  }
  return out;
}

}  // namespace dambreak::service

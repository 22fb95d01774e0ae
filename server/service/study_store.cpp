#include "server/service/study_store.hpp"

#include <spdlog/logger.h>

#include <algorithm>

#include "server/service/job.hpp"
#include "server/service/job_store.hpp"

namespace dambreak::service {

std::string study_id(long number) { return numbered_id("study-", number); }

FileStudyStore::FileStudyStore(const std::filesystem::path& data_dir, Logger log) : dir_(data_dir / "studies"), log_(std::move(log)) {
  std::filesystem::create_directories(dir_);
  for (const auto& entry : std::filesystem::directory_iterator(dir_)) {
    long number = 0;
    if (std::sscanf(entry.path().filename().c_str(), "study-%ld.json", &number) == 1) next_number_ = std::max(next_number_, number + 1);
  }
}

std::string FileStudyStore::next_id() { return study_id(next_number_++); }

void FileStudyStore::remove(const std::string& id) {
  std::error_code ec;
  std::filesystem::remove(dir_ / (id + ".json"), ec);
  if (ec) throw std::runtime_error("cannot delete study " + id + ": " + ec.message());
}

void FileStudyStore::save(const std::string& id, const nlohmann::json& study) { write_atomically(dir_ / (id + ".json"), study.dump()); }

std::optional<nlohmann::json> FileStudyStore::load(const std::string& id) const {
  if (!is_numbered_id(id, "study-")) return std::nullopt;  // no other name is a file here ("../x", say)
  return read_json(dir_ / (id + ".json"));
}

std::vector<nlohmann::json> FileStudyStore::load_all() const {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir_))
    if (entry.path().extension() == ".json") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  std::vector<nlohmann::json> out;
  for (const auto& f : files) {
    auto j = read_json(f);
    if (!j || !j->is_object()) {
      log_->warn("study file {} unreadable; skipped", f.string());
      continue;
    }
    out.push_back(std::move(*j));
  }
  return out;
}

}  // namespace dambreak::service

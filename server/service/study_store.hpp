#pragma once
// Where the studies are kept, one JSON document each: files under <data>/studies/ for one
// server, or a table in the database the servers share (PgStudyStore), so that any of them
// answers any study.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "server/service/logger.hpp"

namespace dambreak::service {

class StudyStore {
 public:
  virtual ~StudyStore() = default;
  virtual std::string next_id() = 0;  // study-000001, never given twice among the servers sharing the store
  virtual void save(const std::string& id, const nlohmann::json& study) = 0;
  virtual std::optional<nlohmann::json> load(const std::string& id) const = 0;
  virtual std::vector<nlohmann::json> load_all() const = 0;  // oldest first
  virtual void remove(const std::string& id) = 0;              // nothing when there is none
  // Other servers write it too: a server reads a study again before each answer, and leaves
  // runs that a server's death interrupted to the job store's own attempts.
  virtual bool shared() const = 0;
};

class FileStudyStore final : public StudyStore {
 public:
  FileStudyStore(const std::filesystem::path& data_dir, Logger log);  // creates <data_dir>/studies
  std::string next_id() override;
  void save(const std::string& id, const nlohmann::json& study) override;
  std::optional<nlohmann::json> load(const std::string& id) const override;
  std::vector<nlohmann::json> load_all() const override;  // unreadable files are skipped with a warning
  void remove(const std::string& id) override;
  bool shared() const override { return false; }

 private:
  std::filesystem::path dir_;
  Logger log_;
  long next_number_ = 1;
};

std::string study_id(long number);  // study-000001

}  // namespace dambreak::service

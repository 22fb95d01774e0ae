#pragma once
// Keeps every job in the data directory as plain files, one folder per job:
//   jobs/<id>/case.json     the case as accepted
//   jobs/<id>/job.json      the status document
//   jobs/<id>/result.json   the results so far less their frames (rewritten while the job runs)
//   jobs/<id>/frames/<k>.json  frame k, written once (stored_results.hpp)
// Every write goes to a temporary file that is then renamed over the old one, so a reader or a
// restart after kill -9 sees either the old or the new file, never half of one.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "server/service/job.hpp"
#include "server/service/logger.hpp"

namespace dambreak::service {

struct StoredJob {
  JobRecord record;
  nlohmann::json case_json;
};

class JobStore {
 public:
  JobStore(std::filesystem::path data_dir, Logger log);
  void save_case(const std::string& id, const nlohmann::json& case_json) const;
  void save_record(const JobRecord& record) const;
  // The frames from frames_written on (then counted in it), and the rest of the results.
  void save_results(const std::string& id, const nlohmann::json& results, std::size_t& frames_written) const;
  // Before a run: an interrupted run's frames go, and its results become `empty` (nothing yet).
  void begin_run(const std::string& id, const nlohmann::json& empty) const;
  std::vector<StoredJob> load_all() const;  // in id order; unreadable folders are skipped with a warning
  std::optional<nlohmann::json> load_results(const std::string& id) const;  // frames put back
  void remove(const std::string& id) const;  // the job's folder and everything in it
  double bytes(const std::string& id) const;  // the sizes of its files (0 when it has none)
  const std::filesystem::path& root() const { return root_; }

 private:
  std::filesystem::path dir(const std::string& id) const { return root_ / "jobs" / id; }
  std::filesystem::path root_;
  Logger log_;
};

void write_atomically(const std::filesystem::path& file, const std::string& content);
// The JSON a file holds; nullopt when it is missing or does not parse.
std::optional<nlohmann::json> read_json(const std::filesystem::path& file);

}  // namespace dambreak::service

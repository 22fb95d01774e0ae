#include "server/service/job_store.hpp"

#include <spdlog/logger.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "server/service/stored_results.hpp"

namespace dambreak::service {

namespace fs = std::filesystem;

void write_atomically(const fs::path& file, const std::string& content) {
  const fs::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << content;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, file);
}

JobStore::JobStore(fs::path data_dir, Logger log) : root_(std::move(data_dir)), log_(std::move(log)) { fs::create_directories(root_ / "jobs"); }

void JobStore::save_case(const std::string& id, const nlohmann::json& case_json) const {
  fs::create_directories(dir(id));
  write_atomically(dir(id) / "case.json", case_json.dump(2));
}

void JobStore::save_record(const JobRecord& record) const { write_atomically(dir(record.id) / "job.json", record_json(record).dump(2)); }

void JobStore::save_results(const std::string& id, const nlohmann::json& results, std::size_t& frames_written) const {
  const nlohmann::json& frames = frames_of(results);
  if (frames_written < frames.size()) fs::create_directories(dir(id) / "frames");
  for (; frames_written < frames.size(); ++frames_written)  // before the rest that counts them
    write_atomically(dir(id) / "frames" / (std::to_string(frames_written) + ".json"), frames[frames_written].dump());
  write_atomically(dir(id) / "result.json", results_without_frames(results));
}

void JobStore::begin_run(const std::string& id, const nlohmann::json& empty) const {
  std::error_code ec;
  fs::remove_all(dir(id) / "frames", ec);
  write_atomically(dir(id) / "result.json", results_without_frames(empty));
}

std::optional<nlohmann::json> read_json(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded()) return std::nullopt;
  return j;
}

std::optional<nlohmann::json> JobStore::load_results(const std::string& id) const {
  auto rest = read_json(dir(id) / "result.json");
  if (!rest) return std::nullopt;
  std::vector<nlohmann::json> frames;
  for (std::size_t k = 0, n = frames_kept_apart(*rest); k < n; ++k) {
    auto frame = read_json(dir(id) / "frames" / (std::to_string(k) + ".json"));
    if (!frame) return std::nullopt;  // as an unreadable result.json is
    frames.push_back(std::move(*frame));
  }
  return results_with_frames(std::move(*rest), std::move(frames));
}

std::vector<StoredJob> JobStore::load_all() const {
  std::vector<StoredJob> jobs;
  std::vector<fs::path> dirs;
  for (const auto& entry : fs::directory_iterator(root_ / "jobs"))
    if (entry.is_directory()) dirs.push_back(entry.path());
  std::sort(dirs.begin(), dirs.end());
  for (const fs::path& d : dirs) {
    auto record = read_json(d / "job.json");
    auto case_json = read_json(d / "case.json");
    if (!record || !case_json) {
      log_->warn("skipping job folder {}: job.json or case.json unreadable", d.string());
      continue;
    }
    try {
      jobs.push_back({record_from_json(*record), *case_json});
    } catch (const std::exception& e) {
      log_->warn("skipping job folder {}: {}", d.string(), e.what());
    }
  }
  return jobs;
}

double JobStore::bytes(const std::string& id) const {
  double total = 0;
  std::error_code ec;  // a file renamed or deleted meanwhile is left out, not thrown about
  for (auto it = std::filesystem::recursive_directory_iterator(dir(id), ec); !ec && it != std::filesystem::recursive_directory_iterator();
       it.increment(ec)) {
    std::error_code size_ec;
    if (it->is_regular_file(size_ec)) {
      const auto size = it->file_size(size_ec);
      if (!size_ec) total += static_cast<double>(size);
    }
  }
  return total;
}

void JobStore::remove(const std::string& id) const {
  std::error_code ec;
  std::filesystem::remove_all(dir(id), ec);
  if (ec) throw std::runtime_error("cannot delete job folder " + dir(id).string() + ": " + ec.message());
}

}  // namespace dambreak::service

#pragma once
// Expiry of ended jobs and studies (--retain-seconds, --retain-bytes), so that a server run for
// months does not fill its disk. A job is deleted only once it has ended and no study still needs
// it; never one queued or running. With PostgreSQL the limits are the shared store's: each server
// applies them, and a job two servers both delete is deleted once.
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "server/service/job_manager.hpp"
#include "server/service/logger.hpp"
#include "server/service/study_manager.hpp"

namespace dambreak::service {

struct RetentionPolicy {
  double max_age_seconds = 0;  // ended jobs and studies older than this go; 0: kept whatever their age
  double max_bytes = 0;        // the oldest ended jobs go while the jobs take more; 0: no limit
  bool active() const { return max_age_seconds > 0 || max_bytes > 0; }
};

// The ended jobs to delete, those that ended first first: every one older than max_age, then the
// oldest while the store's jobs take more than max_bytes. `needed` ones are kept whatever their age.
std::vector<std::string> jobs_to_expire(const RetentionPolicy& policy, const StoreUse& use, std::chrono::system_clock::time_point now,
                                        const std::set<std::string>& needed);

class Retention {
 public:
  // Sweeps every `every` on a thread of its own, from construction to destruction, and with a
  // byte limit also as soon as a run ends, so that the store overshoots it by little.
  Retention(RetentionPolicy policy, JobManager& jobs, StudyManager& studies, Logger log, std::chrono::milliseconds every = std::chrono::seconds(1));
  ~Retention();
  Retention(const Retention&) = delete;
  Retention& operator=(const Retention&) = delete;

  struct Sweep {
    std::size_t jobs = 0, studies = 0;  // deleted
    double bytes_before = 0, bytes_after = 0;  // the jobs' bytes (after: less what was deleted)
  };
  Sweep sweep();  // one pass, now (the thread's, or a test's)

 private:
  const RetentionPolicy policy_;
  JobManager& jobs_;
  StudyManager& studies_;
  Logger log_;
  const std::chrono::milliseconds every_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false, due_ = false;  // due_: a run ended, and the bytes may be over
  int observer_ = 0;
  std::mutex sweeping_;  // one sweep at a time
  std::thread thread_;
};

}  // namespace dambreak::service

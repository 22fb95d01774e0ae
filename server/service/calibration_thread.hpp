#pragma once
// Runs a study's cost-model calibrations one at a time on a thread of its own, created with the
// server (at the workers' priority). HTTP threads run at nice 19 so that polling never slows the
// physics; a calibration run there, beside busy workers, was starved (measured:
// docs/performance.md). One at a time also bounds what concurrent study requests can take from
// the workers.
#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <mutex>
#include <thread>

#include "orchestration/study/study_plan.hpp"

namespace dambreak::service {

class CalibrationThread {
 public:
  explicit CalibrationThread(orchestration::ThroughputMeter meter);
  ~CalibrationThread();
  CalibrationThread(const CalibrationThread&) = delete;
  CalibrationThread& operator=(const CalibrationThread&) = delete;
  // Runs the meter on the calibration thread and waits for it; rethrows what the meter threw.
  orchestration::Throughput measure(const nlohmann::json& case_json);

 private:
  void loop();
  orchestration::ThroughputMeter meter_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::packaged_task<orchestration::Throughput()>> tasks_;
  bool stopping_ = false;
  std::thread thread_;  // last: started once everything it reads exists
};

}  // namespace dambreak::service

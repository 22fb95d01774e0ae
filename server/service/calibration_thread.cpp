#include "server/service/calibration_thread.hpp"

namespace dambreak::service {

CalibrationThread::CalibrationThread(orchestration::ThroughputMeter meter) : meter_(std::move(meter)), thread_([this] { loop(); }) {}

CalibrationThread::~CalibrationThread() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

orchestration::Throughput CalibrationThread::measure(const nlohmann::json& case_json) {
  std::packaged_task<orchestration::Throughput()> task([this, &case_json] { return meter_(case_json); });
  auto result = task.get_future();
  {
    std::lock_guard lock(mutex_);
    tasks_.push_back(std::move(task));
  }
  wake_.notify_one();
  return result.get();
}

void CalibrationThread::loop() {
  for (;;) {
    std::packaged_task<orchestration::Throughput()> task;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !tasks_.empty(); });
      if (tasks_.empty()) return;  // stopping, nothing left to answer
      task = std::move(tasks_.front());
      tasks_.pop_front();
    }
    task();  // an exception is kept in the future for measure() to rethrow
  }
}

}  // namespace dambreak::service

#include "server/service/elastic_thread_pool.hpp"

#include <stdexcept>
#include <string>
#include <system_error>

namespace dambreak::service {

ElasticThreadPool::ElasticThreadPool(std::size_t floor, std::size_t limit, std::chrono::milliseconds linger)
    : floor_(floor), limit_(limit), linger_(linger) {
  if (floor < 1 || limit < floor)
    throw std::invalid_argument("a thread pool needs 1 <= floor <= limit, not floor " + std::to_string(floor) + ", limit " +
                                std::to_string(limit));
  try {
    std::lock_guard lock(mutex_);
    while (running_.size() < floor_) start_thread();
  } catch (...) {
    shutdown();  // joins the threads started before the failure
    throw;
  }
}

ElasticThreadPool::~ElasticThreadPool() { shutdown(); }

void ElasticThreadPool::start_thread() {
  running_.emplace_back();
  const auto self = std::prev(running_.end());
  // The thread takes mutex_ before it reads its node, so it sees it assigned.
  *self = std::thread([this, self] { work(self); });
}

void ElasticThreadPool::enqueue(std::function<void()> fn) {
  std::list<std::thread> ended;
  {
    std::lock_guard lock(mutex_);
    tasks_.push_back(std::move(fn));
    if (tasks_.size() > idle_ && running_.size() < limit_ && !stopping_) {
      try {
        start_thread();
      } catch (const std::system_error&) {  // out of threads: a running one takes the task later
        running_.pop_back();
      }
    }
    ended.splice(ended.end(), ended_);
  }
  wake_.notify_one();
  for (std::thread& t : ended) t.join();
}

void ElasticThreadPool::work(std::list<std::thread>::iterator self) {
  std::unique_lock lock(mutex_);
  for (;;) {
    ++idle_;
    const bool woken = wake_.wait_for(lock, linger_, [&] { return stopping_ || !tasks_.empty(); });
    --idle_;
    if (!tasks_.empty()) {
      std::function<void()> task = std::move(tasks_.front());
      tasks_.pop_front();
      lock.unlock();
      task();
      lock.lock();
    } else if (stopping_) {
      return;
    } else if (!woken && running_.size() > floor_) {
      ended_.splice(ended_.end(), running_, self);  // joined by the next enqueue or by shutdown
      return;
    }
  }
}

void ElasticThreadPool::shutdown() {
  std::list<std::thread> all;
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;  // from here on no thread moves its own node
    all.splice(all.end(), running_);
    all.splice(all.end(), ended_);
  }
  wake_.notify_all();
  for (std::thread& t : all)
    if (t.joinable()) t.join();
}

std::size_t ElasticThreadPool::threads() const {
  std::lock_guard lock(mutex_);
  return running_.size();
}

}  // namespace dambreak::service

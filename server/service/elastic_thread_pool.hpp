#pragma once
// The HTTP server's threads. cpp-httplib runs each connection on one pool thread from its first
// byte to its close, keep-alive included, so a fixed pool of 32 was held by 32 connections that
// sent nothing: with 40 such connections open, GET /health waited until one of them reached the
// keep-alive timeout (measured: docs/service.md).
// This pool starts a thread whenever a connection finds none idle, up to a high limit, and lets
// the threads above its floor end after a while without work.
#include <httplib.h>

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <list>
#include <mutex>
#include <thread>

namespace dambreak::service {

class ElasticThreadPool final : public httplib::TaskQueue {
 public:
  // floor threads always, at most limit (1 <= floor <= limit, else std::invalid_argument); those
  // above the floor end after linger without a task.
  ElasticThreadPool(std::size_t floor, std::size_t limit, std::chrono::milliseconds linger = std::chrono::seconds(30));
  ~ElasticThreadPool() override;
  ElasticThreadPool(const ElasticThreadPool&) = delete;
  ElasticThreadPool& operator=(const ElasticThreadPool&) = delete;

  // Never throws: when no thread can be started the task waits for a running one.
  void enqueue(std::function<void()> fn) override;
  // Runs the tasks still queued, then joins every thread.
  void shutdown() override;
  std::size_t threads() const;  // alive now

 private:
  void start_thread();  // with mutex_ held
  void work(std::list<std::thread>::iterator self);

  const std::size_t floor_, limit_;
  const std::chrono::milliseconds linger_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void()>> tasks_;
  std::list<std::thread> running_, ended_;  // ended_: threads that left on their own, to be joined
  std::size_t idle_ = 0;
  bool stopping_ = false;
};

}  // namespace dambreak::service

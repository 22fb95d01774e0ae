#pragma once
// GET /metrics in the Prometheus text exposition format (version 0.0.4): what an operator's
// monitoring reads. Counters and histograms are kept here as requests and runs end; the gauges
// (jobs by status, queue, workers) are read from the job manager when scraped.
#include <array>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <tuple>
#include <vector>

#include "engine/observe/run_stats.hpp"
#include "server/service/connection_limits.hpp"
#include "server/service/job.hpp"

namespace dambreak::service {

// Cumulative buckets of observations, as Prometheus histograms are read: le = each upper bound.
class Histogram {
 public:
  explicit Histogram(std::vector<double> upper_bounds);
  void observe(double value);
  // The _bucket, _sum and _count lines of `name`, with HELP and TYPE.
  std::string exposition(const std::string& name, const std::string& help) const;

 private:
  std::vector<double> bounds_;
  std::vector<std::uint64_t> counts_;  // per bucket, not yet cumulative; the last is +Inf
  double sum_ = 0;
  std::uint64_t count_ = 0;
};

// What the job manager says when the metrics are scraped.
struct JobGauges {
  std::map<JobStatus, std::size_t> by_status;  // jobs this store holds
  std::size_t queued = 0;
  int workers = 0;
};

class Metrics {
 public:
  Metrics();
  // One answered request: its method, the route it matched ("" when none) and its status.
  void count_request(const std::string& method, const std::string& route, int status);
  void count_store_error();
  void observe_run(const RunStats& stats);  // a run this server ended
  std::string exposition(const JobGauges& jobs, const ConnectionCounts& connections) const;

 private:
  mutable std::mutex mutex_;
  std::map<std::tuple<std::string, std::string, int>, std::uint64_t> requests_;
  std::uint64_t store_errors_ = 0;
  Histogram run_seconds_, run_throughput_;
};

}  // namespace dambreak::service

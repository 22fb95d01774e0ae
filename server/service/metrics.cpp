#include "server/service/metrics.hpp"

#include "engine/text/printf_string.hpp"

#include <limits>
#include <sstream>

namespace dambreak::service {

namespace {

// A label value, escaped as the text format asks: backslash, double quote and newline.
std::string label(const std::string& v) {
  std::string out;
  for (char c : v) {
    if (c == '\\' || c == '"') out += '\\', out += c;
    else if (c == '\n') out += "\\n";
    else out += c;
  }
  return out;
}

// A sample value: the shortest text that reads back as the same double; +Inf as Prometheus spells it.
std::string value(double v) {
  if (v == std::numeric_limits<double>::infinity()) return "+Inf";
  return shortest_text(v);
}

#ifdef __clang__
constexpr const char* kCompiler = "clang " __clang_version__;
#else
constexpr const char* kCompiler = "gcc " __VERSION__;
#endif

void header(std::ostringstream& out, const char* name, const char* type, const char* help) {
  out << "# HELP " << name << " " << help << "\n# TYPE " << name << " " << type << "\n";
}

}  // namespace

Histogram::Histogram(std::vector<double> upper_bounds) : bounds_(std::move(upper_bounds)), counts_(bounds_.size() + 1, 0) {}

void Histogram::observe(double v) {
  std::size_t k = 0;
  while (k < bounds_.size() && v > bounds_[k]) ++k;
  ++counts_[k];
  sum_ += v;
  ++count_;
}

std::string Histogram::exposition(const std::string& name, const std::string& help) const {
  std::ostringstream out;
  out << "# HELP " << name << " " << help << "\n# TYPE " << name << " histogram\n";
  std::uint64_t cumulative = 0;
  for (std::size_t k = 0; k <= bounds_.size(); ++k) {
    cumulative += counts_[k];
    const double le = k < bounds_.size() ? bounds_[k] : std::numeric_limits<double>::infinity();
    out << name << "_bucket{le=\"" << value(le) << "\"} " << cumulative << "\n";
  }
  out << name << "_sum " << value(sum_) << "\n" << name << "_count " << count_ << "\n";
  return out.str();
}

Metrics::Metrics()
    : run_seconds_({0.1, 0.5, 1, 5, 10, 30, 60, 300, 1800, 7200}),
      run_throughput_({1e5, 1e6, 3e6, 1e7, 3e7, 1e8, 3e8}) {}

void Metrics::count_request(const std::string& method, const std::string& route, int status) {
  std::lock_guard lock(mutex_);
  ++requests_[{method, route, status}];
}

void Metrics::count_store_error() {
  std::lock_guard lock(mutex_);
  ++store_errors_;
}

void Metrics::observe_run(const RunStats& s) {
  std::lock_guard lock(mutex_);
  run_seconds_.observe(s.wall_seconds);
  run_throughput_.observe(s.particle_steps_per_second);
}

std::string Metrics::exposition(const JobGauges& jobs, const ConnectionCounts& connections) const {
  std::ostringstream out;
  header(out, "dambreak_build_info", "gauge", "The build serving: compiler and build type (always 1).");
  out << "dambreak_build_info{compiler=\"" << label(kCompiler) << "\",build_type=\"" << label(DAMBREAK_BUILD_TYPE) << "\"} 1\n";
  header(out, "dambreak_jobs", "gauge", "Jobs the store holds, by status.");
  for (JobStatus s : {JobStatus::Accepted, JobStatus::Running, JobStatus::Successful, JobStatus::Failed, JobStatus::Dismissed}) {
    const auto it = jobs.by_status.find(s);
    out << "dambreak_jobs{status=\"" << status_name(s) << "\"} " << (it == jobs.by_status.end() ? 0 : it->second) << "\n";
  }
  header(out, "dambreak_queue_length", "gauge", "Jobs accepted and waiting for a worker.");
  out << "dambreak_queue_length " << jobs.queued << "\n";
  header(out, "dambreak_workers", "gauge", "Worker threads of this server that run jobs.");
  out << "dambreak_workers " << jobs.workers << "\n";
  header(out, "dambreak_http_connections", "gauge", "HTTP connections open, by state: waiting for a request (no thread held) or being served.");
  out << "dambreak_http_connections{state=\"waiting\"} " << connections.waiting << "\n";
  out << "dambreak_http_connections{state=\"served\"} " << connections.open - connections.waiting << "\n";
  header(out, "dambreak_http_connections_refused_total", "counter", "Connections refused at the accept: past the cap per client address, or with the server full.");
  out << "dambreak_http_connections_refused_total{reason=\"per_client\"} " << connections.refused_per_client << "\n";
  out << "dambreak_http_connections_refused_total{reason=\"server_full\"} " << connections.refused_full << "\n";
  header(out, "dambreak_http_connections_closed_total", "counter", "Connections the server closed unasked: a request not in by its deadline, or an idle one closed for a new one.");
  out << "dambreak_http_connections_closed_total{reason=\"deadline\"} " << connections.timed_out << "\n";
  out << "dambreak_http_connections_closed_total{reason=\"evicted\"} " << connections.evicted << "\n";
  std::lock_guard lock(mutex_);
  header(out, "dambreak_http_requests_total", "counter", "HTTP requests answered, by method, route template ((no route) when none matched) and status.");
  for (const auto& [key, n] : requests_) {
    const auto& [method, route, status] = key;
    out << "dambreak_http_requests_total{method=\"" << label(method) << "\",route=\"" << label(route.empty() ? "(no route)" : route) << "\",status=\"" << status
        << "\"} " << n << "\n";
  }
  header(out, "dambreak_store_errors_total", "counter", "Requests refused because the job store could not be reached.");
  out << "dambreak_store_errors_total " << store_errors_ << "\n";
  out << run_seconds_.exposition("dambreak_job_run_seconds", "Wall time of the runs this server ended, in seconds.");
  out << run_throughput_.exposition("dambreak_job_particle_steps_per_second", "Particle-steps per second of the runs this server ended.");
  return out.str();
}

}  // namespace dambreak::service

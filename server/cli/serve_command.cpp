// dambreak serve: the HTTP service. SIGINT and SIGTERM stop it cleanly: no new requests,
// running jobs stopped and kept queued for the next start, every file written.
#include <httplib.h>
#include <spdlog/logger.h>

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <memory>
#include <optional>
#include <stdexcept>
#include <thread>

#include "server/cli/commands.hpp"
#include "server/cli/option_values.hpp"
#include "server/postgres/pg_job_manager.hpp"
#include "server/postgres/pg_study_store.hpp"
#include "server/service/http_api.hpp"
#include "server/service/http_server.hpp"
#include "server/service/local_job_manager.hpp"
#include "server/service/retention.hpp"

namespace dambreak::cli {

namespace {
double half_the_physical_memory() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0 ? 0.5 * static_cast<double>(pages) * static_cast<double>(page) : 2e9;
}

struct ServeOptions {
  std::string host = "127.0.0.1";
  int port = 8080;
  std::string data_dir = "data";  // the file store (jobs and studies)
  std::string database;           // --store postgresql://... or $DAMBREAK_DATABASE_URL: the shared store
  pg::SharedQueue shared;         // its server name, lease and attempts
  int workers = 1;
  int http_threads = 512;  // requests handled at once (a connection waiting for its request holds none)
  service::ConnectionLimits connections;
  bool connections_asked = false;  // --max-connections given
  service::Admission admission{64, half_the_physical_memory()};
  service::ServiceLimits limits;
  std::string token_file;  // --token-file, else $DAMBREAK_TOKEN_FILE
  bool insecure = false;   // serve beyond loopback without tokens
  service::RetentionPolicy retention;  // --retain-seconds, --retain-bytes
  service::LogFormat log_format = service::LogFormat::Text;  // --log-format json: a JSON object a line
};

// Tokens from --token-file, $DAMBREAK_TOKEN_FILE or $DAMBREAK_TOKEN (in that order; the
// Docker image takes a mounted file or the variable). None is allowed only on loopback or
// with --insecure.
service::BearerTokens tokens_for(const ServeOptions& o) {
  service::BearerTokens tokens;
  const char* file_env = std::getenv("DAMBREAK_TOKEN_FILE");
  const char* token_env = std::getenv("DAMBREAK_TOKEN");
  if (!o.token_file.empty()) tokens = service::BearerTokens::from_file(o.token_file);
  else if (file_env && *file_env) tokens = service::BearerTokens::from_file(file_env);
  else if (token_env && *token_env) tokens = service::BearerTokens({token_env});
  if (tokens.empty() && !o.insecure && !service::is_loopback_host(o.host))
    throw std::invalid_argument("--host " + o.host + " can be reached from other machines, and no token guards it: give --token-file FILE "
                                "(or DAMBREAK_TOKEN_FILE / DAMBREAK_TOKEN), or --insecure to serve without authentication");
  return tokens;
}

ServeOptions parse(const Args& args) {
  ServeOptions o;
  if (const char* url = std::getenv("DAMBREAK_DATABASE_URL"); url && *url) o.database = url;  // --store overrides it
  o.shared.server_name = pg::default_server_name();
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--insecure") {
      o.insecure = true;
      continue;
    }
    if (i + 1 >= args.size()) throw std::invalid_argument("unknown option or missing value: '" + a + "'");
    const std::string v = args[++i];
    auto number = [&](double lo, double hi) { return number_option(a, v, lo, hi); };
    if (a == "--host") o.host = v;
    else if (a == "--port") o.port = static_cast<int>(number(0, 65535));
    else if (a == "--data-dir") o.data_dir = v;
    else if (a == "--store") {
      if (v.rfind("files:", 0) == 0 && v.size() > 6) o.data_dir = v.substr(6), o.database.clear();
      else if (v.rfind("postgresql://", 0) == 0 || v.rfind("postgres://", 0) == 0) o.database = v;
      else throw std::invalid_argument("--store takes files:DIR or postgresql://..., not '" + v + "'");
    }
    else if (a == "--server-name") o.shared.server_name = v;
    else if (a == "--retain-seconds") o.retention.max_age_seconds = number(1, 1e10);
    else if (a == "--retain-bytes") o.retention.max_bytes = number(1e6, 1e16);
    else if (a == "--log-format") o.log_format = service::log_format_named(v);
    else if (a == "--lease-seconds") o.shared.lease_seconds = number(0.5, 3600);
    else if (a == "--max-attempts") o.shared.max_attempts = static_cast<int>(number(1, 100));
    else if (a == "--token-file") o.token_file = v;
    else if (a == "--workers") o.workers = static_cast<int>(number(0, 64));
    else if (a == "--http-threads") o.http_threads = static_cast<int>(number(2, 8192));
    else if (a == "--max-connections") o.connections.total = static_cast<std::size_t>(number(16, 1e6)), o.connections_asked = true;
    else if (a == "--max-connections-per-client") o.connections.per_client = static_cast<std::size_t>(number(1, 1e6));
    else if (a == "--max-queue") o.admission.max_queue = static_cast<std::size_t>(number(1, 1e6));
    else if (a == "--memory-budget") o.admission.memory_budget_bytes = number(1e7, 1e15);
    else if (a == "--max-particles") o.limits.max_particles = number(1, 1e9);
    else if (a == "--max-steps") o.limits.max_steps = number(1, 1e12);
    else if (a == "--max-frames") o.limits.max_frames = number(0, 1e6);
    else if (a == "--max-animation-pixels") o.limits.max_animation_pixels = number(1e6, 1e12);
    else if (a == "--max-body-bytes") o.limits.max_body_bytes = static_cast<std::size_t>(number(1024, 1e9));
    else if (a == "--max-end-time") o.limits.max_end_time = number(1e-6, 1e9);
    else if (a == "--max-stored-bytes") o.limits.max_stored_bytes = number(1e3, 1e15);
    else if (a == "--max-open-jobs") o.limits.max_open_jobs = static_cast<std::size_t>(number(1, 1e6));
    else if (a == "--http-nice") o.limits.http_nice = static_cast<int>(number(0, 19));
    else if (a == "--client-rate") o.limits.pacing.rate = number(0, service::ClientPacer::kMaxRate);
    else if (a == "--client-burst") o.limits.pacing.burst = number(1, service::ClientPacer::kMaxBurst);
    else throw std::invalid_argument("unknown option '" + a + "'");
  }
  service::check_pacing(o.limits.pacing);  // at start, before the store is opened
  if (o.workers == 0 && o.database.empty())  // its jobs would never run
    throw std::invalid_argument("--workers 0 serves HTTP only, which needs a shared store whose other servers run the jobs (--store postgresql://...)");
  return o;
}
// Each open connection is a file descriptor: the soft limit (often 1,024) is raised toward the hard
// one so that --max-connections fit, with room for the store's files and database connections.
// A default that does not fit is lowered to what does; a --max-connections that does not, refused.
void fit_open_files(service::ConnectionLimits& connections, bool asked) {
  constexpr rlim_t kReserve = 256;
  rlimit files{};
  if (getrlimit(RLIMIT_NOFILE, &files) != 0) return;
  const rlim_t wanted = static_cast<rlim_t>(connections.total) + kReserve;
  if (files.rlim_cur < wanted) {
    files.rlim_cur = files.rlim_max == RLIM_INFINITY ? wanted : std::min(wanted, files.rlim_max);
    setrlimit(RLIMIT_NOFILE, &files);
    getrlimit(RLIMIT_NOFILE, &files);
  }
  if (files.rlim_cur >= wanted) return;
  const std::size_t fit = files.rlim_cur > kReserve + 16 ? static_cast<std::size_t>(files.rlim_cur - kReserve) : 16;
  if (asked)
    throw std::invalid_argument("--max-connections " + std::to_string(connections.total) + " needs " + std::to_string(wanted) +
                                " open files, and this process may open " + std::to_string(files.rlim_cur) + " (ulimit -Hn): give at most " +
                                std::to_string(fit));
  connections.total = fit;
}
}  // namespace

int serve_command(const Args& args) {
  ServeOptions opt = parse(args);
  fit_open_files(opt.connections, opt.connections_asked);
  service::BearerTokens tokens = tokens_for(opt);  // refuses to start unguarded beyond loopback
  const std::size_t token_count = tokens.size();
  // Signals are taken by one thread with sigwait, so no handler runs inside library code.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  const service::Logger log = service::console_logger("dambreak", opt.log_format, opt.shared.server_name);
  std::optional<service::JobStore> files;
  std::unique_ptr<service::JobManager> manager;
  std::unique_ptr<service::StudyStore> study_store;
  if (opt.database.empty()) {
    files.emplace(opt.data_dir, log);
    manager = std::make_unique<service::LocalJobManager>(*files, log, opt.admission, opt.workers);
    study_store = std::make_unique<service::FileStudyStore>(opt.data_dir, log);
  } else {
    pg::SharedQueue shared = opt.shared;
    shared.conninfo = opt.database;
    manager = std::make_unique<pg::PgJobManager>(shared, log, opt.admission, opt.workers);
    study_store = std::make_unique<pg::PgStudyStore>(opt.database);
  }
  service::JobManager& jobs = *manager;
  service::StudyManager studies(jobs, *study_store, log);
  std::optional<service::Retention> retention;
  if (opt.retention.active()) retention.emplace(opt.retention, jobs, studies, log);
  service::HttpApi api(jobs, studies, opt.limits, log, std::move(tokens));
  service::HttpServer server(opt.http_threads, opt.connections);
  api.install(server);

  const int port = server.bind(opt.host, opt.port);
  if (port < 0) throw std::runtime_error("cannot listen on " + opt.host + ":" + std::to_string(opt.port));
  log->info("dambreak serving on http://{}:{} (jobs in {}, {} worker(s), memory budget {} MB, {})", opt.host, port,
            opt.database.empty() ? opt.data_dir : pg::redacted(opt.database), opt.workers,
            static_cast<long>(opt.admission.memory_budget_bytes / 1e6),
            token_count ? std::to_string(token_count) + " bearer token(s)" : std::string("no authentication"));

  std::thread stopper([&] {
    int sig = 0;
    sigwait(&signals, &sig);
    log->info("signal {}: stopping", sig);
    server.stop();
  });
  server.listen_after_bind();
  retention.reset();  // before the jobs it deletes
  jobs.shutdown();
  if (stopper.joinable()) {
    pthread_kill(stopper.native_handle(), SIGTERM);  // wakes the stopper if the server ended by itself
    stopper.join();
  }
  log->info("stopped");
  return 0;
}

}  // namespace dambreak::cli

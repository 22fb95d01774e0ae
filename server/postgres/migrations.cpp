#include "server/postgres/migrations.hpp"

namespace dambreak::pg {

namespace {
constexpr const char* kLockKey = "7284319906";  // pg_advisory_lock key held while migrating
}

const std::vector<Migration>& migrations() {
  static const std::vector<Migration> all = {
      {1, "jobs, their results and the job numbers", R"sql(
CREATE SEQUENCE dambreak_job_number;
CREATE TABLE dambreak_jobs (
  number bigint PRIMARY KEY,
  id text NOT NULL UNIQUE,
  case_json jsonb NOT NULL,               -- the case as accepted, presets expanded
  case_name text NOT NULL,
  memory_bytes double precision NOT NULL, -- estimated peak, matched against a claiming server's free budget
  status text NOT NULL CHECK (status IN ('accepted', 'running', 'successful', 'failed', 'dismissed')),
  progress double precision NOT NULL DEFAULT 0,
  simulated_time double precision NOT NULL DEFAULT 0,
  end_time double precision NOT NULL,
  steps bigint NOT NULL DEFAULT 0,
  created text NOT NULL,
  started text,
  finished text,
  updated text NOT NULL,
  message text NOT NULL DEFAULT '',
  server text,                            -- the server holding the lease, or that ran the job last
  attempts integer NOT NULL DEFAULT 0,    -- claims so far; with server, fences a stale holder's writes
  lease_until timestamptz,                -- the database's clock, so servers' clocks need not agree
  cancel_requested boolean NOT NULL DEFAULT false);
-- Whole JSON documents, as text: the server only writes and serves them whole, and text costs no
-- parse on each snapshot written (jsonb would re-parse, re-serialise and reorder every one);
-- body::jsonb still answers SQL queries into results.
CREATE TABLE dambreak_results (
  id text PRIMARY KEY REFERENCES dambreak_jobs (id) ON DELETE CASCADE,
  version bigint NOT NULL DEFAULT 0,      -- bumped with each write, so readers cache by it
  body text NOT NULL);
)sql"},
      {2, "indexes for claiming queued jobs and finding expired leases", R"sql(
CREATE INDEX dambreak_jobs_queued ON dambreak_jobs (number) WHERE status = 'accepted';
CREATE INDEX dambreak_jobs_leased ON dambreak_jobs (lease_until) WHERE status = 'running';
)sql"},
      {3, "studies, so that any server answers any study", R"sql(
CREATE SEQUENCE dambreak_study_number;
CREATE TABLE dambreak_studies (
  number bigint PRIMARY KEY,
  id text NOT NULL UNIQUE,
  body text NOT NULL);                    -- the study document (request, plan, rungs, table), written whole
)sql"},
      {4, "frames kept apart from the rest of the results, each written once; an ended job's stored bytes", R"sql(
-- A running job inserts each frame once, when it is first recorded; dambreak_results.body keeps
-- the rest, rewritten with each snapshot, and says how many frames are kept here.
CREATE TABLE dambreak_frames (
  id text NOT NULL REFERENCES dambreak_jobs (id) ON DELETE CASCADE,
  k integer NOT NULL,                     -- the frame's index in the results' frames
  body text NOT NULL,
  PRIMARY KEY (id, k));
-- Set when a run ends: what the job's row, results and frames take, which retention reads every
-- second and would otherwise sum over every frame of every job.
ALTER TABLE dambreak_jobs ADD COLUMN stored_bytes bigint;
)sql"},
  };
  return all;
}

int migrate(Connection& c, int target) {
  const int newest = migrations().back().version;
  if (target < 0) target = newest;
  c.exec(std::string("SELECT pg_advisory_lock(") + kLockKey + ")");
  struct Unlock {
    Connection& c;
    ~Unlock() {
      try {
        c.exec(std::string("SELECT pg_advisory_unlock(") + kLockKey + ")");
      } catch (const std::exception&) {  // the lock goes with the session anyway
      }
    }
  } unlock{c};
  c.exec("CREATE TABLE IF NOT EXISTS dambreak_schema (version integer PRIMARY KEY, description text NOT NULL, "
         "applied timestamptz NOT NULL DEFAULT now())");
  const Result r = c.exec("SELECT coalesce(max(version), 0) FROM dambreak_schema");
  int version = static_cast<int>(r.integer(0, 0));
  if (version > newest)
    throw Error("the database's schema is at version " + std::to_string(version) + ", newer than this server's " + std::to_string(newest) +
                ": upgrade this server rather than run old code on it");
  for (const Migration& m : migrations()) {
    if (m.version <= version || m.version > target) continue;
    Transaction t(c);
    c.exec(m.sql);
    c.exec("INSERT INTO dambreak_schema (version, description) VALUES ($1, $2)", {std::to_string(m.version), m.description});
    t.commit();
    version = m.version;
  }
  return version;
}

}  // namespace dambreak::pg

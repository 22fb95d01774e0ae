#include "server/postgres/pg_study_store.hpp"

#include <cstdio>

#include "server/postgres/migrations.hpp"
#include "server/service/job.hpp"

namespace dambreak::pg {

PgStudyStore::PgStudyStore(const std::string& conninfo) : pool_(conninfo, 2) {
  auto c = pool_.acquire();
  migrate(*c);
}

std::string PgStudyStore::next_id() {
  auto c = pool_.acquire();
  return service::study_id(c->exec("SELECT nextval('dambreak_study_number')").integer(0, 0));
}

void PgStudyStore::save(const std::string& id, const nlohmann::json& study) {
  long number = 0;
  if (std::sscanf(id.c_str(), "study-%ld", &number) != 1) throw Error("not a study id: " + id);
  auto c = pool_.acquire();
  c->exec("INSERT INTO dambreak_studies (number, id, body) VALUES ($1, $2, $3) ON CONFLICT (id) DO UPDATE SET body = EXCLUDED.body",
          {std::to_string(number), id, study.dump()});
}

void PgStudyStore::remove(const std::string& id) {
  auto c = pool_.acquire();
  c->exec("DELETE FROM dambreak_studies WHERE id = $1", {id});
}

std::optional<nlohmann::json> PgStudyStore::load(const std::string& id) const {
  // Only study-<digits> can name a study; other text (invalid UTF-8 from a URL, say) the
  // database would refuse as an error.
  if (!service::is_numbered_id(id, "study-")) return std::nullopt;
  auto c = pool_.acquire();
  const Result r = c->exec("SELECT body FROM dambreak_studies WHERE id = $1", {id});
  if (!r.rows()) return std::nullopt;
  return nlohmann::json::parse(r.text(0, 0));
}

std::vector<nlohmann::json> PgStudyStore::load_all() const {
  auto c = pool_.acquire();
  const Result r = c->exec("SELECT body FROM dambreak_studies ORDER BY number");
  std::vector<nlohmann::json> out;
  for (int i = 0; i < r.rows(); ++i) out.push_back(nlohmann::json::parse(r.text(i, 0)));
  return out;
}

}  // namespace dambreak::pg

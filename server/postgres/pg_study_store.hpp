#pragma once
// Studies in the database the servers share (table dambreak_studies, one document a study), so a
// study planned by one server is answered, cancelled and completed by any.
#include "server/postgres/connection.hpp"
#include "server/service/study_store.hpp"

namespace dambreak::pg {

class PgStudyStore final : public service::StudyStore {
 public:
  explicit PgStudyStore(const std::string& conninfo);  // creates or upgrades the schema
  std::string next_id() override;
  void save(const std::string& id, const nlohmann::json& study) override;
  std::optional<nlohmann::json> load(const std::string& id) const override;
  std::vector<nlohmann::json> load_all() const override;
  void remove(const std::string& id) override;
  bool shared() const override { return true; }

 private:
  mutable Pool pool_;
};

}  // namespace dambreak::pg

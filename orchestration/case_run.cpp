#include "orchestration/case_run.hpp"

#include "api/json/case_json.hpp"
#include "api/json/result_json.hpp"

namespace dambreak::orchestration {

nlohmann::json run_case_json(const nlohmann::json& body, const ProgressSink& on_progress) {
  const CaseConfig config = api::parse_and_validate_case(body);
  Simulation sim(config);
  RunControl control;
  if (on_progress) control.on_progress = on_progress;
  nlohmann::json r = api::result_json(sim.run(control));
  r["case"] = api::case_to_json(config);
  return r;
}

}  // namespace dambreak::orchestration

#pragma once
// Error against run time: one case over a ladder of resolutions (and, optionally, integrators,
// kernels or wall kinds); for each run its particles, steps, wall time and errors against its
// reference, then the observed order of convergence between consecutive rungs.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace dambreak::api {

// The errors a result's validation reports, as named numbers (empty if it has no reference):
// closed forms: l1 (mean over the compared times), linf, front (worst |front error| / h0);
// martin-moyce: rms_dZ; buchner: rms_dP.
nlohmann::json validation_errors(const nlohmann::json& result);

struct StudyRun {
  nlohmann::json variant;  // e.g. {"integrator": "beeman"}
  double dx = 0;
  nlohmann::json result;   // result JSON of the run
};

// Rows (variant, dx, particles, steps, wall seconds, errors) and, per variant, the observed orders
// p = ln(e_coarse / e_fine) / ln(dx_coarse / dx_fine) of each error.
nlohmann::json study_table(const std::vector<StudyRun>& runs);
std::string study_markdown(const nlohmann::json& table);

}  // namespace dambreak::api

#pragma once
// Error against run time: one case over a ladder of resolutions (and, optionally, integrators,
// kernels, walls, viscosities or shifting); for each run its particles, steps, wall time (and the
// time the cost model predicted) and errors against its reference; then, per variant, the observed
// order of convergence between consecutive rungs, the self-convergence between them (how much a
// quantity still changes, no reference needed), and for the finest rung an error estimate from
// the ladder itself by Richardson extrapolation where the observed order allows it.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace dambreak::orchestration {

// The errors a result's validation reports, as named numbers (empty if it has no reference):
// closed forms: l1 (mean over the compared times), linf, front (worst |front error| / h0);
// martin-moyce: rms_dZ; buchner: rms_dP.
nlohmann::json validation_errors(const nlohmann::json& result);
// The scalars the ladder is judged on: the validation errors, and front_end [m], the front's last
// recorded position, where the case records a front.
nlohmann::json study_quantities(const nlohmann::json& result);

struct StudyRun {
  nlohmann::json variant;  // e.g. {"integrator": "beeman"}
  double dx = 0;
  nlohmann::json result;  // result JSON of the run
  double predicted_seconds = -1;  // the cost model's, when a plan made one
};

// Richardson extrapolation from three rungs of one constant ratio r, coarse to fine: the observed
// order p = ln((q_c - q_m) / (q_m - q_f)) / ln r, the extrapolated value q_f + (q_f - q_m) / (r^p - 1),
// and the finest rung's error estimate |extrapolated - q_f| (Richardson 1911; Roache 1998).
// Refused, with the reason, for a non-constant ratio, differences that change sign (oscillating,
// not converging monotonically) or p outside [0.5, 6] (not in the asymptotic range).
nlohmann::json richardson(double coarse, double medium, double fine, double ratio);

// {"runs": [...], "orders": [...], "self_convergence": [...], "estimates": [...]}.
nlohmann::json study_table(const std::vector<StudyRun>& runs);
std::string study_markdown(const nlohmann::json& table);
// Each error against wall time, log-log, one curve per variant and error.
std::string study_svg(const nlohmann::json& table);

}  // namespace dambreak::orchestration

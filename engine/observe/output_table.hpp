#pragma once
// The outputs a case may ask for, one row each: what the case calls it, what the result and its
// route call it, whether it is a time series (served as CSV too), whether the case asks for it,
// how many numbers its result keeps (the cost estimate's) and the recorder that samples it.
// The parser, the cost estimate, the recorders, the result JSON, the routes and the CSV read it.
#include <memory>
#include <string_view>
#include <vector>

#include "engine/observe/recorder.hpp"

namespace dambreak {

enum class OutputKind { Front, Gauges, Probes, Splash, Runup, WallPressure, FacePressure, Cavities, Frames, Energy, Validation };

struct OutputSpec {
  OutputKind kind;
  std::string_view name;   // its field in the case (outputs.NAME; validation at the top) and its key in the result
  std::string_view route;  // its part under /jobs/{id}/results/ (probes are served as `pressure`)
  bool part_route;         // served whole at that route (frames have routes of their own)
  bool time_series;        // also served as CSV
  bool (*requested)(const CaseConfig& config);
  double (*stored_numbers)(const CaseConfig& config);  // numbers its result keeps, for the cost estimate
  std::unique_ptr<Recorder> (*recorder)(const RecorderSetup& setup);
};

// Every output, in the order the recorders sample within a step: the ones that re-sort the fluid
// into cell order (probes, wall pressure, Buchner's loads) before the sums that follow them.
const std::vector<OutputSpec>& output_table();
const OutputSpec* output_by_route(std::string_view route);  // nullptr: no such part
const OutputSpec& output_of(OutputKind kind);

// Samples a schedule takes over a case's simulated time.
double samples(const CaseConfig& config, const Schedule& when);

}  // namespace dambreak

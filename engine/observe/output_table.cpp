#include "engine/observe/output_table.hpp"

#include <cmath>
#include <stdexcept>

#include "engine/observe/series_recorders.hpp"
#include "engine/observe/validation_recorder.hpp"

namespace dambreak {

double samples(const CaseConfig& c, const Schedule& s) {
  return s.every > 0 ? std::floor(c.time.end / s.every) + 1 : static_cast<double>(s.times.size());
}

namespace {

// Each sample keeps its time beside the numbers listed.
const std::vector<OutputSpec> kOutputs = {
    {OutputKind::Front, "front", "front", true, true,
     [](const CaseConfig& c) { return c.outputs.front.has_value(); },
     [](const CaseConfig& c) { return 2 * samples(c, c.outputs.front->when); },  // x
     front_recorder},
    {OutputKind::Gauges, "gauges", "gauges", true, true,
     [](const CaseConfig& c) { return c.outputs.gauges.has_value(); },
     [](const CaseConfig& c) { return samples(c, c.outputs.gauges->when) * (1 + static_cast<double>(c.outputs.gauges->x.size())); },
     gauge_recorder},
    {OutputKind::Probes, "probes", "pressure", true, true,
     [](const CaseConfig& c) { return c.outputs.probes.has_value(); },
     [](const CaseConfig& c) { return samples(c, c.outputs.probes->when) * (1 + static_cast<double>(c.outputs.probes->points.size())); },
     probe_recorder},
    {OutputKind::Splash, "splash", "splash", true, true,
     [](const CaseConfig& c) { return c.outputs.splash.has_value(); },
     [](const CaseConfig& c) { return 2 * samples(c, c.outputs.splash->when); },  // height
     splash_recorder},
    {OutputKind::Runup, "runup", "runup", true, true,
     [](const CaseConfig& c) { return c.outputs.runup.has_value(); },
     [](const CaseConfig& c) { return 2 * samples(c, c.outputs.runup->when); },  // height
     runup_recorder},
    {OutputKind::WallPressure, "wall_pressure", "wall_pressure", true, true,
     [](const CaseConfig& c) { return c.outputs.wall_pressure.has_value(); },
     [](const CaseConfig& c) {  // each height, raw and (with a cut-off) filtered
       const auto& w = *c.outputs.wall_pressure;
       return samples(c, w.when) * (1 + static_cast<double>(w.y.size()) * (w.cutoff_hz > 0 ? 2 : 1));
     },
     wall_pressure_recorder},
    {OutputKind::FacePressure, "face_pressure", "face_pressure", true, true,
     [](const CaseConfig& c) { return c.outputs.face_pressure.has_value(); },
     [](const CaseConfig& c) {
       return samples(c, c.outputs.face_pressure->when) * (1 + static_cast<double>(c.outputs.face_pressure->sensors.size()));
     },
     face_pressure_recorder},
    {OutputKind::Cavities, "cavities", "cavities", true, true,
     [](const CaseConfig& c) { return c.outputs.cavities.has_value(); },
     [](const CaseConfig& c) { return 8 * samples(c, c.outputs.cavities->when); },  // area, count, largest and their spread
     cavity_recorder},
    {OutputKind::Frames, "frames", "frames", false, false,
     [](const CaseConfig& c) { return c.outputs.frames.has_value(); },
     [](const CaseConfig& c) {  // every field of every fluid particle
       return samples(c, c.outputs.frames->when) * fluid_particle_count(c) * static_cast<double>(c.outputs.frames->fields.size());
     },
     frame_recorder},
    {OutputKind::Energy, "energy", "energy", true, true,
     [](const CaseConfig& c) { return c.outputs.energy.has_value(); },
     [](const CaseConfig& c) { return 7 * samples(c, c.outputs.energy->when); },  // kinetic, potential, internal, total, wall work, dissipated
     energy_recorder},
    {OutputKind::Validation, "validation", "validation", true, true,
     [](const CaseConfig& c) { return c.validation.has_value(); },
     [](const CaseConfig& c) {  // closed forms: three numbers a dx of each compared profile; the experiments' series
       const double profiles = 3 * static_cast<double>(c.validation->times.size()) * (c.validation->x_max - c.validation->x_min) / c.resolution.dx;
       const bool test2 = c.validation->reference == ReferenceKind::SphericTest2;  // (t, p) of 8 sensors at 1 kHz
       return profiles + 2000 + (test2 ? 16 * samples(c, Schedule{0.001, {}}) : 0.0);
     },
     validation_recorder},
};

}  // namespace

const std::vector<OutputSpec>& output_table() { return kOutputs; }

const OutputSpec* output_by_route(std::string_view route) {
  for (const OutputSpec& o : kOutputs)
    if (o.route == route) return &o;
  return nullptr;
}

const OutputSpec& output_of(OutputKind kind) {
  for (const OutputSpec& o : kOutputs)
    if (o.kind == kind) return o;
  throw std::logic_error("an output kind without a row in the output table");
}

}  // namespace dambreak

#include "api/json/result_json.hpp"

#include "engine/observe/output_table.hpp"

#include <algorithm>
#include <cmath>

#include "engine/reference/spheric_test2.hpp"
#include "engine/scene/scheme_names.hpp"
#include "engine/text/printf_string.hpp"

namespace dambreak::api {

using nlohmann::json;

json scene_json(const SceneSummary& s) {
  auto parts = [](const std::vector<ScenePart>& list) {
    json out = json::array();
    for (const ScenePart& p : list) out.push_back({{"name", p.name}, {"particles", p.particles}});
    return out;
  };
  json j{{"walls_laid", s.shaped ? "along outlines" : "lattice"}, {"wall_layers", s.wall_layers}, {"wall_spacing", s.wall_spacing},
         {"water", parts(s.water)}, {"walls", parts(s.walls)}};
  if (s.shaped) j["wet_faces"] = s.wet_faces;
  if (s.packing)
    j["packing"] = {{"iterations", s.packing->iterations}, {"moved", s.packing->moved}, {"largest_move", s.packing->largest_move},
                    {"residual_before", s.packing->residual_before}, {"residual_after", s.packing->residual_after}};
  return j;
}

json stats_json(const RunStats& s) {
  json j{{"fluid_particles", s.fluid_particles},
          {"wall_particles", s.wall_particles},
          {"steps", s.steps},
          {"rate_evaluations", s.rate_evaluations},
          {"simulated_time", s.simulated_time},
          {"wall_seconds", s.wall_seconds},
          {"threads", s.threads},
          {"particle_steps_per_second", s.particle_steps_per_second},
          {"dt_min", s.dt_min},
          {"dt_max", s.dt_max},
          {"max_density_deviation", s.max_density_deviation},
          {"particles_lost", s.particles_lost},
          {"no_penetration_corrections", s.no_penetration_corrections},
          {"scene", scene_json(s.scene)}};
  if (const auto& o = s.overtopped)
    j["overtopped"] = {{"particles", o->particles}, {"volume", o->volume}, {"first_t", o->first_t >= 0 ? json(o->first_t) : json(nullptr)}};
  return j;
}

json front_json(const FrontSeries& f) { return {{"t", f.t}, {"x", f.x}}; }

json gauges_json(const GaugeSeries& g) {
  json j{{"x", g.x}, {"t", g.t}, {"depth", g.depth}};
  if (!g.z.empty()) j["z"] = g.z;  // 3D
  return j;
}


json height_json(const HeightSeries& h) { return {{"t", h.t}, {"height", h.height}}; }

namespace {
json optional_rows(const std::vector<std::vector<std::optional<double>>>& rows) {
  json out = json::array();
  for (const auto& row : rows) {
    json r = json::array();
    for (const auto& v : row) r.push_back(v ? json(*v) : json(nullptr));  // null: dry probe
    out.push_back(r);
  }
  return out;
}
}  // namespace

json face_pressure_json(const FacePressureSeries& f) {
  json points = json::array(), sensors = json::array();
  const auto vec = [&](Point3 p) { return f.three_d ? json{p.x, p.y, p.z} : json{p.x, p.y}; };
  for (std::size_t k = 0; k < f.at.size(); ++k) {
    json at{{"x", f.at[k].x}, {"y", f.at[k].y}};
    if (f.three_d) at["z"] = f.at[k].z;
    points.push_back(at);
    at["normal"] = vec(f.normal[k]), at["read_at"] = vec(f.read_at[k]);
    sensors.push_back(at);
  }
  const bool face = f.placement == SensorPlacement::Face;
  return {{"placement", to_name(kSensorPlacementNames, f.placement)},
          {"reading", face ? "on the face: the fluid's pressure extrapolated to it with the hydrostatic head (Adami et al. 2012, eq. 27), "
                             "the load normal to the face"
                           : "2h into the water along the face's normal: the Shepard mean of the fluid's pressure there"},
          {"points", points}, {"sensors", sensors}, {"diameter", f.diameter}, {"t", f.t}, {"pressure", optional_rows(f.pressure)},
          {"units", f.three_d ? json{{"x", "m"}, {"y", "m"}, {"z", "m"}, {"t", "s"}, {"pressure", "Pa"}}
                              : json{{"x", "m"}, {"y", "m"}, {"t", "s"}, {"pressure", "Pa"}}}};
}

json wall_pressure_json(const WallPressureSeries& w) {
  json sensors = json::array();
  const double ref = w.reference_pressure > 0 ? w.reference_pressure : 1.0;
  for (std::size_t k = 0; k < w.summary.size(); ++k) {
    const SensorFigures& s = w.summary[k];
    sensors.push_back({{"y", w.y[k]},
                       {"impact_t", s.impact_t ? json(*s.impact_t) : json(nullptr)},
                       {"peak", s.peak},
                       {"noise_rms", s.noise_rms},
                       {"peak_over_rho_g_H", s.peak / ref},
                       {"noise_rms_over_rho_g_H", s.noise_rms / ref}});
  }
  const bool face = w.placement == SensorPlacement::Face;
  json j = {{"placement", to_name(kSensorPlacementNames, w.placement)},
            {"reading", face ? "on the wall face: the fluid's pressure extrapolated to it with the hydrostatic head (Adami et al. 2012, eq. 27)"
                             : "2h into the water from the face: the Shepard mean of the fluid's pressure at that point"},
            {"x", w.x}, {"y", w.y}, {"diameter", w.diameter}, {"t", w.t}, {"pressure", optional_rows(w.pressure)},
            {"units", {{"x", "m"}, {"y", "m"}, {"t", "s"}, {"pressure", "Pa"}, {"rho_g_H", "Pa"}}},
            {"rho_g_H", w.reference_pressure},
            {"sensors", sensors},
            {"noise", "RMS of the raw series minus its 10 ms centred running mean, from the first sample at or above 0.1 rho g H on"}};
  if (w.cutoff_hz > 0) {
    j["filtered"] = optional_rows(w.filtered);
    j["filter"] = {{"kind", "butterworth-2-zero-phase"}, {"cutoff_hz", w.cutoff_hz},
                   {"what", "second-order Butterworth low-pass run forward and backward (no lag, -6 dB at the cut-off); dry samples count as zero load"}};
  }
  return j;
}

json probes_json(const ProbeSeries& p) {
  json points = json::array();
  for (const auto& pt : p.points) points.push_back({{"x", pt.x}, {"y", pt.y}});
  return {{"points", points}, {"t", p.t}, {"pressure", optional_rows(p.pressure)}};
}

json cavities_json(const CavitySeries& c) {
  std::vector<double> t, area, largest;
  std::vector<int> count;
  for (const auto& s : c.samples) t.push_back(s.t), area.push_back(s.area), count.push_back(s.count), largest.push_back(s.largest);
  return {{"t", t}, {"area", area}, {"count", count}, {"largest", largest}};
}

json energy_json(const EnergySeries& e) {
  json j{{"initial_total", e.initial_total}};
  std::vector<double> t, k, p, i, total, work, out, lost;
  for (const auto& s : e.samples) {
    t.push_back(s.t), k.push_back(s.kinetic), p.push_back(s.potential), i.push_back(s.internal);
    total.push_back(s.total()), work.push_back(s.wall_work), out.push_back(s.outflow);
    lost.push_back(e.initial_total + s.wall_work - s.outflow - s.total());
  }
  // Budget: E(t) = E(0) + W_walls(t) - E_out(t) - dissipated(t), with dissipated >= 0 (E_out:
  // what the water over the walls took out).
  j["t"] = t, j["kinetic"] = k, j["potential"] = p, j["internal"] = i, j["total"] = total, j["wall_work"] = work, j["outflow"] = out;
  j["dissipated"] = lost;
  // Mechanical energy above the final rest state is not known in advance, so the fraction
  // reported is of the initial total (potential measured from the floor).
  j["fraction_remaining"] = e.samples.empty() || e.initial_total == 0 ? json(nullptr) : json(total.back() / e.initial_total);
  return j;
}

json frame_json(const Frame& f, const std::vector<std::string>& fields) {
  json values = json::object();
  for (std::size_t k = 0; k < f.fields.size(); ++k)
    if (fields.empty() || std::find(fields.begin(), fields.end(), f.fields[k]) != fields.end()) values[f.fields[k]] = f.values[k];
  return {{"t", f.t}, {"particles", f.values.empty() ? 0 : f.values.front().size()}, {"fields", values}};
}

namespace {
json points_json(const std::vector<FrontPoint>& series) {  // [[T, value], ...]
  json pts = json::array();
  for (const auto& p : series) pts.push_back({p.t_star, p.z_star});
  return pts;
}

// A Buchner sensor's errors against its data, every measure named with its window and unit.
json pressure_fit_json(const PressureFit& f, const BuchnerSensor& sensor, double y) {
  return {{"sensor", sensor.name}, {"sensor_y", y}, {"rms_dP", f.rms_dp}, {"points", f.points},
          {"level", sensor.level}, {"impact_T_sim", f.impact_sim}, {"impact_T_exp", f.impact_exp},
          {"rise_T_sim", f.rise_sim}, {"rise_T_exp", f.rise_exp},
          {"peak_before_T", sensor.peak_until}, {"peak_P_sim", f.peak_sim}, {"peak_P_exp", f.peak_exp},
          {"peak_T_sim", f.peak_T_sim}, {"peak_T_exp", f.peak_T_exp},
          {"mean_window_T", {sensor.mean_from, sensor.mean_to}}, {"mean_P_sim", f.mean_sim}, {"mean_P_exp", f.mean_exp},
          {"lowest_P_after_impact_sim", f.lowest_after_impact_sim},
          {"units", "T = t sqrt(g/H), P = p/(rho g H), H = 0.6 m; the sensor at y = sensor_y [m] on the right wall; impact: P first "
                    "above level; rise: the mean over the next 0.04 in T first above level; mean over mean_window_T, null when the run "
                    "ended before it"}};
}
// SPHERIC test 2's pressure sensors: where each reads, its series and its first load beside the records'.
json load_sensors_json(const ValidationResult& v) {
  auto number_or_null = [](double x) { return std::isfinite(x) ? json(x) : json(); };
  const auto records = spheric_test2_pressure_sensors();
  json sensors = json::array();
  for (std::size_t k = 0; k < records.size() && k < v.load_fits.size(); ++k) {
    const LoadFit& f = v.load_fits[k];
    const Point3 at = records[k].at, read = v.load_read_at[k];
    sensors.push_back({{"name", records[k].name}, {"at", {at.x, at.y, at.z}}, {"read_at", {read.x, read.y, read.z}},
                       {"rise_t_sim", number_or_null(f.sim.rise_t)}, {"rise_t_exp", number_or_null(f.exp.rise_t)},
                       {"first_peak_sim", number_or_null(f.sim.peak)}, {"first_peak_exp", number_or_null(f.exp.peak)},
                       {"first_peak_ratio", number_or_null(f.sim.peak / f.exp.peak)},
                       {"first_peak_t_sim", number_or_null(f.sim.peak_t)}, {"first_peak_t_exp", number_or_null(f.exp.peak_t)},
                       {"mean_sim", number_or_null(f.sim.mean)}, {"mean_exp", number_or_null(f.exp.mean)},
                       {"t_p", points_json(v.load_series[k])}});
  }
  return {{"units", {{"p", "gauge pressure [Pa]"}, {"t", "s"}, {"at", "the sensor's point on the box [m] (x, y up, z across)"},
                     {"read_at", "where it reads: 2h into the water along the face's normal (dynamic walls), the Shepard mean there; dry reads 0"}}},
          {"measures", printf_string("rise: first sample at or above %g Pa; first peak: highest sample within %g s of the rise; mean: of the "
                                     "samples over %g s from the rise (null when the run or the records, which reach 4 s, end first); "
                                     "the same rule on the simulated series (every 1 ms) and on the records (about 1 kHz)",
                                     kLoadRise, kFirstPeakWithin, kLoadMeanOver)},
          {"sensors", sensors}};
}
}  // namespace

json validation_json(const ValidationResult& v, const RunStats& s) {
  json j{{"reference", to_name(kReferenceNames, v.reference)},
         {"cost", {{"wall_seconds", s.wall_seconds}, {"particles", s.fluid_particles + s.wall_particles}, {"steps", s.steps}, {"dx", s.dx}}}};
  if (v.reference == ReferenceKind::Buchner) {
    j["water_depth"] = v.h0;
    j["pressure_T_P"] = points_json(v.pressure);
    if (v.pressure_fit) {
      j["pressure_fit"] = pressure_fit_json(*v.pressure_fit, buchner_sensor_p1(), v.sensor_y);
      // The names P1's fit had before the window became a sensor's own, kept for clients that read them.
      j["pressure_fit"]["mean_P_T3_5_sim"] = v.pressure_fit->mean_sim, j["pressure_fit"]["mean_P_T3_5_exp"] = v.pressure_fit->mean_exp;
    }
    if (!v.pressure_p2.empty()) j["pressure_p2_T_P"] = points_json(v.pressure_p2);
    if (v.p2_fit) j["p2_fit"] = pressure_fit_json(*v.p2_fit, buchner_sensor_p2(), buchner_sensor_p2().y);
    json load = json::array();
    for (const auto& c : v.wall_load)
      load.push_back({{"y", c.y}, {"mean_P_T3_4_sim", c.sim_T3_4}, {"mean_P_T3_4_ref", c.ref_T3_4}, {"mean_P_T4_5_sim", c.sim_T4_5},
                      {"mean_P_T4_5_ref", c.ref_T4_5}});
    j["wall_load"] = {{"reference", "De Courcy et al. (2024), CMAME 420:116700: incompressible delta-SPH at H/400, 8.4 mm sensors"},
                      {"units", "mean of P = p/(rho g H) over T = t sqrt(g/H) in [3, 4] and [4, 5], at y [m] on the right wall; null when the run ends before T = 5"},
                      {"sensors", load}};
    json impact = json::array();
    for (const ImpactLoadFit& f : v.impact_load)
      impact.push_back({{"y", f.y}, {"mean_P_sim", f.mean_sim}, {"mean_P_ref", f.mean_ref}, {"rise_T_sim", f.rise_T_sim},
                        {"rise_T_ref", f.rise_T_ref}, {"first_peak_P_sim", f.peak_sim}, {"first_peak_P_ref", f.peak_ref},
                        {"first_peak_T_sim", f.peak_T_sim}, {"first_peak_T_ref", f.peak_T_ref}, {"lowest_P_after_rise_sim", f.lowest_sim},
                        {"rms_dP", f.rms}});
    j["impact_load"] = {{"reference", "De Courcy et al. (2024), CMAME 420:116700, H/400, 8.4 mm sensors on the face"},
                        {"units", "T = t sqrt(g/H), P = p/(rho g H); sampled every 0.01 in T (the wall_pressure output samples finer)"},
                        {"measures", "mean over T in [3, 5]; rise: first P > 0.3; first peak: largest P within 0.3 in T of the rise; "
                                     "lowest P from the rise on; RMS of P_sim - P_ref over T in [2.4, 5]; null where the run lacks it"},
                        {"sensors", impact}};
    return j;
  }
  if (v.reference == ReferenceKind::HiverSill || v.reference == ReferenceKind::SphericTest2) {
    const bool sill = v.reference == ReferenceKind::HiverSill;
    auto number_or_null = [](double x) { return std::isfinite(x) ? json(x) : json(); };
    json gauges = json::array();
    const auto reference = sill ? hiver_sill_gauges() : spheric_test2_gauges();
    for (std::size_t k = 0; k < reference.size() && k < v.gauge_fits.size(); ++k) {
      const GaugeFit& f = v.gauge_fits[k];
      json g{{"name", reference[k].name}, {"x", reference[k].x}, {"rms_depth", number_or_null(f.rms_depth)}, {"points", f.points},
             {"arrival_sim", number_or_null(f.arrival_sim)}, {"arrival_exp", number_or_null(f.arrival_exp)},
             {"arrival_error", number_or_null(f.arrival_sim - f.arrival_exp)}, {"t_depth", points_json(v.gauge_series[k])}};
      if (!sill) g["z"] = reference[k].z;
      if (k < v.column_fits.size())
        g["column_depth"] = {{"rms_depth", number_or_null(v.column_fits[k].rms_depth)}, {"arrival_sim", number_or_null(v.column_fits[k].arrival_sim)},
                             {"t_depth", points_json(v.column_series[k])}};
      gauges.push_back(std::move(g));
    }
    j["reservoir_depth"] = v.h0;
    j["gauges"] = gauges;
    if (!sill) j["pressure_sensors"] = load_sensors_json(v);
    if (sill) {
      j["data"] = "Hiver (2000), CADAM, dam break over a triangular sill; digitised curves (../shared/reference/hiver2000_triangular_sill_G*.csv)";
      j["units"] = {{"rms_depth", "RMS of depth_sim - depth_exp [m] at the digitised points the run covers, up to t = 40 s"},
                    {"depth", "water above the local bed at the gauge [m]: the particle column within dx of x, as the gauges output"},
                    {"arrival", "t [s] at which the depth first stands 0.02 m above its depth at t = 0 (the same rule on the data)"}};
    } else {
      j["data"] = "Kleefsman et al. (2005), JCP 206:363, SPHERIC test 2 (MARIN); H1-H4 records, every 10th to t = 6 s "
                  "(../shared/reference/spheric_test2_kleefsman2005.csv)";
      j["units"] = {{"rms_depth", "RMS of depth_sim - depth_exp [m] at the records the run covers, up to t = 6 s"},
                    {"depth", "water level on the vertical line at (x, z) [m], by DualSPHysics' gauge rule: walking up every dx/2, the first "
                              "height where the fluid's kernel coverage sum V W falls below 0.5, interpolated"},
                    {"column_depth", "the same line's depth as the gauges output reads it: the particle column within dx of x and of z, "
                                     "its top plus dx/2"},
                    {"arrival", "t [s] at which the depth first stands 0.02 m above its depth at t = 0 (the same rule on the data)"}};
    }
    return j;
  }
  if (v.reference == ReferenceKind::MartinMoyce) {
    j["column_width"] = v.h0;
    j["front_T_Z"] = points_json(v.front);
    if (v.clock_fit) {
      const ClockFit& c = *v.clock_fit;
      j["clock_fit"] = {{"shift_T", c.shift}, {"rms_dZ", c.rms_dz}, {"points", c.points},
                        {"rms_dZ_without_off_trend_point", c.rms_dz_without_off_trend},
                        {"off_trend_point_T_Z", {kMartinMoyceOffTrendPoint.t_star, kMartinMoyceOffTrendPoint.z_star}},
                        {"dZ_at_off_trend_point", std::isnan(c.dz_off_trend) ? json() : json(c.dz_off_trend)}};
    }
    j["units"] = {{"T", "t sqrt(2 g / a)"}, {"Z", "front distance from the back wall / a"}, {"column_width", "a [m]"},
                  {"rms_dZ", "RMS of Z_sim - Z_exp over the table's points after the best clock shift shift_T"},
                  {"rms_dZ_without_off_trend_point", "the same RMS at the same shift without the table's point (4.02, 5.00), whose neighbours put the front's speed at 1.29 before it and 2.12 after"},
                  {"dZ_at_off_trend_point", "Z_sim - Z_exp at that point, at the same shift; null when the run does not reach it"}};
    return j;
  }
  j["h0"] = v.h0;
  json profiles = json::array();
  for (const auto& p : v.profiles)
    profiles.push_back({{"t", p.t}, {"l1", p.l1}, {"linf", p.linf}, {"front_sim", p.front_sim}, {"front_exact", p.front_exact},
                        {"front_error", p.front_error}, {"x", p.x}, {"depth_sim", p.depth_sim}, {"depth_exact", p.depth_exact},
                        {"protocol", {{"l1", p.protocol.l1}, {"points", p.protocol.points}, {"front_sim", p.protocol.front_sim},
                                      {"front_error", p.protocol.front_error}}}});
  j["profiles"] = profiles;
  j["units"] = {
      {"l1", "mean |h_sim - h_exact| / h0 over x (the dry bed beyond the front counts)"},
      {"linf", "max |h_sim - h_exact| / h0"},
      {"front_sim", "m"}, {"front_exact", "m"},
      {"front_error", "(front_sim - front_exact) / h0"},
      {"depth", "the particle column within dx of x walked up from the bed while gaps stay below 2h, plus dx/2 [m]"},
      {"protocol", "DualSPHysics validation protocol: depth = highest fluid particle within dx of x plus dx/2, on the compared "
                   "range every 0.05 m (Ritter: only up to 2 c0 t ahead of the dam); l1 = mean |h - h_exact| / h0; front (Ritter) = "
                   "farthest fluid particle with two others within 2 dx plus dx/2, bore (Stoker) = farthest point deeper than "
                   "(hm + h1)/2; front_error in m"}};
  return j;
}

namespace {
// The part of the result an output recorded, by its row in the output table; null if none.
json part_json(OutputKind kind, const RunResult& r) {
  switch (kind) {
    case OutputKind::Front: return r.front ? front_json(*r.front) : json();
    case OutputKind::Gauges: return r.gauges ? gauges_json(*r.gauges) : json();
    case OutputKind::Probes: return r.probes ? probes_json(*r.probes) : json();
    case OutputKind::Splash: return r.splash ? height_json(*r.splash) : json();
    case OutputKind::Runup: return r.runup ? height_json(*r.runup) : json();
    case OutputKind::WallPressure: return r.wall_pressure ? wall_pressure_json(*r.wall_pressure) : json();
    case OutputKind::FacePressure: return r.face_pressure ? face_pressure_json(*r.face_pressure) : json();
    case OutputKind::Cavities: return r.cavities ? cavities_json(*r.cavities) : json();
    case OutputKind::Energy: return r.energy ? energy_json(*r.energy) : json();
    case OutputKind::Validation: return r.validation ? validation_json(*r.validation, r.stats) : json();
    case OutputKind::Frames: {
      if (r.frames.empty()) return json();
      json frames = json::array();
      for (const auto& f : r.frames) frames.push_back(frame_json(f));
      return frames;
    }
  }
  return json();
}
}  // namespace

json result_json(const RunResult& r) {
  json j{{"status", status_name(r.status)}, {"message", r.message}, {"stats", stats_json(r.stats)}};
  for (const OutputSpec& o : output_table())
    if (json part = part_json(o.kind, r); !part.is_null()) j[std::string(o.name)] = std::move(part);
  return j;
}

}  // namespace dambreak::api

#include "api/json/case_json.hpp"

#include "engine/observe/output_table.hpp"
#include "api/json/outline_json.hpp"

#include <set>

#include "engine/scene/scheme_names.hpp"

namespace dambreak::api {

using nlohmann::json;

namespace {

// A JSON object being read, with its pointer for error messages; rejects keys it was not asked for.
class ObjectReader {
 public:
  ObjectReader(const json& j, std::string pointer) : j_(j), at_(std::move(pointer)) {
    if (!j_.is_object()) throw CaseError(at_.empty() ? "/" : at_, "must be a JSON object");
  }
  // Rejects keys that were never asked for; call once all fields are read.
  void finish() const {
    for (const auto& [key, _] : j_.items())
      if (!seen_.count(key)) throw CaseError(at_ + "/" + key, "unknown field '" + key + "'");
  }
  std::string at(const std::string& key) const { return at_ + "/" + key; }
  const json* find(const std::string& key) {
    seen_.insert(key);
    auto it = j_.find(key);
    return it == j_.end() || it->is_null() ? nullptr : &*it;
  }
  double number(const std::string& key, double fallback) {
    const json* v = find(key);
    return v ? as_number(*v, at(key)) : fallback;
  }
  double required_number(const std::string& key) {
    const json* v = find(key);
    if (!v) throw CaseError(at(key), "required number is missing");
    return as_number(*v, at(key));
  }
  int integer(const std::string& key, int fallback) {
    const json* v = find(key);
    if (!v) return fallback;
    if (!v->is_number_integer()) throw CaseError(at(key), "must be an integer");
    return v->get<int>();
  }
  std::string string(const std::string& key, const std::string& fallback) {
    const json* v = find(key);
    if (!v) return fallback;
    if (!v->is_string()) throw CaseError(at(key), "must be a string");
    return v->get<std::string>();
  }
  template <class E, std::size_t N>
  E choice(const std::string& key, const NameTable<E, N>& table, E fallback) {
    const json* v = find(key);
    if (!v) return fallback;
    const std::string name = v->is_string() ? v->get<std::string>() : std::string();
    if (auto e = from_name(table, name)) return *e;
    std::string options;
    for (const auto& [n, _] : table) options += (options.empty() ? "" : ", ") + std::string(n);
    throw CaseError(at(key), "must be one of: " + options);
  }
  const json& array(const std::string& key, const json& empty) {
    const json* v = find(key);
    if (!v) return empty;
    if (!v->is_array()) throw CaseError(at(key), "must be an array");
    return *v;
  }
  static double as_number(const json& v, const std::string& at) {
    if (!v.is_number()) throw CaseError(at, "must be a number");
    return v.get<double>();
  }

 private:
  const json& j_;
  std::string at_;
  std::set<std::string> seen_;
};

const json kEmptyArray = json::array();

std::vector<double> numbers(const json& arr, const std::string& at) {
  std::vector<double> out;
  for (std::size_t i = 0; i < arr.size(); ++i) out.push_back(ObjectReader::as_number(arr[i], at + "/" + std::to_string(i)));
  return out;
}

Schedule schedule(ObjectReader& r) {
  Schedule s;
  s.every = r.number("every", 0);
  s.times = numbers(r.array("times", kEmptyArray), r.at("times"));
  return s;
}

template <class T, class F>
std::optional<T> optional_object(ObjectReader& parent, const std::string& key, F&& read) {
  const json* v = parent.find(key);
  if (!v) return std::nullopt;
  ObjectReader r(*v, parent.at(key));
  T out = read(r);
  r.finish();
  return out;
}

Tank read_tank(ObjectReader& root) {
  const json* t = root.find("tank");
  if (!t) throw CaseError("/tank", "required object is missing");
  Tank tank;
  ObjectReader r(*t, "/tank");
  tank.length = r.required_number("length");
  tank.height = r.required_number("height");
  if (const json* bed = r.find("bed")) tank.bed = read_outline(*bed, r.at("bed"), OutlineKind::Open);
  tank.width = r.number("width", 0.0);
  tank.overtopping = r.choice("overtopping", kOvertoppingNames, tank.overtopping);
  r.finish();
  return tank;
}

// "z_range": [z_min, z_max] across a 3D tank (absent: its whole width).
void read_z_range(ObjectReader& r, double& z_min, double& z_max) {
  const json* v = r.find("z_range");
  if (!v) return;
  if (!v->is_array() || v->size() != 2) throw CaseError(r.at("z_range"), "must be [z_min, z_max] in m");
  const auto zs = numbers(*v, r.at("z_range"));
  if (!(zs[0] < zs[1])) throw CaseError(r.at("z_range"), "must be [z_min, z_max] with z_min < z_max");
  z_min = zs[0], z_max = zs[1];
}

void read_velocity(ObjectReader& r, WaterBlock& w) {
  const json& v = r.array("velocity", kEmptyArray);
  if (v.empty()) return;
  if (v.size() != 2) throw CaseError(r.at("velocity"), "must be [vx, vy] in m/s");
  const auto vs = numbers(v, r.at("velocity"));
  w.vx = vs[0], w.vy = vs[1];
}

std::vector<WaterBlock> read_water(ObjectReader& root) {
  std::vector<WaterBlock> blocks;
  const json& water = root.array("water", kEmptyArray);
  for (std::size_t i = 0; i < water.size(); ++i) {
    ObjectReader r(water[i], "/water/" + std::to_string(i));
    if (const json* outline = r.find("polygon")) {
      for (const char* box : {"x_min", "x_max", "depth", "level"})
        if (r.find(box)) throw CaseError(r.at(box), "a polygon of water takes no block fields");
      WaterBlock w;
      w.outline = read_outline(*outline, r.at("polygon"), OutlineKind::Closed);
      if (!w.outline.empty()) {
        w.x_min = w.x_max = w.outline[0].x;
        for (const Point& p : w.outline) w.x_min = std::min(w.x_min, p.x), w.x_max = std::max(w.x_max, p.x), w.depth = std::max(w.depth, p.y);
      }
      read_velocity(r, w);
      r.finish();
      blocks.push_back(w);
      continue;
    }
    // `depth` on a flat floor, or `level` filling what lies above the bed below it: one number,
    // the height of the surface above y = 0.
    const bool level = r.find("level") != nullptr;
    if (level && r.find("depth")) throw CaseError(r.at("level"), "give either depth or level, not both");
    WaterBlock w;
    w.x_min = r.required_number("x_min");
    w.x_max = r.required_number("x_max");
    w.depth = level ? r.required_number("level") : r.required_number("depth");
    read_velocity(r, w);
    read_z_range(r, w.z_min, w.z_max);
    r.finish();
    blocks.push_back(w);
  }
  return blocks;
}

std::vector<Obstacle> read_obstacles(ObjectReader& root) {
  std::vector<Obstacle> list;
  const json& obstacles = root.array("obstacles", kEmptyArray);
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const std::string at = "/obstacles/" + std::to_string(i);
    ObjectReader r(obstacles[i], at);
    if (const json* outline = r.find("polygon")) {
      for (const char* rect : {"x_min", "width", "height", "slots", "polyline", "thickness"})
        if (r.find(rect)) throw CaseError(r.at(rect), "a polygon obstacle takes no rectangle or polyline fields");
      Obstacle o;
      o.outline = read_outline(*outline, r.at("polygon"), OutlineKind::Closed);
      o.name = r.string("name", "");
      r.finish();
      list.push_back(std::move(o));
      continue;
    }
    if (const json* line = r.find("polyline")) {  // a plate: the line and its thickness
      for (const char* rect : {"x_min", "width", "height", "slots"})
        if (r.find(rect)) throw CaseError(r.at(rect), "a polyline obstacle takes no rectangle fields");
      Obstacle o;
      o.polyline = read_outline(*line, r.at("polyline"), OutlineKind::Open);
      o.thickness = r.required_number("thickness");
      if (!(std::isfinite(o.thickness) && o.thickness > 0)) throw CaseError(r.at("thickness"), "must be > 0 (m)");
      // What its outline needs: two points or more, each apart from the next. validate_case checks
      // the rest on the outline, after the point counts (a crossing costs the square of the points).
      if (o.polyline.size() < 2) throw CaseError(r.at("polyline"), "a plate's polyline needs at least two points");
      for (std::size_t k = 0; k + 1 < o.polyline.size(); ++k)
        if (norm(o.polyline[k + 1] - o.polyline[k]) < 1e-9 * std::max(1.0, norm(o.polyline[k])))
          throw CaseError(r.at("polyline") + "/" + std::to_string(k), "repeats the next point");
      o.outline = plate_outline(o.polyline, o.thickness);
      o.name = r.string("name", "");
      r.finish();
      list.push_back(std::move(o));
      continue;
    }
    Obstacle o;
    o.x_min = r.required_number("x_min");
    o.width = r.required_number("width");
    o.height = r.required_number("height");
    o.name = r.string("name", "");
    const json& slots = r.array("slots", kEmptyArray);
    for (std::size_t k = 0; k < slots.size(); ++k) {
      ObjectReader s(slots[k], at + "/slots/" + std::to_string(k));
      o.slots.push_back({s.required_number("y_min"), s.required_number("y_max")});
      s.finish();
    }
    read_z_range(r, o.z_min, o.z_max);
    r.finish();
    list.push_back(std::move(o));
  }
  return list;
}

Physics read_physics(ObjectReader& r) {
  Physics p;
  p.rho0 = r.number("rho0", p.rho0);
  p.gravity = r.number("gravity", p.gravity);
  if (r.find("c0")) p.c0 = r.number("c0", 0);
  p.gamma = r.number("gamma", p.gamma);
  p.alpha = r.number("alpha", p.alpha);
  p.beta = r.number("beta", p.beta);
  p.viscosity = r.choice("viscosity", kViscosityNames, p.viscosity);
  p.nu = r.number("nu", p.nu);
  p.manning_n = r.number("manning_n", p.manning_n);
  return p;
}

Schemes read_schemes(ObjectReader& r) {
  Schemes s;
  s.kernel = r.choice("kernel", kKernelNames, s.kernel);
  s.integrator = r.choice("integrator", kIntegratorNames, s.integrator);
  s.boundary = r.choice("boundary", kBoundaryNames, s.boundary);
  s.shepard_every = r.integer("shepard_every", s.shepard_every);
  s.diffusion = r.choice("diffusion", kDiffusionNames, s.diffusion);
  s.delta = r.number("delta", s.delta);
  s.pressure = r.choice("pressure", kPressureNames, s.pressure);
  s.shifting = r.choice("shifting", kShiftingNames, s.shifting);
  s.pair_precision = r.choice("pair_precision", kPairPrecisionNames, s.pair_precision);
  return s;
}

WallSide read_wall(ObjectReader& q) {
  const std::string w = q.string("wall", "right");
  if (w != "left" && w != "right") throw CaseError(q.at("wall"), "must be left or right");
  return w == "left" ? WallSide::Left : WallSide::Right;
}

// One row of the output table from outputs.NAME.
void read_output(OutputKind kind, ObjectReader& q, Outputs& o) {
  switch (kind) {
    case OutputKind::Front: o.front = FrontOutput{schedule(q)}; return;
    case OutputKind::Gauges:
      o.gauges = GaugeOutput{numbers(q.array("x", kEmptyArray), q.at("x")), schedule(q), numbers(q.array("z", kEmptyArray), q.at("z"))};
      return;
    case OutputKind::Probes: {
      ProbeOutput p;
      const json& pts = q.array("points", kEmptyArray);
      for (std::size_t i = 0; i < pts.size(); ++i) {
        ObjectReader pt(pts[i], q.at("points") + "/" + std::to_string(i));
        p.points.push_back({pt.required_number("x"), pt.required_number("y")});
        pt.finish();
      }
      p.when = schedule(q);
      o.probes = p;
      return;
    }
    case OutputKind::Frames: {
      FrameOutput f;
      f.when = schedule(q);
      const json& fields = q.array("fields", kEmptyArray);
      for (std::size_t i = 0; i < fields.size(); ++i) {
        if (!fields[i].is_string()) throw CaseError(q.at("fields") + "/" + std::to_string(i), "must be a string");
        f.fields.push_back(fields[i].get<std::string>());
      }
      if (f.fields.empty()) f.fields = {"x", "y", "vx", "vy", "p", "rho"};
      o.frames = f;
      return;
    }
    case OutputKind::Energy: o.energy = EnergyOutput{schedule(q)}; return;
    case OutputKind::Splash: {
      const json& range = q.array("x_range", kEmptyArray);
      if (range.size() != 2) throw CaseError(q.at("x_range"), "must be [x_min, x_max]");
      const auto xs = numbers(range, q.at("x_range"));
      o.splash = SplashOutput{xs[0], xs[1], schedule(q)};
      return;
    }
    case OutputKind::Runup: {
      const WallSide w = read_wall(q);
      o.runup = RunupOutput{w, q.required_number("distance"), schedule(q)};
      return;
    }
    case OutputKind::WallPressure: {
      const WallSide w = read_wall(q);
      WallPressureOutput out;
      out.wall = w;
      out.y = numbers(q.array("y", kEmptyArray), q.at("y"));
      out.when = schedule(q);
      out.diameter = q.number("diameter", 0.0);
      out.cutoff_hz = q.number("cutoff_hz", 0.0);
      if (q.find("placement")) out.placement = q.choice("placement", kSensorPlacementNames, SensorPlacement::Face);
      o.wall_pressure = out;
      return;
    }
    case OutputKind::FacePressure: {
      FacePressureOutput out;
      const json& sensors = q.array("sensors", kEmptyArray);
      for (std::size_t i = 0; i < sensors.size(); ++i) {
        ObjectReader s(sensors[i], q.at("sensors") + "/" + std::to_string(i));
        FaceSensorSpot spot;
        if (const json* p = s.find("point")) {
          if (s.find("edge") || s.find("obstacle") || s.find("distance"))
            throw CaseError(s.at("point"), "give either a point or an edge and a distance, not both");
          if (!p->is_array() || (p->size() != 2 && p->size() != 3)) throw CaseError(s.at("point"), "must be [x, y] (3D: [x, y, z]) in metres");
          const auto xy = numbers(*p, s.at("point"));
          spot.point = Point{xy[0], xy[1]};
          if (xy.size() == 3) spot.z = xy[2];
        } else {
          if (const json* o = s.find("obstacle"); o && o->is_string()) spot.obstacle_name = o->get<std::string>();
          else spot.obstacle = s.integer("obstacle", -1);
          if (!s.find("edge")) throw CaseError(s.at("edge"), "required: the edge's first vertex (or give a point)");
          spot.edge = s.integer("edge", -1);
          spot.distance = s.required_number("distance");
        }
        s.finish();
        out.sensors.push_back(spot);
      }
      out.when = schedule(q);
      out.diameter = q.number("diameter", 0.0);
      if (q.find("placement")) out.placement = q.choice("placement", kSensorPlacementNames, SensorPlacement::Face);
      o.face_pressure = out;
      return;
    }
    case OutputKind::Cavities: o.cavities = CavityOutput{schedule(q)}; return;
    case OutputKind::Validation: return;  // a section of the case, not under outputs
  }
}

Outputs read_outputs(const json& section) {
  Outputs out;
  ObjectReader r(section, "/outputs");
  for (const OutputSpec& spec : output_table()) {
    if (spec.kind == OutputKind::Validation) continue;
    const std::string name(spec.name);
    const json* v = r.find(name);
    if (!v) continue;
    ObjectReader q(*v, r.at(name));
    read_output(spec.kind, q, out);
    q.finish();
  }
  r.finish();
  return out;
}

Validation read_validation(ObjectReader& r) {
  Validation v;
  if (!r.find("reference")) throw CaseError(r.at("reference"), "required: ritter, stoker, martin-moyce, buchner or hiver-sill");
  v.reference = r.choice("reference", kReferenceNames, v.reference);
  v.times = numbers(r.array("times", kEmptyArray), r.at("times"));
  const json& range = r.array("x_range", kEmptyArray);
  if (v.reference == ReferenceKind::Ritter || v.reference == ReferenceKind::Stoker) {
    if (range.size() != 2) throw CaseError(r.at("x_range"), "must be [x_min, x_max]");
    const auto xs = numbers(range, r.at("x_range"));
    v.x_min = xs[0], v.x_max = xs[1];
  }
  if (r.find("sensor_y") && v.reference != ReferenceKind::Buchner) throw CaseError(r.at("sensor_y"), "only with reference buchner (the wall sensor's height)");
  v.sensor_y = r.number("sensor_y", v.sensor_y);
  return v;
}

Guard read_guard(ObjectReader& r) {
  Guard g;
  const json& band = r.array("density_band", kEmptyArray);
  if (!band.empty()) {
    if (band.size() != 2) throw CaseError(r.at("density_band"), "must be [min, max] as multiples of rho0");
    const auto b = numbers(band, r.at("density_band"));
    g.density_min = b[0], g.density_max = b[1];
  }
  g.dt_floor_ratio = r.number("dt_floor_ratio", g.dt_floor_ratio);
  g.energy_growth = r.number("energy_growth", g.energy_growth);
  return g;
}

}  // namespace

CaseConfig parse_case(const json& body) {
  CaseConfig c;
  ObjectReader root(body, "");
  c.name = root.string("name", "case");
  c.dimension = root.integer("dimension", 2);
  c.tank = read_tank(root);
  c.water = read_water(root);
  c.obstacles = read_obstacles(root);
  c.gate = optional_object<Gate>(root, "gate", [](ObjectReader& r) { return Gate{r.required_number("lift_speed")}; });
  if (auto res = optional_object<Resolution>(root, "resolution", [](ObjectReader& r) {
        Resolution read{r.required_number("dx"), r.number("h_over_dx", 1.4)};
        read.packing = r.choice("packing", kPackingNames, read.packing);
        return read;
      }))
    c.resolution = *res;
  else
    throw CaseError("/resolution", "required object is missing (give at least dx)");
  if (auto ph = optional_object<Physics>(root, "physics", read_physics)) c.physics = *ph;
  if (auto sc = optional_object<Schemes>(root, "schemes", read_schemes)) c.schemes = *sc;
  if (auto tc = optional_object<TimeControl>(root, "time", [](ObjectReader& r) {
        return TimeControl{r.required_number("end"), r.number("cfl", 0.2)};
      }))
    c.time = *tc;
  else
    throw CaseError("/time", "required object is missing (give at least end)");
  if (const json* o = root.find("outputs")) c.outputs = read_outputs(*o);
  c.validation = optional_object<Validation>(root, "validation", read_validation);
  if (auto guard = optional_object<Guard>(root, "guard", read_guard)) c.guard = *guard;
  root.finish();
  return c;
}

CaseConfig parse_and_validate_case(const json& body) {
  CaseConfig c = parse_case(body);
  validate_case(c);
  return c;
}

namespace {
json schedule_json(const Schedule& s) {
  json j = json::object();
  if (s.every > 0) j["every"] = s.every;
  if (!s.times.empty()) j["times"] = s.times;
  return j;
}

const char* wall_name(WallSide w) { return w == WallSide::Left ? "left" : "right"; }

// One requested row of the output table as outputs.NAME.
json output_json(OutputKind kind, const CaseConfig& c) {
  const Outputs& out = c.outputs;
  json o;
  switch (kind) {
    case OutputKind::Front: return schedule_json(out.front->when);
    case OutputKind::Gauges:
      o = schedule_json(out.gauges->when);
      o["x"] = out.gauges->x;
      if (!out.gauges->z.empty()) o["z"] = out.gauges->z;
      return o;
    case OutputKind::Probes:
      o = schedule_json(out.probes->when);
      for (const auto& pt : out.probes->points) o["points"].push_back({{"x", pt.x}, {"y", pt.y}});
      return o;
    case OutputKind::Frames:
      o = schedule_json(out.frames->when);
      o["fields"] = out.frames->fields;
      return o;
    case OutputKind::Energy: return schedule_json(out.energy->when);
    case OutputKind::Splash:
      o = schedule_json(out.splash->when);
      o["x_range"] = {out.splash->x_min, out.splash->x_max};
      return o;
    case OutputKind::Runup:
      o = schedule_json(out.runup->when);
      o["wall"] = wall_name(out.runup->wall), o["distance"] = out.runup->distance;
      return o;
    case OutputKind::WallPressure: {
      const WallPressureOutput& w = *out.wall_pressure;
      o = schedule_json(w.when);
      o["wall"] = wall_name(w.wall), o["y"] = w.y;
      if (w.diameter > 0) o["diameter"] = w.diameter;
      if (w.cutoff_hz > 0) o["cutoff_hz"] = w.cutoff_hz;
      o["placement"] = to_name(kSensorPlacementNames, w.placement.value_or(default_sensor_placement(c.schemes.boundary)));
      return o;
    }
    case OutputKind::FacePressure: {
      const FacePressureOutput& f = *out.face_pressure;
      o = schedule_json(f.when);
      o["sensors"] = json::array();
      for (const FaceSensorSpot& s : f.sensors) {
        if (s.point) {
          o["sensors"].push_back({{"point", s.z ? json{s.point->x, s.point->y, *s.z} : json{s.point->x, s.point->y}}});
          continue;
        }
        json sj{{"edge", s.edge}, {"distance", s.distance}};
        if (!s.obstacle_name.empty()) sj["obstacle"] = s.obstacle_name;
        else if (s.obstacle >= 0) sj["obstacle"] = s.obstacle;
        o["sensors"].push_back(sj);
      }
      if (f.diameter > 0) o["diameter"] = f.diameter;
      o["placement"] = to_name(kSensorPlacementNames, f.placement.value_or(default_sensor_placement(c.schemes.boundary)));
      return o;
    }
    case OutputKind::Cavities: return schedule_json(out.cavities->when);
    case OutputKind::Validation: break;  // a section of the case (validation_json)
  }
  return o;
}
}  // namespace

json case_to_json(const CaseConfig& c) {
  json j;
  j["name"] = c.name;
  j["tank"] = {{"length", c.tank.length}, {"height", c.tank.height}};
  if (c.dimension == 3) j["dimension"] = 3, j["tank"]["width"] = c.tank.width;  // echoed in 3D only: 2D echoes unchanged
  auto points_json = [](const std::vector<Point>& pts) {
    json a = json::array();
    for (const Point& p : pts) a.push_back({p.x, p.y});
    return a;
  };
  if (!c.tank.bed.empty()) j["tank"]["bed"] = points_json(c.tank.bed);
  if (c.tank.overtopping != OvertoppingKind::Stop) j["tank"]["overtopping"] = to_name(kOvertoppingNames, c.tank.overtopping);
  j["water"] = json::array();
  for (const auto& w : c.water) {
    json wj;
    if (!w.outline.empty()) wj["polygon"] = points_json(w.outline);
    else wj = {{"x_min", w.x_min}, {"x_max", w.x_max}, {c.tank.bed.empty() ? "depth" : "level", w.depth}};
    if (w.vx != 0 || w.vy != 0) wj["velocity"] = {w.vx, w.vy};
    if (w.z_min != 0 || w.z_max != 0) wj["z_range"] = {w.z_min, w.z_max};
    j["water"].push_back(wj);
  }
  if (!c.obstacles.empty()) {
    for (const auto& o : c.obstacles) {
      if (!o.polyline.empty()) {
        json pj{{"polyline", points_json(o.polyline)}, {"thickness", o.thickness}};
        if (!o.name.empty()) pj["name"] = o.name;
        j["obstacles"].push_back(pj);
        continue;
      }
      if (o.polygon()) {
        json pj{{"polygon", points_json(o.outline)}};
        if (!o.name.empty()) pj["name"] = o.name;
        j["obstacles"].push_back(pj);
        continue;
      }
      json oj{{"x_min", o.x_min}, {"width", o.width}, {"height", o.height}};
      if (!o.name.empty()) oj["name"] = o.name;
      for (const auto& s : o.slots) oj["slots"].push_back({{"y_min", s.y_min}, {"y_max", s.y_max}});
      if (o.z_min != 0 || o.z_max != 0) oj["z_range"] = {o.z_min, o.z_max};
      j["obstacles"].push_back(oj);
    }
  }
  if (c.gate) j["gate"] = {{"lift_speed", c.gate->lift_speed}};
  j["resolution"] = {{"dx", c.resolution.dx}, {"h_over_dx", c.resolution.h_over_dx}};
  if (c.resolution.packing != PackingKind::Lattice) j["resolution"]["packing"] = to_name(kPackingNames, c.resolution.packing);
  j["physics"] = {{"rho0", c.physics.rho0}, {"gravity", c.physics.gravity}, {"c0", sound_speed(c)},
                  {"gamma", c.physics.gamma}, {"alpha", c.physics.alpha}, {"beta", c.physics.beta},
                  {"viscosity", to_name(kViscosityNames, c.physics.viscosity)}, {"nu", c.physics.nu}};
  if (c.physics.manning_n > 0) j["physics"]["manning_n"] = c.physics.manning_n;  // echoed where set: older echoes unchanged
  j["schemes"] = {{"kernel", to_name(kKernelNames, c.schemes.kernel)},
                  {"integrator", to_name(kIntegratorNames, c.schemes.integrator)},
                  {"boundary", to_name(kBoundaryNames, c.schemes.boundary)},
                  {"shepard_every", c.schemes.shepard_every},
                  {"diffusion", to_name(kDiffusionNames, c.schemes.diffusion)},
                  {"delta", c.schemes.delta},
                  {"pressure", to_name(kPressureNames, c.schemes.pressure)},
                  {"shifting", to_name(kShiftingNames, c.schemes.shifting)},
                  {"pair_precision", to_name(kPairPrecisionNames, c.schemes.pair_precision)}};
  j["time"] = {{"end", c.time.end}, {"cfl", c.time.cfl}};
  json o = json::object();
  for (const OutputSpec& spec : output_table())
    if (spec.kind != OutputKind::Validation && spec.requested(c)) o[std::string(spec.name)] = output_json(spec.kind, c);
  j["outputs"] = o;
  if (c.validation) {
    json v{{"reference", to_name(kReferenceNames, c.validation->reference)}};
    if (c.validation->reference == ReferenceKind::Ritter || c.validation->reference == ReferenceKind::Stoker)
      v["times"] = c.validation->times, v["x_range"] = {c.validation->x_min, c.validation->x_max};
    if (c.validation->reference == ReferenceKind::Buchner) v["sensor_y"] = c.validation->sensor_y;
    j["validation"] = v;
  }
  j["guard"] = {{"density_band", {c.guard.density_min, c.guard.density_max}},
                {"dt_floor_ratio", c.guard.dt_floor_ratio},
                {"energy_growth", c.guard.energy_growth}};
  return j;
}

}  // namespace dambreak::api

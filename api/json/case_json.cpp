#include "api/json/case_json.hpp"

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

}  // namespace

CaseConfig parse_case(const json& body) {
  CaseConfig c;
  ObjectReader root(body, "");
  c.name = root.string("name", "case");
  {
    const json* t = root.find("tank");
    if (!t) throw CaseError("/tank", "required object is missing");
    ObjectReader r(*t, "/tank");
    c.tank.length = r.required_number("length");
    c.tank.height = r.required_number("height");
    r.finish();
  }
  const json& water = root.array("water", kEmptyArray);
  for (std::size_t i = 0; i < water.size(); ++i) {
    ObjectReader r(water[i], "/water/" + std::to_string(i));
    WaterBlock w{r.required_number("x_min"), r.required_number("x_max"), r.required_number("depth")};
    const json& v = r.array("velocity", kEmptyArray);
    if (!v.empty()) {
      if (v.size() != 2) throw CaseError(r.at("velocity"), "must be [vx, vy] in m/s");
      const auto vs = numbers(v, r.at("velocity"));
      w.vx = vs[0], w.vy = vs[1];
    }
    r.finish();
    c.water.push_back(w);
  }
  const json& obstacles = root.array("obstacles", kEmptyArray);
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const std::string at = "/obstacles/" + std::to_string(i);
    ObjectReader r(obstacles[i], at);
    Obstacle o{r.required_number("x_min"), r.required_number("width"), r.required_number("height"), {}};
    const json& slots = r.array("slots", kEmptyArray);
    for (std::size_t k = 0; k < slots.size(); ++k) {
      ObjectReader s(slots[k], at + "/slots/" + std::to_string(k));
      o.slots.push_back({s.required_number("y_min"), s.required_number("y_max")});
      s.finish();
    }
    r.finish();
    c.obstacles.push_back(std::move(o));
  }
  c.gate = optional_object<Gate>(root, "gate", [](ObjectReader& r) { return Gate{r.required_number("lift_speed")}; });
  if (auto res = optional_object<Resolution>(root, "resolution", [](ObjectReader& r) {
        return Resolution{r.required_number("dx"), r.number("h_over_dx", 1.4)};
      }))
    c.resolution = *res;
  else
    throw CaseError("/resolution", "required object is missing (give at least dx)");
  if (auto ph = optional_object<Physics>(root, "physics", [](ObjectReader& r) {
        Physics p;
        p.rho0 = r.number("rho0", p.rho0);
        p.gravity = r.number("gravity", p.gravity);
        if (r.find("c0")) p.c0 = r.number("c0", 0);
        p.gamma = r.number("gamma", p.gamma);
        p.alpha = r.number("alpha", p.alpha);
        p.beta = r.number("beta", p.beta);
        p.viscosity = r.choice("viscosity", kViscosityNames, p.viscosity);
        p.nu = r.number("nu", p.nu);
        return p;
      }))
    c.physics = *ph;
  if (auto sc = optional_object<Schemes>(root, "schemes", [](ObjectReader& r) {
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
      }))
    c.schemes = *sc;
  if (auto tc = optional_object<TimeControl>(root, "time", [](ObjectReader& r) {
        return TimeControl{r.required_number("end"), r.number("cfl", 0.2)};
      }))
    c.time = *tc;
  else
    throw CaseError("/time", "required object is missing (give at least end)");
  if (const json* o = root.find("outputs")) {
    ObjectReader r(*o, "/outputs");
    c.outputs.front = optional_object<FrontOutput>(r, "front", [](ObjectReader& q) { return FrontOutput{schedule(q)}; });
    c.outputs.gauges = optional_object<GaugeOutput>(r, "gauges", [](ObjectReader& q) {
      return GaugeOutput{numbers(q.array("x", kEmptyArray), q.at("x")), schedule(q)};
    });
    c.outputs.probes = optional_object<ProbeOutput>(r, "probes", [](ObjectReader& q) {
      ProbeOutput p;
      const json& pts = q.array("points", kEmptyArray);
      for (std::size_t i = 0; i < pts.size(); ++i) {
        ObjectReader pt(pts[i], q.at("points") + "/" + std::to_string(i));
        p.points.push_back({pt.required_number("x"), pt.required_number("y")});
        pt.finish();
      }
      p.when = schedule(q);
      return p;
    });
    c.outputs.frames = optional_object<FrameOutput>(r, "frames", [](ObjectReader& q) {
      FrameOutput f;
      f.when = schedule(q);
      const json& fields = q.array("fields", kEmptyArray);
      for (std::size_t i = 0; i < fields.size(); ++i) {
        if (!fields[i].is_string()) throw CaseError(q.at("fields") + "/" + std::to_string(i), "must be a string");
        f.fields.push_back(fields[i].get<std::string>());
      }
      if (f.fields.empty()) f.fields = {"x", "y", "vx", "vy", "p", "rho"};
      return f;
    });
    c.outputs.energy = optional_object<EnergyOutput>(r, "energy", [](ObjectReader& q) { return EnergyOutput{schedule(q)}; });
    c.outputs.splash = optional_object<SplashOutput>(r, "splash", [](ObjectReader& q) {
      const json& range = q.array("x_range", kEmptyArray);
      if (range.size() != 2) throw CaseError(q.at("x_range"), "must be [x_min, x_max]");
      const auto xs = numbers(range, q.at("x_range"));
      return SplashOutput{xs[0], xs[1], schedule(q)};
    });
    auto wall_of = [](ObjectReader& q) {
      const std::string w = q.string("wall", "right");
      if (w != "left" && w != "right") throw CaseError(q.at("wall"), "must be left or right");
      return w == "left" ? WallSide::Left : WallSide::Right;
    };
    c.outputs.runup = optional_object<RunupOutput>(r, "runup", [&](ObjectReader& q) {
      const WallSide w = wall_of(q);
      return RunupOutput{w, q.required_number("distance"), schedule(q)};
    });
    c.outputs.wall_pressure = optional_object<WallPressureOutput>(r, "wall_pressure", [&](ObjectReader& q) {
      const WallSide w = wall_of(q);
      WallPressureOutput out{w, numbers(q.array("y", kEmptyArray), q.at("y")), schedule(q)};
      out.diameter = q.number("diameter", 0.0);
      out.cutoff_hz = q.number("cutoff_hz", 0.0);
      if (q.find("placement")) out.placement = q.choice("placement", kSensorPlacementNames, SensorPlacement::Face);
      return out;
    });
    c.outputs.cavities = optional_object<CavityOutput>(r, "cavities", [](ObjectReader& q) { return CavityOutput{schedule(q)}; });
    r.finish();
  }
  c.validation = optional_object<Validation>(root, "validation", [](ObjectReader& r) {
    Validation v;
    if (!r.find("reference")) throw CaseError(r.at("reference"), "required: ritter, stoker, martin-moyce or buchner");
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
  });
  if (auto guard = optional_object<Guard>(root, "guard", [](ObjectReader& r) {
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
      }))
    c.guard = *guard;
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
}  // namespace

json case_to_json(const CaseConfig& c) {
  json j;
  j["name"] = c.name;
  j["tank"] = {{"length", c.tank.length}, {"height", c.tank.height}};
  j["water"] = json::array();
  for (const auto& w : c.water) {
    json wj{{"x_min", w.x_min}, {"x_max", w.x_max}, {"depth", w.depth}};
    if (w.vx != 0 || w.vy != 0) wj["velocity"] = {w.vx, w.vy};
    j["water"].push_back(wj);
  }
  if (!c.obstacles.empty()) {
    for (const auto& o : c.obstacles) {
      json oj{{"x_min", o.x_min}, {"width", o.width}, {"height", o.height}};
      for (const auto& s : o.slots) oj["slots"].push_back({{"y_min", s.y_min}, {"y_max", s.y_max}});
      j["obstacles"].push_back(oj);
    }
  }
  if (c.gate) j["gate"] = {{"lift_speed", c.gate->lift_speed}};
  j["resolution"] = {{"dx", c.resolution.dx}, {"h_over_dx", c.resolution.h_over_dx}};
  j["physics"] = {{"rho0", c.physics.rho0}, {"gravity", c.physics.gravity}, {"c0", sound_speed(c)},
                  {"gamma", c.physics.gamma}, {"alpha", c.physics.alpha}, {"beta", c.physics.beta},
                  {"viscosity", to_name(kViscosityNames, c.physics.viscosity)}, {"nu", c.physics.nu}};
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
  if (c.outputs.front) o["front"] = schedule_json(c.outputs.front->when);
  if (c.outputs.gauges) (o["gauges"] = schedule_json(c.outputs.gauges->when))["x"] = c.outputs.gauges->x;
  if (c.outputs.probes) {
    json p = schedule_json(c.outputs.probes->when);
    for (const auto& pt : c.outputs.probes->points) p["points"].push_back({{"x", pt.x}, {"y", pt.y}});
    o["probes"] = p;
  }
  if (c.outputs.frames) (o["frames"] = schedule_json(c.outputs.frames->when))["fields"] = c.outputs.frames->fields;
  if (c.outputs.energy) o["energy"] = schedule_json(c.outputs.energy->when);
  auto wall_name = [](WallSide w) { return w == WallSide::Left ? "left" : "right"; };
  if (c.outputs.splash) (o["splash"] = schedule_json(c.outputs.splash->when))["x_range"] = {c.outputs.splash->x_min, c.outputs.splash->x_max};
  if (c.outputs.runup) {
    json r = schedule_json(c.outputs.runup->when);
    r["wall"] = wall_name(c.outputs.runup->wall), r["distance"] = c.outputs.runup->distance;
    o["runup"] = r;
  }
  if (c.outputs.wall_pressure) {
    json w = schedule_json(c.outputs.wall_pressure->when);
    w["wall"] = wall_name(c.outputs.wall_pressure->wall), w["y"] = c.outputs.wall_pressure->y;
    if (c.outputs.wall_pressure->diameter > 0) w["diameter"] = c.outputs.wall_pressure->diameter;
    if (c.outputs.wall_pressure->cutoff_hz > 0) w["cutoff_hz"] = c.outputs.wall_pressure->cutoff_hz;
    w["placement"] = to_name(kSensorPlacementNames, c.outputs.wall_pressure->placement.value_or(default_sensor_placement(c.schemes.boundary)));
    o["wall_pressure"] = w;
  }
  if (c.outputs.cavities) o["cavities"] = schedule_json(c.outputs.cavities->when);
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

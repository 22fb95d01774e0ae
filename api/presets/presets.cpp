#include "api/presets/presets.hpp"

#include <algorithm>
#include <map>

#include "api/json/json_input.hpp"
#include "engine/scene/case_config.hpp"

namespace dambreak::api {

using nlohmann::json;

namespace {

// LIU & ZHANG (2017) sec. 3.2: tank 1.2 m, gate at 0.4 m, water 0.5 m deep, obstacle 0.2 m high
// at x = 0.6 m, dx = 0.005 m, h = 0.007 m, 1.0 s. The paper gives neither the obstacle's width
// nor its holes: 0.04 m wide; the perforated one has three 0.02 m slots (30 % of its face).
// The walls are 2.0 m high (not given) so the run-up jet at the right wall stays inside.
const char* kPaperSolid = R"({
  "name": "paper-obstacle-solid",
  "tank": {"length": 1.2, "height": 2.0},
  "water": [{"x_min": 0.0, "x_max": 0.4, "depth": 0.5}],
  "obstacles": [{"x_min": 0.6, "width": 0.04, "height": 0.2}],
  "resolution": {"dx": 0.005, "h_over_dx": 1.4},
  "physics": {"alpha": 0.1},
  "schemes": {"kernel": "wendland-c2", "integrator": "beeman", "boundary": "repulsive", "shepard_every": 30},
  "time": {"end": 1.0, "cfl": 0.2},
  "outputs": {
    "front": {"every": 0.01},
    "splash": {"x_range": [0.55, 0.75], "every": 0.01},
    "runup": {"wall": "right", "distance": 0.05, "every": 0.01},
    "wall_pressure": {"wall": "right", "y": [0.01, 0.03, 0.05, 0.075, 0.1, 0.15, 0.2, 0.25, 0.3], "every": 0.005},
    "cavities": {"every": 0.05},
    "frames": {"times": [0.25, 0.7, 0.9], "fields": ["x", "y", "vx", "vy", "p"]},
    "energy": {"every": 0.01}
  }
})";

// Ritter (1892), dry bed, sized like the accuracy anchor: 2 m reservoir 0.5 m deep in a 6 m
// tank; the rarefaction reaches the back wall at 0.9 s, after the compared times.
const char* kRitter = R"({
  "name": "ritter",
  "tank": {"length": 6.0, "height": 1.0},
  "water": [{"x_min": 0.0, "x_max": 2.0, "depth": 0.5}],
  "resolution": {"dx": 0.02},
  "schemes": {"boundary": "dynamic", "diffusion": "fourtakas", "delta": 0.1, "shepard_every": 0},
  "time": {"end": 0.6},
  "outputs": {"front": {"every": 0.02}},
  "validation": {"reference": "ritter", "times": [0.3, 0.6], "x_range": [0.5, 5.5]}
})";

// Stoker (1957), wet bed with tailwater/reservoir depth 0.5 as in the paper's sec. 3.1 (10 m over
// 5 m), scaled to the anchor's 0.5 m reservoir; the bore reaches x = 2.63 m by 0.3 s.
const char* kStoker = R"({
  "name": "stoker",
  "tank": {"length": 6.0, "height": 1.0},
  "water": [{"x_min": 0.0, "x_max": 2.0, "depth": 0.5}, {"x_min": 2.0, "x_max": 6.0, "depth": 0.25}],
  "resolution": {"dx": 0.02},
  "schemes": {"boundary": "dynamic", "diffusion": "fourtakas", "delta": 0.1, "shepard_every": 0},
  "time": {"end": 0.3},
  "outputs": {"gauges": {"x": [1.0, 2.0, 2.5, 3.0], "every": 0.01}},
  "validation": {"reference": "stoker", "times": [0.15, 0.3], "x_range": [0.5, 5.5]}
})";

// Martin & Moyce (1952): column a = 2.25 in = 0.05715 m wide, 2a high, dry floor; 0.3 s covers
// T = t sqrt(2g/a) up to 5.6 (Z about 8), inside a tank 10.5 a long.
const char* kMartinMoyce = R"({
  "name": "martin-moyce",
  "tank": {"length": 0.6, "height": 0.2},
  "water": [{"x_min": 0.0, "x_max": 0.05715, "depth": 0.1143}],
  "resolution": {"dx": 0.0028575},
  "schemes": {"boundary": "dynamic", "diffusion": "fourtakas", "delta": 0.1, "shepard_every": 0},
  "time": {"end": 0.3},
  "outputs": {"front": {"every": 0.005}},
  "validation": {"reference": "martin-moyce"}
})";

// Buchner (2002) / Zhou et al. (1999): tank 3.22 m, column 1.2 m x 0.6 m, pressure sensor P1 on
// the right wall at y = 0.16 m; 2.0 s covers T = t sqrt(g/H) up to 8 (data to T = 7.3). The walls'
// load is what this case is read for: pressure-extrapolated walls, the Riemann pressure term and
// particle shifting (docs/impact-loads.md says why).
const char* kBuchner = R"({
  "name": "buchner",
  "tank": {"length": 3.22, "height": 2.0},
  "water": [{"x_min": 0.0, "x_max": 1.2, "depth": 0.6}],
  "resolution": {"dx": 0.02},
  "schemes": {"boundary": "adami-slip", "pressure": "riemann", "diffusion": "none", "shifting": "fickian", "shepard_every": 0},
  "time": {"end": 2.0},
  "outputs": {"wall_pressure": {"wall": "right", "y": [0.16, 0.584, 1.0], "every": 0.005}},
  "validation": {"reference": "buchner"}
})";

std::map<std::string, json> build() {
  std::map<std::string, json> m;
  m["paper-obstacle-solid"] = json::parse(kPaperSolid);
  json perforated = json::parse(kPaperSolid);
  perforated["name"] = "paper-obstacle-perforated";
  perforated["obstacles"][0]["slots"] = json::parse(R"([{"y_min": 0.03, "y_max": 0.05}, {"y_min": 0.09, "y_max": 0.11}, {"y_min": 0.15, "y_max": 0.17}])");
  m["paper-obstacle-perforated"] = perforated;
  m["ritter"] = json::parse(kRitter);
  m["stoker"] = json::parse(kStoker);
  m["martin-moyce"] = json::parse(kMartinMoyce);
  m["buchner"] = json::parse(kBuchner);
  return m;
}

const std::map<std::string, json>& presets() {
  static const std::map<std::string, json> all = build();  // immutable after first use
  return all;
}

}  // namespace

std::vector<std::string> preset_names() {
  std::vector<std::string> names;
  for (const auto& [n, _] : presets()) names.push_back(n);
  return names;
}

json preset(const std::string& name) {
  auto it = presets().find(name);
  if (it == presets().end()) throw CaseError("/preset", "unknown preset '" + name + "'");
  return it->second;
}

void set_by_dotted_path(json& body, const std::string& dotted_key, json value) {
  std::string pointer = "/" + dotted_key;
  for (char& ch : pointer)
    if (ch == '.') ch = '/';
  // Each segment may create a level: a path of 500,000 dots would nest the case that deep.
  if (std::count(pointer.begin(), pointer.end(), '/') > 8) throw CaseError(pointer, "a dotted path has at most 8 segments");
  try {
    body[json::json_pointer(pointer)] = std::move(value);
  } catch (const json::exception& e) {
    throw CaseError(pointer, std::string("cannot set: ") + e.what());
  }
}

void apply_override(json& body, const std::string& dotted_key, const std::string& value) {
  json parsed;
  try {
    parsed = parse_json_input(value);
  } catch (const JsonInputError&) {
    parsed = value;  // not JSON: the text itself, as a string
  }
  set_by_dotted_path(body, dotted_key, std::move(parsed));
}

// The case a POST body describes: a case, or {"preset": NAME, "set": {"dotted.key": value}}.
json case_from_body(const json& body) {
  if (!body.is_object() || !body.contains("preset")) return body;
  for (const auto& [key, _] : body.items())
    if (key != "preset" && key != "set") throw CaseError("/" + key, "unknown field '" + key + "' beside 'preset' (only 'set' may go with it)");
  if (!body["preset"].is_string()) throw CaseError("/preset", "must be the name of a preset");
  json c = preset(body["preset"].get<std::string>());
  if (body.contains("set")) {
    if (!body["set"].is_object()) throw CaseError("/set", "must be an object of \"dotted.path\": value");
    for (const auto& [key, value] : body["set"].items()) {
      try {
        set_by_dotted_path(c, key, value);
      } catch (const CaseError& e) {
        throw CaseError("/set/" + key, e.what());
      }
    }
  }
  return c;
}

}  // namespace dambreak::api

#include "orchestration/stability/stability_suite.hpp"

#include <cmath>
#include <cstdio>

#include "api/presets/presets.hpp"
#include "engine/text/printf_string.hpp"

namespace dambreak::orchestration {

using nlohmann::json;

const char* expect_name(Expect e) { return e == Expect::Completes ? "completes" : e == Expect::Stops ? "stopped" : "either"; }

namespace {

std::string fmt(const char* f, double v) {
  return printf_string(f, v);
}

// The paper's solid-obstacle break at dx = 0.01 m, recording only energy.
json paper_coarse() {
  json c = api::preset("paper-obstacle-solid");
  c["resolution"]["dx"] = 0.01;
  c["outputs"] = {{"energy", {{"every", 0.01}}}};
  return c;
}

json column(double width, double height, double tank_length, double tank_height, double dx, double end) {
  return {{"name", "column"},
          {"tank", {{"length", tank_length}, {"height", tank_height}}},
          {"water", {{{"x_min", 0.0}, {"x_max", width}, {"depth", height}}}},
          {"resolution", {{"dx", dx}}},
          {"time", {{"end", end}}},
          {"outputs", {{"energy", {{"every", end / 100}}}}}};
}

}  // namespace

std::vector<StabilityCase> stability_suite(bool fast_only) {
  std::vector<StabilityCase> all;
  auto add = [&](std::string group, std::string name, json c, Expect e, bool fast) {
    c["name"] = group + ": " + name;
    all.push_back({std::move(group), std::move(name), std::move(c), e, fast});
  };
  const double g = 9.81, sqrt_gh = std::sqrt(g * 0.5);

  for (double k : {10.0, std::sqrt(200.0), 20.0, 40.0}) {
    json c = paper_coarse();
    c["physics"]["c0"] = k * sqrt_gh;
    add("sound speed", fmt("c0 = %.1f sqrt(gH)", k), c, Expect::Completes, k == 10.0);
  }
  // Martin & Moyce column (H = 2a = 0.1143 m) from H/10 to H/200.
  for (int n : {10, 25, 50, 100, 200}) {
    json c = api::preset("martin-moyce");
    c["resolution"]["dx"] = 0.1143 / n;
    c["outputs"] = {{"energy", {{"every", 0.003}}}};
    c.erase("validation");
    add("resolution", "dx = H/" + std::to_string(n), c, Expect::Completes, n <= 25);
  }
  for (double a : {0.0, 0.01, 0.1, 1.0}) {
    json c = paper_coarse();
    c["physics"]["alpha"] = a;
    add("artificial viscosity", fmt("alpha = %g", a), c, Expect::Either, a == 0.0);
  }
  for (double cfl : {0.1, 0.2, 0.3, 0.4, 0.6, 0.8, 1.0}) {
    json c = paper_coarse();
    c["time"]["cfl"] = cfl;
    add("time step", fmt("CFL = %g", cfl), c, cfl <= 0.4 ? Expect::Completes : Expect::Either, cfl == 1.0);
  }
  add("aspect", "tall column 1:8 (0.1 x 0.8 m)", column(0.1, 0.8, 2.0, 1.5, 0.01, 1.0), Expect::Completes, false);
  add("aspect", "flat column 8:1 (0.8 x 0.1 m)", column(0.8, 0.1, 2.0, 0.5, 0.01, 1.0), Expect::Completes, false);
  {
    // The paper's sec. 3.1 channel: 40 m, gate 5 m from the left, 10 m of water over 5 m.
    json c{{"tank", {{"length", 40.0}, {"height", 14.0}}},
           {"water", {{{"x_min", 0.0}, {"x_max", 5.0}, {"depth", 10.0}}, {{"x_min", 5.0}, {"x_max", 40.0}, {"depth", 5.0}}}},
           {"resolution", {{"dx", 0.25}}},
           {"schemes", {{"diffusion", "fourtakas"}, {"shepard_every", 0}}},
           {"time", {{"end", 5.0}}},
           {"outputs", {{"energy", {{"every", 0.05}}}}},
           {"validation", {{"reference", "stoker"}, {"times", {0.4}}, {"x_range", {5.0, 15.0}}}}};
    add("large channel", "paper's Stoker channel, 40 m, 10 m over 5 m, dx = 0.25 m", c, Expect::Completes, false);
  }
  {
    json c = api::preset("martin-moyce");
    c["physics"]["gravity"] = 10 * g;
    c["outputs"] = {{"energy", {{"every", 0.001}}}};
    c["time"]["end"] = 0.1;
    c.erase("validation");
    add("gravity", "10 g on the Martin & Moyce column", c, Expect::Completes, true);
  }
  for (double c0 : {0.0, 200.0}) {
    json c{{"tank", {{"length", 1.0}, {"height", 0.5}}},
           {"water", {{{"x_min", 0.3}, {"x_max", 0.5}, {"depth", 0.05}, {"velocity", {20.0, 0.0}}}}},
           {"resolution", {{"dx", 0.005}}},
           {"time", {{"end", 0.06}}},
           {"outputs", {{"energy", {{"every", 0.001}}}}}};
    if (c0 > 0) c["physics"]["c0"] = c0;
    add("jet", c0 > 0 ? "20 m/s onto a wall, c0 = 200 m/s (Mach 0.1)" : "20 m/s onto a wall, default c0 = 9.9 m/s (Mach 2)",
        c, c0 > 0 ? Expect::Completes : Expect::Either, true);
  }
  {
    // Buchner's impact-load schemes (Adami walls, Riemann term, shifting) on the paper's break, with
    // its Shepard filter every 30 steps (without it one particle of the run-up's spray crossed the
    // 2 m wall's top at t = 0.98 s); it completes, none lost, but its energy once stood 0.46 % over
    // its start (the quick subset holds completed runs to 0.2 %), so it is in the whole sweep only.
    // The fast jet the guard stops: at Mach 0.1 the fluid's energy rose 2.0-3.1 % over its start at
    // CFL 0.05-0.2, where the term on dynamic walls completes.
    const json impact = {{"boundary", "adami-slip"}, {"pressure", "riemann"}, {"diffusion", "none"}, {"shifting", "fickian"}, {"shepard_every", 0}};
    json c = paper_coarse();
    c["schemes"] = impact;
    c["schemes"]["shepard_every"] = 30;
    add("impact-load schemes", "the paper's break, dx = 0.01 m", c, Expect::Completes, false);
    json jet{{"tank", {{"length", 1.0}, {"height", 0.5}}},
             {"water", {{{"x_min", 0.3}, {"x_max", 0.5}, {"depth", 0.05}, {"velocity", {20.0, 0.0}}}}},
             {"resolution", {{"dx", 0.005}}},
             {"physics", {{"c0", 200.0}}},
             {"schemes", impact},
             {"time", {{"end", 0.06}}},
             {"outputs", {{"energy", {{"every", 0.001}}}}}};
    add("impact-load schemes", "20 m/s onto a wall, c0 = 200 m/s (Mach 0.1)", jet, Expect::Either, true);
  }
  {
    json c = paper_coarse();
    c["gate"] = {{"lift_speed", 0.2}};
    c["obstacles"] = json::array();
    add("gate", "lifted at 0.2 m/s", c, Expect::Completes, false);
  }
  for (bool fast : {true, false}) {
    json c{{"tank", {{"length", 1.0}, {"height", 0.6}}},
           {"water", {{{"x_min", 0.0}, {"x_max", 0.5}, {"depth", 0.3}}, {{"x_min", 0.5}, {"x_max", 1.0}, {"depth", 0.2}}}},
           {"resolution", {{"dx", fast ? 0.02 : 0.01}}},
           {"time", {{"end", fast ? 2.0 : 10.0}}},
           {"outputs", {{"energy", {{"every", 0.01}}}}}};
    add("sloshing", fast ? "2 s, dx = 0.02 m" : "10 s, dx = 0.01 m", c, Expect::Completes, fast);
  }
  if (fast_only) std::erase_if(all, [](const StabilityCase& c) { return !c.fast; });
  else std::erase_if(all, [](const StabilityCase& c) { return c.group == "sloshing" && c.name.rfind("2 s", 0) == 0; });
  return all;
}

}  // namespace dambreak::orchestration

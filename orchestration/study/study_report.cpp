#include "orchestration/study/study_report.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "api/render/pictures.hpp"
#include "engine/text/printf_string.hpp"

namespace dambreak::orchestration {

using nlohmann::json;

json validation_errors(const json& r) {
  json e = json::object();
  if (!r.is_object() || !r.contains("validation") || !r["validation"].is_object()) return e;
  const json& v = r["validation"];
  const std::string ref = v.value("reference", "");
  auto number = [](const json& o, const char* key) { return o.is_object() && o.contains(key) && o[key].is_number() ? o[key].get<double>() : NAN; };
  if (ref == "ritter" || ref == "stoker") {
    const json profiles = v.value("profiles", json::array());
    double l1 = profiles.empty() ? NAN : 0.0, linf = profiles.empty() ? NAN : 0.0, front = profiles.empty() ? NAN : 0.0;
    for (const auto& p : profiles) {  // a null (unmeasured) entry makes that error NaN: left out below
      l1 += number(p, "l1") / static_cast<double>(profiles.size());
      linf = std::max(linf, number(p, "linf"));
      front = std::max(front, std::abs(number(p, "front_error")));
    }
    e = {{"l1", l1}, {"linf", linf}, {"front", front}};
  } else if (ref == "martin-moyce") {
    e = {{"rms_dZ", number(v.value("clock_fit", json()), "rms_dZ")}};
  } else if (ref == "buchner") {
    e = {{"rms_dP", number(v.value("pressure_fit", json()), "rms_dP")}};
  }
  // An error that could not be measured (no sample covered the data) is stored as null: left out.
  json measured = json::object();
  for (const auto& [name, value] : e.items())
    if (value.is_number() && std::isfinite(value.get<double>())) measured[name] = value;
  return measured;
}

json study_quantities(const json& r) {
  json q = validation_errors(r);
  if (r.contains("front") && r["front"].is_object() && r["front"].contains("x") && r["front"]["x"].is_array() && !r["front"]["x"].empty() &&
      r["front"]["x"].back().is_number())
    q["front_end"] = r["front"]["x"].back();
  return q;
}

json richardson(double coarse, double medium, double fine, double ratio) {
  const double d_fine = medium - fine, d_coarse = coarse - medium;
  json e{{"values", {coarse, medium, fine}}, {"ratio", ratio}};
  if (d_fine == 0 && d_coarse == 0) {
    e["order"] = nullptr, e["extrapolated"] = fine, e["error_estimate"] = 0.0;
    e["reason"] = "the three rungs agree: nothing left to extrapolate";
    return e;
  }
  if (d_fine * d_coarse <= 0) {
    e["reason"] = "the differences between rungs change sign (oscillating, not monotone convergence): no Richardson estimate; the two finest differ by " +
                  std::to_string(std::abs(d_fine));
    return e;
  }
  const double p = std::log(d_coarse / d_fine) / std::log(ratio);
  e["order"] = p;
  if (!(p >= 0.5 && p <= 6)) {
    e["reason"] = "observed order " + std::to_string(p) + " is outside [0.5, 6]: the rungs are not in the asymptotic range; the two finest differ by " +
                  std::to_string(std::abs(d_fine));
    return e;
  }
  const double extrapolated = fine + (fine - medium) / (std::pow(ratio, p) - 1);
  e["extrapolated"] = extrapolated;
  e["error_estimate"] = std::abs(extrapolated - fine);
  return e;
}

namespace {

// Consecutive rungs of one variant: how much each quantity changed from the coarser to the finer.
json self_convergence(const json& rows) {
  json out = json::array();
  for (std::size_t k = 1; k < rows.size(); ++k) {
    if (rows[k]["variant"] != rows[k - 1]["variant"]) continue;
    json d = json::object();
    for (const auto& [name, v] : rows[k]["quantities"].items())
      if (rows[k - 1]["quantities"].contains(name)) d[name] = std::abs(v.get<double>() - rows[k - 1]["quantities"][name].get<double>());  // numbers only (study_quantities)
    out.push_back({{"variant", rows[k]["variant"]}, {"dx_coarse", rows[k - 1]["dx"]}, {"dx_fine", rows[k]["dx"]}, {"change", d}});
  }
  return out;
}

// The three finest rungs of each variant, every quantity through richardson().
json estimates(const json& rows) {
  json out = json::array();
  for (std::size_t end = 0; end < rows.size(); ++end) {
    const bool last_of_variant = end + 1 == rows.size() || rows[end + 1]["variant"] != rows[end]["variant"];
    if (!last_of_variant) continue;
    std::size_t begin = end;
    while (begin > 0 && rows[begin - 1]["variant"] == rows[end]["variant"]) --begin;
    json entry{{"variant", rows[end]["variant"]}, {"dx", rows[end]["dx"]}, {"quantities", json::object()}};
    if (end - begin < 2) {
      entry["reason"] = "fewer than three rungs: no Richardson estimate";
      out.push_back(entry);
      continue;
    }
    const json &c = rows[end - 2], &m = rows[end - 1], &f = rows[end];
    if (c["status"] != "completed" || m["status"] != "completed" || f["status"] != "completed") {
      entry["reason"] = "one of the three finest rungs did not complete: no Richardson estimate";
      out.push_back(entry);
      continue;
    }
    const double r1 = c["dx"].get<double>() / m["dx"].get<double>(), r2 = m["dx"].get<double>() / f["dx"].get<double>();
    for (const auto& [name, v] : f["quantities"].items()) {
      if (!c["quantities"].contains(name) || !m["quantities"].contains(name)) continue;
      if (std::abs(r1 / r2 - 1) > 0.01) {
        entry["quantities"][name] = {{"reason", "the three finest rungs do not refine by one constant ratio (" + std::to_string(r1) + ", " +
                                                    std::to_string(r2) + "): no Richardson estimate"}};
        continue;
      }
      entry["quantities"][name] = richardson(c["quantities"][name].get<double>(), m["quantities"][name].get<double>(), v.get<double>(), r2);
    }
    out.push_back(entry);
  }
  return out;
}

}  // namespace

json study_table(const std::vector<StudyRun>& runs) {
  json rows = json::array(), orders = json::array();
  for (std::size_t k = 0; k < runs.size(); ++k) {
    // A rung whose results are gone (its job deleted) has neither: it stays a row, marked missing.
    const json s = runs[k].result.is_object() ? runs[k].result.value("stats", json::object()) : json::object();
    rows.push_back({{"variant", runs[k].variant},
                    {"dx", runs[k].dx},
                    {"status", runs[k].result.is_object() ? runs[k].result.value("status", "missing") : "missing"},
                    {"particles", s.value("fluid_particles", 0.0) + s.value("wall_particles", 0.0)},
                    {"steps", s.value("steps", 0L)},
                    {"wall_seconds", s.value("wall_seconds", 0.0)},
                    {"errors", validation_errors(runs[k].result)},
                    {"quantities", study_quantities(runs[k].result)}});
    if (runs[k].predicted_seconds >= 0) rows.back()["predicted_seconds"] = runs[k].predicted_seconds;
  }
  for (std::size_t k = 1; k < rows.size(); ++k) {
    if (rows[k]["variant"] != rows[k - 1]["variant"]) continue;
    json p = json::object();
    const double ratio = std::log(rows[k - 1]["dx"].get<double>() / rows[k]["dx"].get<double>());
    for (const auto& [name, coarse] : rows[k - 1]["errors"].items()) {
      const double ec = coarse.get<double>(), ef = rows[k]["errors"].value(name, 0.0);
      p[name] = ec > 0 && ef > 0 ? json(std::log(ec / ef) / ratio) : json(nullptr);
    }
    orders.push_back({{"variant", rows[k]["variant"]}, {"dx_coarse", rows[k - 1]["dx"]}, {"dx_fine", rows[k]["dx"]}, {"order", p},
                      {"extra_seconds", rows[k]["wall_seconds"].get<double>() - rows[k - 1]["wall_seconds"].get<double>()}});
  }
  return {{"runs", rows}, {"orders", orders}, {"self_convergence", self_convergence(rows)}, {"estimates", estimates(rows)}};
}

namespace {
std::string named_numbers(const json& values, const char* format) {
  std::string out;
  for (const auto& [n, v] : values.items())
    out += (out.empty() ? "" : ", ") + (v.is_number() ? printf_string(format, n.c_str(), v.get<double>()) : printf_string("%s n/a", n.c_str()));
  return out;
}
std::string seconds(const json& v) {
  return printf_string("%.1f", v.get<double>());
}
}  // namespace

std::string study_markdown(const json& table) {
  std::ostringstream md;
  md << "| variant | dx [m] | status | particles | steps | wall [s] | predicted [s] | errors |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : table["runs"])
    md << "| " << r["variant"].dump() << " | " << r["dx"].get<double>() << " | " << r.value("status", "") << " | " << r["particles"].get<double>()
       << " | " << r["steps"] << " | " << seconds(r["wall_seconds"]) << " | " << (r.contains("predicted_seconds") ? seconds(r["predicted_seconds"]) : "")
       << " | " << named_numbers(r["errors"], "%s %.4f") << " |\n";
  md << "\nObserved orders between consecutive rungs, and how much each quantity changed (self-convergence):\n\n"
        "| variant | dx coarse -> fine | orders | change | extra wall time [s] |\n|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < table["orders"].size(); ++k) {
    const json& o = table["orders"][k];
    const json change = k < table.value("self_convergence", json::array()).size() ? table["self_convergence"][k]["change"] : json::object();
    md << "| " << o["variant"].dump() << " | " << o["dx_coarse"].get<double>() << " -> " << o["dx_fine"].get<double>() << " | "
       << named_numbers(o["order"], "%s %.2f") << " | " << named_numbers(change, "%s %.4g") << " | " << seconds(o["extra_seconds"]) << " |\n";
  }
  if (table.contains("estimates") && !table["estimates"].empty()) {
    md << "\nThe finest rung's error from the ladder itself (Richardson extrapolation of the three finest rungs):\n\n"
          "| variant | dx [m] | quantity | finest | order | extrapolated | error estimate | note |\n|---|---|---|---|---|---|---|---|\n";
    for (const auto& e : table["estimates"]) {
      if (e.contains("reason")) {
        md << "| " << e["variant"].dump() << " | " << e["dx"].get<double>() << " | | | | | | " << e["reason"].get<std::string>() << " |\n";
        continue;
      }
      for (const auto& [name, quantity] : e["quantities"].items()) {
        const json& q = quantity;  // a plain reference: clang 14 cannot capture a structured binding
        auto num = [&](const char* key) -> std::string {
          if (!q.contains(key) || !q[key].is_number()) return "";
          return printf_string("%.4g", q[key].get<double>());
        };
        const std::string finest = q.contains("values") ? printf_string("%.4g", q["values"][2].get<double>()) : "";
        md << "| " << e["variant"].dump() << " | " << e["dx"].get<double>() << " | " << name << " | " << finest << " | " << num("order") << " | "
           << num("extrapolated") << " | " << num("error_estimate") << " | " << q.value("reason", "") << " |\n";
      }
    }
  }
  return md.str();
}

std::string study_svg(const json& table) {
  std::vector<api::Series> curves;
  std::map<std::string, std::size_t> index;
  for (const auto& r : table["runs"]) {
    if (r.value("status", "") != "completed") continue;
    for (const auto& [name, v] : r["errors"].items()) {
      if (!v.is_number() || v.get<double>() <= 0) continue;
      const std::string label = (r["variant"].empty() ? std::string() : r["variant"].dump() + " ") + name;
      if (!index.count(label)) index[label] = curves.size(), curves.push_back({label, {}, {}});
      curves[index[label]].x.push_back(r["wall_seconds"].get<double>());
      curves[index[label]].y.push_back(v.get<double>());
    }
  }
  return api::svg_plot({"Error against run time", "wall time [s]", "error (see each curve's measure)", true, true}, curves);
}

}  // namespace dambreak::orchestration

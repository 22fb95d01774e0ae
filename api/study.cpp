#include "api/study.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace dambreak::api {

using nlohmann::json;

json validation_errors(const json& r) {
  json e = json::object();
  if (!r.contains("validation")) return e;
  const json& v = r["validation"];
  const std::string ref = v["reference"];
  if (ref == "ritter" || ref == "stoker") {
    double l1 = 0, linf = 0, front = 0;
    for (const auto& p : v["profiles"]) {
      l1 += p["l1"].get<double>() / v["profiles"].size();
      linf = std::max(linf, p["linf"].get<double>());
      front = std::max(front, std::abs(p["front_error"].get<double>()));
    }
    e = {{"l1", l1}, {"linf", linf}, {"front", front}};
  } else if (ref == "martin-moyce" && v.contains("clock_fit")) {
    e = {{"rms_dZ", v["clock_fit"]["rms_dZ"]}};
  } else if (ref == "buchner" && v.contains("pressure_fit")) {
    e = {{"rms_dP", v["pressure_fit"]["rms_dP"]}};
  }
  return e;
}

json study_table(const std::vector<StudyRun>& runs) {
  json rows = json::array(), orders = json::array();
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const json& s = runs[k].result["stats"];
    rows.push_back({{"variant", runs[k].variant},
                    {"dx", runs[k].dx},
                    {"status", runs[k].result["status"]},
                    {"particles", s["fluid_particles"].get<double>() + s["wall_particles"].get<double>()},
                    {"steps", s["steps"]},
                    {"wall_seconds", s["wall_seconds"]},
                    {"errors", validation_errors(runs[k].result)}});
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
  return {{"runs", rows}, {"orders", orders}};
}

std::string study_markdown(const json& table) {
  std::ostringstream md;
  md << "| variant | dx [m] | particles | steps | wall [s] | errors |\n|---|---|---|---|---|---|\n";
  for (const auto& r : table["runs"]) {
    std::string errors;
    char buf[64];
    for (const auto& [n, v] : r["errors"].items()) {
      std::snprintf(buf, sizeof buf, "%s %.4f", n.c_str(), v.get<double>());
      errors += (errors.empty() ? "" : ", ") + std::string(buf);
    }
    std::snprintf(buf, sizeof buf, "%.1f", r["wall_seconds"].get<double>());
    md << "| " << r["variant"].dump() << " | " << r["dx"].get<double>() << " | " << r["particles"].get<double>() << " | " << r["steps"]
       << " | " << buf << " | " << errors << " |\n";
  }
  md << "\nObserved orders between consecutive rungs:\n\n| variant | dx coarse -> fine | orders | extra wall time [s] |\n|---|---|---|---|\n";
  for (const auto& o : table["orders"]) {
    std::string orders;
    char buf[64];
    for (const auto& [n, v] : o["order"].items()) {
      if (v.is_null()) std::snprintf(buf, sizeof buf, "%s n/a", n.c_str());
      else std::snprintf(buf, sizeof buf, "%s %.2f", n.c_str(), v.get<double>());
      orders += (orders.empty() ? "" : ", ") + std::string(buf);
    }
    std::snprintf(buf, sizeof buf, "%.1f", o["extra_seconds"].get<double>());
    md << "| " << o["variant"].dump() << " | " << o["dx_coarse"].get<double>() << " -> " << o["dx_fine"].get<double>() << " | " << orders
       << " | " << buf << " |\n";
  }
  return md.str();
}

}  // namespace dambreak::api

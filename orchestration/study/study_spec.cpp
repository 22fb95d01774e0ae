#include "orchestration/study/study_spec.hpp"

#include <cmath>

#include "api/presets/presets.hpp"
#include "engine/scene/case_config.hpp"

namespace dambreak::orchestration {

using nlohmann::json;

const std::vector<VariantAxis>& variant_axes() {
  static const std::vector<VariantAxis> axes = {{"integrator", "/schemes/integrator"},
                                                {"kernel", "/schemes/kernel"},
                                                {"boundary", "/schemes/boundary"},
                                                {"viscosity", "/physics/viscosity"},
                                                {"shifting", "/schemes/shifting"},
                                                {"precision", "/schemes/pair_precision"}};
  return axes;
}

namespace {

bool is_axis(const std::string& key) {
  for (const auto& a : variant_axes())
    if (key == a.key) return true;
  return false;
}

double positive_number(const json& v, const std::string& pointer) {
  if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() <= 0) throw CaseError(pointer, "must be a number > 0");
  return v.get<double>();
}

}  // namespace

StudySpec parse_study_spec(const json& body) {
  if (!body.is_object()) throw CaseError("/", "a study is an object: {\"preset\" or \"case\", \"dx\" or \"budget_seconds\", \"variants\"}");
  for (const auto& [key, _] : body.items())
    if (key != "case" && key != "preset" && key != "set" && key != "dx" && key != "budget_seconds" && key != "rungs" && key != "variants")
      throw CaseError("/" + key, "unknown field '" + key + "' (case, preset, set, dx, budget_seconds, rungs, variants)");
  StudySpec spec;
  if (body.contains("case") == body.contains("preset")) throw CaseError("/case", "give either 'case' or 'preset' (with 'set')");
  if (body.contains("case")) {
    if (body.contains("set")) throw CaseError("/set", "'set' goes with 'preset'; put the values in the case itself");
    spec.base_case = api::case_from_body(body["case"]);
  } else {
    json named{{"preset", body["preset"]}};
    if (body.contains("set")) named["set"] = body["set"];
    spec.base_case = api::case_from_body(named);
  }
  if (body.contains("dx") == body.contains("budget_seconds")) throw CaseError("/dx", "give either 'dx' (the ladder) or 'budget_seconds'");
  if (body.contains("dx")) {
    const json& dx = body["dx"];
    if (!dx.is_array() || dx.size() < 2) throw CaseError("/dx", "must list at least two spacings, coarse to fine");
    if (dx.size() > kMaxStudyRuns) throw CaseError("/dx", "lists " + std::to_string(dx.size()) + " spacings; at most " + std::to_string(kMaxStudyRuns));
    for (std::size_t k = 0; k < dx.size(); ++k) {
      spec.dx.push_back(positive_number(dx[k], "/dx/" + std::to_string(k)));
      if (k > 0 && !(spec.dx[k] < spec.dx[k - 1])) throw CaseError("/dx/" + std::to_string(k), "each spacing must be finer than the one before");
    }
    if (body.contains("rungs")) throw CaseError("/rungs", "'rungs' goes with 'budget_seconds'; 'dx' gives the rungs itself");
  } else {
    spec.budget_seconds = positive_number(body["budget_seconds"], "/budget_seconds");
    if (*spec.budget_seconds > kMaxBudgetSeconds) throw CaseError("/budget_seconds", "at most 86400 s (a day)");
    if (body.contains("rungs")) {
      const json& r = body["rungs"];
      if (!r.is_number_integer() || r.get<long>() < 2 || r.get<long>() > 6) throw CaseError("/rungs", "must be an integer from 2 to 6");
      spec.rungs = r.get<int>();
    }
  }
  if (body.contains("variants")) {
    const json& v = body["variants"];
    if (!v.is_object()) throw CaseError("/variants", "must be an object such as {\"integrator\": [\"beeman\", \"symplectic\"]}");
    for (const auto& [key, values] : v.items()) {
      const std::string pointer = "/variants/" + key;
      if (!is_axis(key)) throw CaseError(pointer, "unknown variant '" + key + "' (integrator, kernel, boundary, viscosity, shifting, precision)");
      if (!values.is_array() || values.empty()) throw CaseError(pointer, "must be a non-empty list of names");
      if (values.size() > kMaxStudyRuns) throw CaseError(pointer, "lists " + std::to_string(values.size()) + " names; at most " + std::to_string(kMaxStudyRuns));
      std::vector<std::string> names;
      for (std::size_t k = 0; k < values.size(); ++k) {
        if (!values[k].is_string()) throw CaseError(pointer + "/" + std::to_string(k), "must be a name");
        names.push_back(values[k]);
      }
      spec.variants.emplace_back(key, std::move(names));
    }
  }
  // Each factor is at most kMaxStudyRuns and the product stops growing past it: no overflow.
  std::size_t runs = spec.dx.empty() ? static_cast<std::size_t>(spec.rungs) : spec.dx.size();
  for (const auto& [_, names] : spec.variants) {
    runs *= names.size();
    if (runs > kMaxStudyRuns)
      throw CaseError("/variants", "the study would run more than " + std::to_string(kMaxStudyRuns) + " cases (variant combinations x rungs); at most " +
                                       std::to_string(kMaxStudyRuns));
  }
  return spec;
}

std::vector<json> variant_combinations(const StudySpec& spec) {
  std::vector<json> out{json::object()};
  for (const auto& [key, names] : spec.variants) {
    std::vector<json> next;
    for (const json& partial : out)
      for (const auto& name : names) {
        json v = partial;
        v[key] = name;
        next.push_back(std::move(v));
      }
    out = std::move(next);
  }
  return out;
}

json rung_case(const StudySpec& spec, const json& variant, double dx) {
  json c = spec.base_case;
  for (const auto& axis : variant_axes())
    if (variant.contains(axis.key)) c[json::json_pointer(axis.pointer)] = variant[axis.key];
  c["resolution"]["dx"] = dx;
  // A study compares errors and run times: frames would cost memory and time that nothing reads.
  if (c.contains("outputs") && c["outputs"].is_object()) c["outputs"].erase("frames");
  return c;
}

}  // namespace dambreak::orchestration

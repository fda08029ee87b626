// Reader of the Monte Carlo dispersions section (paper §4.3, Table 3; docs/monte_carlo.md).

#include "scenario/dispersion_names.hpp"
#include "scenario/read_sections.hpp"

namespace mast::detail {

void read_dispersions(JsonObject& top, Scenario& sc) {
  Diagnostics& diag = top.diagnostics();
  const nlohmann::json* arr = top.array("dispersions", false);
  if (arr == nullptr) return;
  for (size_t i = 0; i < arr->size(); ++i) {
    JsonObject o((*arr)[i], "/dispersions/" + std::to_string(i), diag);
    if (!o.valid()) continue;
    DispersionEntry e;
    bool ok = true;
    const auto target = o.string("target", true);
    if (target && target->empty()) {
      o.error("target", "must not be empty (\"*\" matches every body)");
      ok = false;
    }
    ok = ok && target.has_value();
    e.target = target.value_or("");
    const auto param = o.string("parameter", true);
    if (param) {
      if (const auto p = dispersed_parameter_from_name(*param)) {
        e.parameter = *p;
      } else {
        o.error("parameter", "unknown parameter \"" + *param + "\" (parameters: " +
                                 dispersed_parameter_names() + ")");
        ok = false;
      }
    } else {
      ok = false;
    }
    const auto sigma = o.number("sigma", true);
    if (!o.check_non_negative("sigma", sigma) || !sigma) ok = false;
    e.sigma = sigma.value_or(0.0);
    e.relative = o.boolean("relative", false).value_or(false);
    if (e.relative && param && *param == "attitude_deg") {
      o.error("relative", "attitude_deg has no nominal to be relative to: give sigma in deg");
      ok = false;
    }
    const auto k = o.number("truncate_sigma", false);
    if (k && !(*k >= kMinTruncateSigma)) {
      // P(|z| <= k) is about 0.8 k for a small k: a tiny k would resample for ever
      o.error("truncate_sigma", "must be >= " + format_number(kMinTruncateSigma) +
                                    " (got " + format_number(*k) + "): only a fraction " +
                                    "P(|z| <= k) ~ 0.8 k of the draws would be kept");
      ok = false;
    }
    e.truncate_sigma = k.value_or(0.0);
    o.finish();
    if (!ok) continue;

    // the pattern must match a body, and the parameter apply to one of the matches
    std::vector<std::string> names{sc.upper_stage.name};
    for (const PayloadSpec& p : sc.payloads) names.push_back(p.name);
    bool matched = false, applies = false;
    for (size_t b = 0; b < names.size(); ++b) {
      if (!pattern_matches(e.target, names[b])) continue;
      matched = true;
      applies = applies || !dispersion_value_names(sc, e, static_cast<int>(b)).empty();
    }
    if (!matched) {
      std::string list;
      for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
      o.error("target", "\"" + e.target + "\" matches no body (bodies: " + list + ")");
      continue;
    }
    if (!applies) {
      o.error("parameter", std::string("\"") + dispersed_parameter_name(e.parameter) +
                               "\" applies to none of the bodies \"" + e.target +
                               "\" matches (t_sep_s, t_act_s: attached payloads; stroke_m, "
                               "f_k_n: stroke actuators; f_max_n: cosine actuators; attitude_deg, "
                               "rate_body_dps: the upper stage and payloads free from the start; "
                               "aocs_*: the upper stage when the scenario has an AOCS)");
      continue;
    }
    sc.dispersions.entries.push_back(e);
  }
}

}  // namespace mast::detail

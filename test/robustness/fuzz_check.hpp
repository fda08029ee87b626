#pragma once
// What the scenario fuzzer checks on every input (fuzz/scenario_fuzz.cpp), shared with the
// regression test of the inputs it found (test/robustness/fuzz_regressions_test.cpp): the
// loader never crashes; it either returns a scenario and no errors, or errors and no scenario;
// every error has a message and a JSON Pointer path ("" or starting with "/"); a scenario it
// accepts assembles into finite, positive mass properties with a positive-definite inertia.
// Returns "" when everything holds, else what broke.

#include <cmath>
#include <string>

#include "dynamics/mass_properties.hpp"
#include "scenario/assembly.hpp"
#include "scenario/load_scenario.hpp"

namespace mast::fuzz {

inline std::string check_mass(const char* what, const MassProperties& m) {
  if (!(std::isfinite(m.mass_kg) && m.mass_kg > 0.0)) return std::string(what) + ": mass not finite";
  if (!m.cog_body_m.allFinite()) return std::string(what) + ": CoG not finite";
  if (!inertia_violation(m.inertia_cog_kgm2).empty())
    return std::string(what) + ": " + inertia_violation(m.inertia_cog_kgm2);
  return "";
}

inline std::string check_scenario_text(const std::string& text, const std::string& base_dir) {
  const LoadResult r = load_scenario_text(text, base_dir);
  if (r.ok() != r.errors.empty()) return "ok() disagrees with the error list";
  for (const Diagnostic& d : r.errors) {
    if (d.message.empty()) return "an error without a message";
    if (!d.path.empty() && d.path[0] != '/') return "an error path that is not a JSON Pointer: " + d.path;
    if (format_diagnostic(d).empty()) return "an empty formatted error";
  }
  if (!r.ok()) return "";
  const Scenario& sc = *r.scenario;
  for (const MassPart& p : upper_stage_parts(sc)) {
    const std::string bad = check_mass(p.name.c_str(), p.mass);
    if (!bad.empty()) return bad;
  }
  std::string bad = check_mass("upper stage", upper_stage_mass(sc));
  if (bad.empty()) bad = check_mass("upper composite", upper_composite_mass(sc));
  if (!bad.empty()) return bad;
  for (const Shape& s : upper_stage_shapes(sc))
    if (!s.placement.pos_m.allFinite()) return "a structure shape placed at a non-finite position";
  for (const PayloadSpec& p : sc.payloads) {
    if (!p.attachment) continue;
    const Placement pl = attached_placement(*p.attachment);
    if (!pl.pos_m.allFinite() || !pl.quat_child_to_parent.coeffs().allFinite())
      return "payload " + p.name + ": non-finite attached placement";
  }
  return "";
}

}  // namespace mast::fuzz

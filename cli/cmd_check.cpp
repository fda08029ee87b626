// mast check SCENARIO

#include <cstdio>
#include <cstdlib>

#include "commands.hpp"
#include "core/printable.hpp"
#include "scenario/assembly.hpp"
#include "scenario/load_scenario.hpp"

namespace mast::cli {

namespace {
constexpr const char* kHelp =
    "usage: mast check SCENARIO\n"
    "\n"
    "Validates a scenario file (scenarios/SCHEMA.md). Prints every error with its JSON path\n"
    "and exits 2, or prints \"ok\" with a one-line summary, the assembled upper stage (mass,\n"
    "CoG and inertia of every part and of the whole) and the routing table, and exits 0.\n";
}

bool parse_positive(const std::string& s, double& out) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0' || !(v > 0.0)) return false;
  out = v;
  return true;
}

void print_load_errors(const std::string& source, const std::vector<Diagnostic>& errors) {
  for (const Diagnostic& d : errors)
    std::fprintf(stderr, "%s: %s\n", printable(source).c_str(), format_diagnostic(d).c_str());
  std::fprintf(stderr, "%s: %zu error%s\n", printable(source).c_str(), errors.size(),
               errors.size() == 1 ? "" : "s");
}

namespace {

void print_inertia(const char* label, const MassProperties& m) {
  const Mat3& i = m.inertia_cog_kgm2;
  std::printf("  %-26s %10.3f kg  CoG [%8.4f %8.4f %8.4f] m\n", label, m.mass_kg,
              m.cog_body_m.x(), m.cog_body_m.y(), m.cog_body_m.z());
  std::printf("  %-26s Ixx %9.3f  Iyy %9.3f  Izz %9.3f  Ixy %8.3f  Ixz %8.3f  Iyz %8.3f kg m^2\n",
              "", i(0, 0), i(1, 1), i(2, 2), i(0, 1), i(0, 2), i(1, 2));
}

}  // namespace

void print_assembly(const Scenario& sc) {
  std::printf("\nupper stage assembly (upper-stage body frame; inertia about each CoG):\n");
  std::printf("  %-18s %-10s %10s %9s %9s %9s\n", "part", "kind", "mass_kg", "cog_x_m", "cog_y_m",
              "cog_z_m");
  for (const MassPart& p : upper_stage_parts(sc))
    std::printf("  %-18s %-10s %10.3f %9.4f %9.4f %9.4f\n", p.name.c_str(), p.kind.c_str(),
                p.mass.mass_kg, p.mass.cog_body_m.x(), p.mass.cog_body_m.y(),
                p.mass.cog_body_m.z());
  print_inertia("upper stage", upper_stage_mass(sc));
  print_inertia("upper composite at t = 0", upper_composite_mass(sc));
}

void print_routing(const Scenario& sc) {
  std::printf("\nrouting:\n  %-20s %-12s %-14s %-12s %10s  %s\n", "payload", "module", "point",
              "type", "t_sep_s", "sequence");
  for (const PayloadSpec& p : sc.payloads) {
    if (!p.attachment) {
      std::printf("  %-20s %-12s %-14s %-12s %10s  %s\n", p.name.c_str(), "-", "-", "free", "-",
                  "");
      continue;
    }
    // a payload without routing sits at its own attachment point (upper-stage frame)
    std::string module = p.route_module.empty() ? "-" : p.route_module;
    std::string point = p.route_point;
    if (p.route_module.empty()) {
      const Vec3& x = p.attachment->point_us_m;
      char buf[64];
      std::snprintf(buf, sizeof buf, "at [%g, %g, %g] m", x.x(), x.y(), x.z());
      point = buf;
    }
    if (!p.dispenser.empty()) {
      module = "dispenser";
      point = p.dispenser + "/" + std::to_string(p.slot);
    }
    const char* type =
        p.separation.type == SeparationType::kLongitudinal ? "longitudinal" : "lateral";
    std::printf("  %-20s %-12s %-14s %-12s %10.3f  %s\n", p.name.c_str(), module.c_str(),
                point.c_str(), type, p.separation.t_sep_s, p.separation.sequence.c_str());
  }
  for (const DispenserSpec& d : sc.dispensers) {
    const std::string where = d.route_module.empty()
                                  ? "at its own pose"
                                  : "on " + d.route_module + " " + d.route_point;
    std::printf("  dispenser %-10s %s, %zu slot%s, rail %.3f m\n", d.name.c_str(), where.c_str(),
                d.slots_m.size(), d.slots_m.size() == 1 ? "" : "s", d.rail_length_m);
  }
}

int cmd_check(const std::vector<std::string>& args) {
  if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
    std::fputs(kHelp, stdout);
    return kOk;
  }
  if (args.size() != 1 || args[0].starts_with("-")) {
    std::fputs(kHelp, stderr);
    return kUsage;
  }
  const LoadResult r = load_scenario_file(args[0]);
  if (!r.ok()) {
    print_load_errors(args[0], r.errors);
    return kInvalidInput;
  }
  const Scenario& sc = *r.scenario;
  int attached = 0;
  for (const auto& p : sc.payloads) attached += p.attachment ? 1 : 0;
  std::printf("ok: %s: %zu bodies (upper stage + %zu payloads, %d attached), t_end %g s\n",
              sc.name.c_str(), sc.payloads.size() + 1, sc.payloads.size(), attached,
              sc.sim.t_end_s);
  print_assembly(sc);
  print_routing(sc);
  return kOk;
}

}  // namespace mast::cli

#include "sim/events.hpp"

#include <sstream>

#include "scenario/scenario.hpp"

namespace mast {

const char* event_kind_name(EventKind k) {
  switch (k) {
    case EventKind::kSeparationCommand:
      return "separation_command";
    case EventKind::kJointDestroyed:
      return "joint_destroyed";
    case EventKind::kActuatorStart:
      return "actuator_start";
    case EventKind::kActuatorEnd:
      return "actuator_end";
    case EventKind::kRailExit:
      return "rail_exit";
    case EventKind::kFreeFlight:
      return "free_flight";
    case EventKind::kAttitudeMode:
      return "attitude_mode";
    case EventKind::kManoeuvreStart:
      return "manoeuvre_start";
    case EventKind::kManoeuvreEnd:
      return "manoeuvre_end";
    case EventKind::kCollision:
      return "collision";
  }
  return "unknown";
}

namespace {

// a number as the texts write it (6 significant digits unless told)
std::string num(double v, int precision = 6) {
  std::ostringstream s;
  s.precision(precision);
  s << v;
  return s.str();
}

}  // namespace

std::string event_body_name(const Scenario& sc, int body) {
  if (body < 0 || static_cast<std::size_t>(body) > sc.payloads.size()) return "";
  return body == 0 ? sc.upper_stage.name : sc.payloads[static_cast<std::size_t>(body) - 1].name;
}

std::string event_detail(const Event& e) {
  const double* v = e.value;
  const std::string actuator = "actuator " + std::to_string(e.index);
  const bool cosine = e.variant == EventVariant::kCosine;
  switch (e.kind) {
    case EventKind::kSeparationCommand:
      if (e.variant == EventVariant::kHost) return "commanded by the host";
      return "release after t_act = " + num(v[0]) + " s";
    case EventKind::kJointDestroyed:
      return "attachment drift " + num(v[0]) + " m";
    case EventKind::kActuatorStart:
      return actuator + (cosine ? " (cosine) F_max " + num(v[0]) + " N for " + num(v[1]) + " s"
                                : " (stroke) F_k " + num(v[0]) + " N over " + num(v[1]) + " m");
    case EventKind::kActuatorEnd:
      return actuator + (cosine ? " (cosine) impulse " + num(v[0]) + " N s"
                                : " (stroke) end of stroke " + num(v[0]) + " m at t = " +
                                      num(v[1], 12) + " s");
    case EventKind::kRailExit:
      return "left the rail at t = " + num(v[0], 12) + " s, " + num(v[1]) + " m/s along it";
    case EventKind::kFreeFlight:
      return "separation velocity " + num(v[0]) + " m/s, tip-off " + num(v[1]) + " deg/s";
    case EventKind::kAttitudeMode:
      return std::string("attitude mode ") + attitude_mode_name(static_cast<AttitudeMode>(e.index));
    case EventKind::kManoeuvreStart:
      if (e.variant == EventVariant::kBoost)
        return "boost " + num(v[0]) + " N for " + num(v[1]) + " s";
      return "delta-v " + num(v[0]) + " m/s, burn " + num(v[1]) + " s";
    case EventKind::kManoeuvreEnd:
      return "achieved delta-v " + num(v[0], 9) + " m/s";
    case EventKind::kCollision:
      return "contact at ECI [" + num(v[0], 9) + ", " + num(v[1], 9) + ", " + num(v[2], 9) +
             "] m, surface distance " + num(v[3], 9) + " m, relative velocity " + num(v[4], 9) +
             " m/s";
  }
  return "";
}

}  // namespace mast

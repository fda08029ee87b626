#pragma once
// Events a run raises (events.csv, summary.json).

#include <string>

namespace mast {

struct Scenario;

enum class EventKind {
  /// A payload's separation command.
  kSeparationCommand,
  /// The fixed joint holding a payload is destroyed (release; actuators start).
  kJointDestroyed,
  /// A separation actuator starts pushing.
  kActuatorStart,
  /// A separation actuator has delivered its impulse or stroke.
  kActuatorEnd,
  /// A CubeSat has travelled its dispenser rail and left the slider joint.
  kRailExit,
  /// A payload is free (no joint, no actuator): its separation velocity is final.
  kFreeFlight,
  /// The AOCS switches the upper stage's attitude mode.
  kAttitudeMode,
  /// An orbit manoeuvre (boost, delta-v burn) starts.
  kManoeuvreStart,
  /// An orbit manoeuvre ends.
  kManoeuvreEnd,
  /// Two bodies' surfaces came within the collision threshold (the run stops unless told to
  /// continue).
  kCollision,
};

/// The name of an event kind as written to the outputs ("separation", ...).
const char* event_kind_name(EventKind k);

/// What an event's numbers mean beyond its kind (the variant of its detail text).
enum class EventVariant {
  kNone,
  /// separation_command: commanded by the timeline (value 0: t_act, s) or by the host.
  kTimeline,
  kHost,
  /// actuator_start / actuator_end: the actuator's model.
  kCosine,
  kStroke,
  /// manoeuvre_start: a boost (values: thrust N, duration s) or a delta-v burn (|dv| m/s,
  /// burn duration s).
  kBoost,
  kDeltaV,
};

/// What a run raised: indices and numbers only; the text of events.csv and summary.json is
/// formatted when written (event_detail).
struct Event {
  /// Simulation time, s.
  double t_s = 0.0;
  EventKind kind = EventKind::kSeparationCommand;
  EventVariant variant = EventVariant::kNone;
  /// The body the event is about: 0 is the upper stage, then the payloads in scenario order.
  int body = 0;
  /// The other body involved, or -1 (for a separation or an AOCS event: the upper stage).
  int other = -1;
  /// The actuator (actuator_*), the attitude mode (attitude_mode: an AttitudeMode) or the
  /// orbit command (manoeuvre_*), else -1.
  int index = -1;
  /// The numbers of the detail, in its order (units there):
  ///   separation_command (timeline): t_act_s | joint_destroyed: attachment drift m |
  ///   actuator_start: F_max N, t_impulse s (cosine) or F_k N, stroke m (stroke) |
  ///   actuator_end: total impulse N s (cosine) or stroke m, end time s (stroke) |
  ///   rail_exit: exit time s, speed along the rail m/s | free_flight: separation velocity
  ///   m/s, tip-off deg/s | manoeuvre_start: see EventVariant | manoeuvre_end: achieved
  ///   delta-v m/s | collision: contact point ECI x, y, z m, surface distance m, relative
  ///   velocity m/s.
  double value[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
};

/// The name of an event's body or other body ("" for -1 or an index the scenario does not
/// have).
std::string event_body_name(const Scenario& sc, int body);
/// The detail text of an event ("separation velocity 0.853 m/s, tip-off 1.2 deg/s").
std::string event_detail(const Event& e);

}  // namespace mast

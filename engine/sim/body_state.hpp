#pragma once
// Where the bodies of a run are: the queries every stage shares, over (model, data). A body's
// state follows from its group's (sim_data.hpp); nothing here changes the run.

#include <initializer_list>
#include <string>

#include "sim/sim_data.hpp"
#include "sim/sim_model.hpp"

namespace mast {

/// A body's name: index 0 is the upper stage, then the payloads in scenario order.
const std::string& body_name(const Scenario& sc, int body);
/// Index of a body by name, or -1.
int body_index(const Scenario& sc, const std::string& name);

/// Mass properties of a group from its members' (in the group frame).
void recompute_group_mass(const SimData& d, Group& g);

/// Position and velocity (relative frame) of a point fixed in a group, given in the group
/// frame, m and m/s.
Vec3 world_point(const Group& g, const Vec3& point_group_m);
Vec3 world_point_velocity(const Group& g, const Vec3& point_group_m);

/// Group gi's state now (relative frame): a free body on its own clock has its attitude filled
/// in from its clock when first asked since its last step (Group::attitude_due_s).
const RigidState& group_state(const SimData& d, int gi);
/// Fills in the attitude of every such group (before a reader that takes Group::state as it is).
void complete_group_states(const SimData& d);
/// A body's kinematics for the clearance checks into k: a free body on its own clock or one
/// riding in a group without its attitude (k.attitude false: quat, origin_m, rate_eci_radps
/// left as they are, unread until filled in), else body_kinematics; with the angular velocity
/// of the body's group in ECI axes given (its quaternion applied to its body rate), for a loop
/// over many bodies riding in one group.
void body_translation_kinematics(const SimData& d, int body, BodyKinematics& k);
void body_translation_kinematics(const SimData& d, int body, const Vec3& group_rate_eci,
                                 BodyKinematics& k);
/// Places body b in its group at p (its own mass set): in_group and cog_in_group_m.
void set_placement(BodySlot& slot, const Placement& p);
/// The rest of a body's kinematics at t_s from its group's clock (its attitude at t_s).
void complete_kinematics(const SimData& d, int body, double t_s, BodyKinematics& k);

/// A body's CoG state when its group is in group_state (relative frame).
RigidState body_state_from(const SimData& d, int body, const RigidState& group_state);
/// A body's CoG state now, relative frame.
RigidState body_state_relative(const SimData& d, int body);
/// A body's CoG state now, ECI.
BodyStateEci body_state_eci(const SimData& d, int body);
/// ECI position of a point fixed in a body, given in that body's frame, m.
Vec3 body_point_eci(const SimData& d, int body, const Vec3& point_body_m);
/// What the clearance checks see of a body when its group is in group_state.
BodyKinematics body_kinematics(const SimData& d, int body, const RigidState& group_state);
/// Separation phase of a body (kFree for the upper stage and free fliers).
PayloadPhase payload_phase(const SimData& d, int body);
/// Total linear and angular momentum of all bodies about the reference point.
Momentum total_momentum(const SimData& d);

/// The rigid body the AOCS controls and thrust, drag and dv act on: the upper composite
/// (group 0), or in brute force the stack.
const RigidState& control_state(const SimModel& m, const SimData& d);
const InertialParams& control_inertial(const SimModel& m, const SimData& d);

/// Puts an action on the calendar.
void schedule_action(SimData& d, double t_s, ActionKind kind, int body, int index = 0);
/// Records an event about a body now (the other body is the upper stage): its variant, index
/// and numbers (sim/events.hpp says what they mean per kind).
void add_event(SimData& d, EventKind kind, int body, EventVariant variant = EventVariant::kNone,
               int index = -1, std::initializer_list<double> values = {});
/// A number as the messages write it (6 significant digits unless told).
std::string event_number(double v, int precision = 6);

}  // namespace mast

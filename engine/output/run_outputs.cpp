#include "output/run_outputs.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/orbital_elements.hpp"
#include "output/csv_line.hpp"
#include "output/geometry_json.hpp"
#include "output/pair_samples_csv.hpp"
#include "output/reapproach_json.hpp"
#include "sim/requirements.hpp"

namespace mast {

namespace {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

nlohmann::ordered_json vec_json(const Vec3& v) { return nlohmann::ordered_json::array({v.x(), v.y(), v.z()}); }

}  // namespace

namespace {

// a streamed file goes to PATH.part and is renamed to PATH when it is complete
std::FILE* open_part(const std::string& path) {
  const std::string part = path + ".part";
  std::FILE* f = std::fopen(part.c_str(), "w");
  if (f == nullptr)
    throw std::runtime_error("cannot write " + part + ": " + std::strerror(errno));
  return f;
}

// a write that failed (disk full, file size limit) ends the run at once, not at close()
void check_written(std::FILE* f, const std::string& path) {
  if (std::ferror(f))
    throw std::runtime_error("cannot write " + path + ".part: " + std::strerror(errno));
}

// closes PATH.part without the rename (it stays PATH.part: not finished)
void abandon_part(std::FILE*& f) {
  if (f != nullptr) std::fclose(f);
  f = nullptr;
}

// closes PATH.part and renames it to PATH; false (errno set) when either fails
bool finish_part(std::FILE*& f, const std::string& path) {
  if (f == nullptr) return true;
  const bool written = std::ferror(f) == 0;
  const bool closed = std::fclose(f) == 0;
  f = nullptr;
  if (!written || !closed) return false;
  return std::rename((path + ".part").c_str(), path.c_str()) == 0;
}

}  // namespace

TrajectoryCsvWriter::TrajectoryCsvWriter(const std::string& path) : path_(path) {
  f_ = open_part(path);
  std::fputs(
      "t_s,body,pos_eci_x_m,pos_eci_y_m,pos_eci_z_m,vel_eci_x_mps,vel_eci_y_mps,vel_eci_z_mps,"
      "quat_body_to_eci_w,quat_body_to_eci_x,quat_body_to_eci_y,quat_body_to_eci_z,"
      "rate_body_x_dps,rate_body_y_dps,rate_body_z_dps,aocs_torque_body_x_nm,"
      "aocs_torque_body_y_nm,aocs_torque_body_z_nm,thrust_eci_x_n,thrust_eci_y_n,thrust_eci_z_n\n",
      f_);
}

TrajectoryCsvWriter::~TrajectoryCsvWriter() { finish_part(f_, path_); }

void TrajectoryCsvWriter::close() {
  if (!finish_part(f_, path_))
    throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
}

void TrajectoryCsvWriter::sample(const Simulation& sim) {
  for (int i = 0; i < sim.body_count(); ++i) {
    const BodyStateEci s = sim.body_state_eci(i);
    const Vec3 w = s.rate_body_radps * kRadToDeg;
    const Quat& q = s.quat_body_to_eci;
    const Vec3 tq = i == 0 ? sim.aocs_torque_body_nm() : Vec3::Zero();
    const Vec3 f = i == 0 ? sim.thrust_eci_n() : Vec3::Zero();
    CsvLine& l = line_;
    l.general(sim.time_s(), 9).sep().text(csv_field(sim.body_name(i)));
    for (int k = 0; k < 3; ++k) l.sep().fixed(s.pos_eci_m[k], 6);
    for (int k = 0; k < 3; ++k) l.sep().fixed(s.vel_eci_mps[k], 9);
    l.sep().fixed(q.w(), 12).sep().fixed(q.x(), 12).sep().fixed(q.y(), 12).sep().fixed(q.z(), 12);
    for (int k = 0; k < 3; ++k) l.sep().general(w[k], 9);
    for (int k = 0; k < 3; ++k) l.sep().general(tq[k], 6);
    for (int k = 0; k < 3; ++k) l.sep().general(f[k], 6);
    l.sep('\n').write(f_);
    ++rows_;
  }
  check_written(f_, path_);
}

void TrajectoryCsvWriter::abandon() { abandon_part(f_); }

const char* run_status_name(RunStatus s) {
  switch (s) {
    case RunStatus::kCompleted:
      return "completed";
    case RunStatus::kCollision:
      return "collision";
    case RunStatus::kNumericalFailure:
      return "numerical_failure";
  }
  return "unknown";
}

PairsCsvWriter::PairsCsvWriter(const std::string& path) : path_(path) {
  f_ = open_part(path);
  std::fputs("t_s,body_a,body_b,cog_distance_m,surface_distance_m,surface_exact,range_rate_mps,"
             "flags\n",
             f_);
}

PairsCsvWriter::~PairsCsvWriter() { finish_part(f_, path_); }

void PairsCsvWriter::close() {
  if (!finish_part(f_, path_))
    throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
}

void PairsCsvWriter::sample(const Simulation& sim) {
  const double report = sim.scenario().collision.report_distance_m;
  for (const PairState& p : sim.clearance().pairs()) {
    if (!p.active || !(p.cog_distance_m < report)) continue;
    line_.general(sim.time_s(), 9).sep().text(csv_field(sim.body_name(p.a))).sep();
    line_.text(csv_field(sim.body_name(p.b))).sep().fixed(p.cog_distance_m, 6).sep();
    line_.fixed(p.surface_distance_m, 6).sep().integer(p.surface_exact ? 1 : 0).sep();
    line_.fixed(p.range_rate_mps, 6).sep().integer(p.flags).sep('\n').write(f_);
  }
  check_written(f_, path_);
}

void PairsCsvWriter::abandon() { abandon_part(f_); }

void write_file_atomically(const std::string& path, const std::string& text) {
  // a temporary of this process next to the target, flushed to the disk, then renamed over
  // it: a reader (or a crash) sees the old file or the new one, never a part of one
  const std::string tmp = path + ".tmp." + std::to_string(static_cast<long>(getpid()));
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write " + tmp + ": " + std::strerror(errno));
  std::size_t off = 0;
  while (off < text.size()) {
    const ssize_t k = ::write(fd, text.data() + off, text.size() - off);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) {
      const int e = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      throw std::runtime_error("cannot write " + tmp + ": " + std::strerror(e));
    }
    off += static_cast<std::size_t>(k);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot write " + tmp + ": " + std::strerror(e));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot rename " + tmp + " to " + path + ": " + std::strerror(e));
  }
}

std::string events_csv(const Scenario& sc, const std::vector<Event>& events) {
  std::ostringstream s;
  s.precision(12);
  s << "t_s,event,body,other,detail\n";
  for (const Event& e : events)
    s << e.t_s << ',' << event_kind_name(e.kind) << ',' << csv_field(event_body_name(sc, e.body))
      << ',' << csv_field(event_body_name(sc, e.other)) << ',' << csv_field(event_detail(e))
      << '\n';
  return s.str();
}

std::string separations_csv(const Simulation& sim) {
  std::ostringstream s;
  s.precision(10);
  s << "payload,t_command_s,t_release_s,t_rail_exit_s,t_free_s,dv_mps,dv_eci_x_mps,dv_eci_y_mps,"
       "dv_eci_z_mps,dv_att_x_mps,dv_att_y_mps,dv_att_z_mps,tipoff_x_dps,tipoff_y_dps,"
       "tipoff_z_dps,tipoff_rel_x_dps,tipoff_rel_y_dps,tipoff_rel_z_dps,attachment_drift_m\n";
  for (const SeparationResult& r : sim.separations()) {
    const Vec3 w = r.rate_body_radps * kRadToDeg, wr = r.rate_rel_body_radps * kRadToDeg;
    s << csv_field(sim.body_name(r.body)) << ',' << r.t_command_s << ',' << r.t_release_s << ','
      << r.t_rail_exit_s << ',' << r.t_free_s << ',' << r.rel_vel_eci_mps.norm() << ','
      << r.rel_vel_eci_mps.x() << ',' << r.rel_vel_eci_mps.y() << ',' << r.rel_vel_eci_mps.z()
      << ',' << r.rel_vel_attachment_mps.x() << ',' << r.rel_vel_attachment_mps.y() << ','
      << r.rel_vel_attachment_mps.z() << ',' << w.x() << ',' << w.y() << ',' << w.z() << ','
      << wr.x() << ',' << wr.y() << ',' << wr.z() << ',' << r.attachment_drift_m << '\n';
  }
  return s.str();
}

// (the numbers as an ostream of that precision writes them, "%.Ng", with std::to_chars: the
// 20,000 rows of a vega_ssms run's joint loads cost 10 % of the run through an ostringstream)
std::string joint_loads_csv(const Simulation& sim) {
  std::string out =
      "t_s,payload,joint_active,force_body_x_n,force_body_y_n,force_body_z_n,"
      "torque_interface_x_nm,torque_interface_y_nm,torque_interface_z_nm\n";
  CsvLine row;
  for (const JointLoadSample& j : sim.joint_loads()) {
    row.general(j.t_s, 10).sep().text(csv_field(sim.body_name(j.body))).sep();
    row.integer(j.joint_active ? 1 : 0);
    for (int i = 0; i < 3; ++i) row.sep().general(j.force_body_n[i], 10);
    for (int i = 0; i < 3; ++i) row.sep().general(j.torque_interface_body_nm[i], 10);
    row.sep('\n').append_to(out);
  }
  return out;
}

std::string actuator_forces_csv(const Simulation& sim) {
  std::string out = "t_s,payload,actuator,force_n,impulse_ns\n";
  CsvLine row;
  for (const ActuatorForceSample& a : sim.actuator_forces()) {
    row.general(a.t_s, 12).sep().text(csv_field(sim.body_name(a.body))).sep().integer(a.actuator);
    row.sep().general(a.force_n, 12).sep().general(a.impulse_ns, 12).sep('\n').append_to(out);
  }
  return out;
}

std::string summary_json(const Simulation& sim, const RunInfo& info) {
  using json = nlohmann::ordered_json;
  const Scenario& sc = sim.scenario();
  json j;
  j["scenario"] = sc.name;
  // t = 0 as UTC (null: J2000), for mast export and other tools
  j["epoch_utc"] = sc.epoch_utc.empty() ? json(nullptr) : json(sc.epoch_utc);
  j["status"] = run_status_name(info.status);
  if (!info.message.empty()) j["message"] = info.message;
  j["t_end_s"] = sc.sim.t_end_s;
  j["simulated_time_s"] = sim.time_s();
  j["wall_time_s"] = info.wall_time_s;
  j["real_time_factor"] = info.wall_time_s > 0 ? sim.time_s() / info.wall_time_s : 0.0;
  j["steps"] = sim.steps_taken();
  j["ode_steps"] = sim.ode_steps_taken();
  j["rk4_substeps"] = sim.substeps_taken();
  j["frame_rectifications"] = sim.rectifications();
  const double mu = sc.sim.gravity.earth.mu_m3ps2;
  json bodies = json::array();
  for (int i = 0; i < sim.body_count(); ++i) {
    const BodyStateEci s = sim.body_state_eci(i);
    const OrbitalElements el = state_to_elements({s.pos_eci_m, s.vel_eci_mps}, mu);
    json b;
    b["name"] = sim.body_name(i);
    b["phase"] = i == 0 ? "upper_stage" : payload_phase_name(sim.payload_phase(i));
    b["pos_eci_m"] = vec_json(s.pos_eci_m);
    b["vel_eci_mps"] = vec_json(s.vel_eci_mps);
    const Quat& q = s.quat_body_to_eci;
    b["quat_body_to_eci_wxyz"] = json::array({q.w(), q.x(), q.y(), q.z()});
    b["rate_body_dps"] = vec_json(s.rate_body_radps * kRadToDeg);
    b["osculating_elements"] = {
        {"semi_major_axis_m", el.semi_major_axis_m},
        {"eccentricity", el.eccentricity},
        {"inclination_deg", el.inclination_rad * kRadToDeg},
        {"raan_deg", el.raan_rad * kRadToDeg},
        {"arg_perigee_deg", el.arg_perigee_rad * kRadToDeg},
        {"true_anomaly_deg", el.true_anomaly_rad * kRadToDeg},
        {"arg_latitude_deg", el.arg_latitude_rad * kRadToDeg}};
    bodies.push_back(b);
  }
  j["bodies"] = bodies;
  json seps = json::array();
  for (const SeparationResult& r : sim.separations()) {
    seps.push_back({{"payload", sim.body_name(r.body)},
                    {"t_command_s", r.t_command_s},
                    {"t_release_s", r.t_release_s},
                    {"t_rail_exit_s", r.t_rail_exit_s},
                    {"t_free_s", r.t_free_s},
                    {"separation_velocity_mps", r.rel_vel_eci_mps.norm()},
                    {"separation_velocity_eci_mps", vec_json(r.rel_vel_eci_mps)},
                    {"separation_velocity_attachment_mps", vec_json(r.rel_vel_attachment_mps)},
                    {"tip_off_rate_body_dps", vec_json(r.rate_body_radps * kRadToDeg)},
                    {"tip_off_rate_relative_body_dps", vec_json(r.rate_rel_body_radps * kRadToDeg)},
                    {"attachment_drift_m", r.attachment_drift_m}});
  }
  j["separations"] = seps;
  // clearance: every monitored pair, its minimum distance and the collision kinds raised
  json pairs = json::array();
  json counts = {{"geometry", 0}, {"constant_spheres", 0}, {"growing_spheres", 0}, {"flyby", 0}};
  for (const PairState& p : sim.clearance().pairs()) {
    if (!p.active) continue;
    json flags = json::array();
    json first = json::object();
    for (int bit = 0; bit < 4; ++bit) {
      const auto f = static_cast<CollisionFlag>(1u << bit);
      if (!(p.flags & f)) continue;
      flags.push_back(collision_flag_name(f));
      first[collision_flag_name(f)] = p.t_flag_s[bit];
      counts[collision_flag_name(f)] = counts[collision_flag_name(f)].get<int>() + 1;
    }
    json e = {{"body_a", sim.body_name(p.a)},
              {"body_b", sim.body_name(p.b)},
              {"monitored_from_s", p.t_active_s},
              {"min_surface_distance_m", p.min_surface_m},
              {"t_min_surface_distance_s", p.t_min_surface_s},
              {"min_cog_distance_m", p.min_cog_m},
              {"t_min_cog_distance_s", p.t_min_cog_s},
              {"flags", flags},
              {"first_flag_time_s", first}};
    e["reapproaches"] = reapproaches_json(sim, p);
    if (p.flags & kFlagFlyby) {
      e["flyby_refined_min_distance_m"] = p.flyby_min_m;
      e["flyby_refined_time_s"] = p.t_flyby_s;
    }
    if (p.flags & kFlagGeometry) {
      e["contact_point_eci_m"] = vec_json(p.contact_point_eci_m);
      e["contact_relative_velocity_mps"] = vec_json(p.contact_rel_vel_mps);
    }
    pairs.push_back(e);
  }
  j["pairs_with_collision_flags"] = counts;
  j["pairs"] = pairs;
  json reqs = json::array();
  for (const RequirementResult& r : evaluate_requirements(sim))
    reqs.push_back({{"requirement", r.name},
                    {"limit", r.limit},
                    {"worst_value", r.value},
                    {"where", r.where},
                    {"pass", r.pass},
                    {"margin", r.margin}});
  j["requirements"] = reqs;
  json events = json::array();
  for (const Event& e : sim.events())
    events.push_back({{"t_s", e.t_s},
                      {"event", event_kind_name(e.kind)},
                      {"body", event_body_name(sim.scenario(), e.body)},
                      {"other", event_body_name(sim.scenario(), e.other)},
                      {"detail", event_detail(e)}});
  j["events"] = events;
  return j.dump(2) + "\n";
}

RunStreams::RunStreams(const std::string& dir)
    : trajectory((std::filesystem::path(dir) / "trajectory.csv").string()),
      pairs((std::filesystem::path(dir) / "pairs.csv").string()) {}

void RunStreams::attach(Simulation& sim) {
  sim.set_sampler([this](const Simulation& s) {
    trajectory.sample(s);
    pairs.sample(s);
  });
}

void RunStreams::close() {
  trajectory.close();
  pairs.close();
}

void RunStreams::abandon() {
  trajectory.abandon();
  pairs.abandon();
}

std::string summary_json_before_start(const Scenario& sc, const RunInfo& info) {
  using json = nlohmann::ordered_json;
  json j;
  j["scenario"] = sc.name;
  // t = 0 as UTC (null: J2000), for mast export and other tools
  j["epoch_utc"] = sc.epoch_utc.empty() ? json(nullptr) : json(sc.epoch_utc);
  j["status"] = run_status_name(info.status);
  if (!info.message.empty()) j["message"] = info.message;
  j["t_end_s"] = sc.sim.t_end_s;
  j["simulated_time_s"] = 0.0;
  j["wall_time_s"] = info.wall_time_s;
  j["real_time_factor"] = 0.0;
  j["steps"] = 0;
  // the simulation could not be set up: no state, no pairs, no events
  for (const char* key : {"bodies", "separations", "pairs", "requirements", "events"})
    j[key] = json::array();
  return j.dump(2) + "\n";
}

void write_failed_run_files(const std::string& dir, const Scenario& sc, const RunInfo& info) {
  const std::filesystem::path d(dir);
  write_file_atomically((d / "events.csv").string(), events_csv(Scenario{}, {}));
  write_file_atomically((d / "summary.json").string(), summary_json_before_start(sc, info));
}

void write_run_files(const std::string& dir, const Simulation& sim, const RunInfo& info) {
  const std::filesystem::path d(dir);
  write_file_atomically((d / "events.csv").string(), events_csv(sim.scenario(), sim.events()));
  write_file_atomically((d / "separations.csv").string(), separations_csv(sim));
  write_file_atomically((d / "joint_loads.csv").string(), joint_loads_csv(sim));
  write_file_atomically((d / "actuator_forces.csv").string(), actuator_forces_csv(sim));
  write_file_atomically((d / "pair_samples.csv").string(), pair_samples_csv(sim));
  write_file_atomically((d / "summary.json").string(), summary_json(sim, info));
  write_file_atomically((d / "geometry.json").string(), geometry_json(sim));
}

}  // namespace mast

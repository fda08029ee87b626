#pragma once
// Helpers shared by the tests: small scenarios built in code, convex shapes, scratch files.

#include <filesystem>
#include <fstream>
#include <cstdint>
#include <memory>
#include <random>
#include <sstream>
#include <cstdlib>
#include <string>
#include <sys/wait.h>

#include "scenario/scenario.hpp"

namespace mast::test {

/// A scenario with only the upper stage, on given elements, with the given gravity model.
inline std::shared_ptr<Scenario> single_body_scenario(const OrbitalElements& el,
                                                      GravityModel model, double t_end_s) {
  auto sc = std::make_shared<Scenario>();
  sc->name = "test";
  sc->sim.t_end_s = t_end_s;
  sc->sim.output_dt_s = t_end_s;
  sc->sim.gravity.model = model;
  sc->upper_stage.name = "upper_stage";
  sc->upper_stage.mass.mass_kg = 1000.0;
  sc->upper_stage.mass.inertia_cog_kgm2 = Mat3(Vec3(800, 900, 1000).asDiagonal());
  sc->upper_stage.initial_eci = elements_to_state(el, sc->sim.gravity.earth.mu_m3ps2);
  sc->upper_stage.initial_attitude_frame = AttitudeFrame::kEci;
  return sc;
}

/// The paper's Table 4 orbit: 800 km circular, i = 98.696 deg.
inline OrbitalElements table4_elements() {
  OrbitalElements el;
  el.semi_major_axis_m = EarthConstants{}.radius_m + 800e3;
  el.inclination_rad = 98.696 * kDegToRad;
  return el;
}

/// Deterministic random numbers for the tests (a seed each): uniform in [0, 1) from the top 53
/// bits, a uniform unit vector and a uniform rotation (rejection in the ball).
struct Rng {
  std::mt19937_64 gen;
  explicit Rng(std::uint64_t seed) : gen(seed) {}
  double uniform() { return static_cast<double>(gen() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  Vec3 unit() {
    while (true) {
      const Vec3 v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
      if (v.squaredNorm() > 1e-4 && v.squaredNorm() <= 1.0) return v.normalized();
    }
  }
  Quat rotation() {
    while (true) {
      const Eigen::Vector4d q(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
      if (q.squaredNorm() > 1e-4 && q.squaredNorm() <= 1.0) {
        const Eigen::Vector4d u = q.normalized();
        return Quat(u[0], u[1], u[2], u[3]);
      }
    }
  }
};

/// A box of the given edge lengths, centred on pos_m (shape frame = body frame), m.
/// A coast scenario's text for the clearance tests: the upper stage (1200 kg, a cylinder of
/// radius 1 m and height 2 m, in LVLH attitude, turning at rate_z_dps about its z axis) on a
/// circular or elliptic orbit (altitude, m; eccentricity; inclination, deg) and the payloads'
/// JSON objects, with the gravity model given, coast steps of 1 s.
inline std::string coast_scenario_text(const std::string& name, double t_end_s,
                                       double output_dt_s, const std::string& gravity_model,
                                       double altitude_m, double eccentricity,
                                       double inclination_deg, double rate_z_dps,
                                       const std::string& payloads) {
  const auto num = [](double x) {
    std::ostringstream o;
    o.precision(17);
    o << x;
    return o.str();
  };
  return R"({"schema_version": 1, "name": ")" + name + R"(",
    "simulation": {"t_end_s": )" + num(t_end_s) + R"(, "output_dt_s": )" + num(output_dt_s) +
         R"(, "step": {"coast_dt_s": 1.0},
                   "environment": {"gravity_model": ")" + gravity_model + R"("}},
    "upper_stage": {"name": "upper_stage", "mass_kg": 1200, "moi_kgm2": [1500, 1550, 1200],
      "shapes": [{"type": "cylinder", "radius_m": 1.0, "height_m": 2.0}],
      "initial": {"orbit": {"altitude_m": )" + num(altitude_m) + R"(, "eccentricity": )" +
         num(eccentricity) + R"(, "inclination_deg": )" + num(inclination_deg) +
         R"(, "raan_deg": 0, "arg_latitude_deg": 0},
                  "attitude": {"frame": "lvlh", "quat_body_to_frame_wxyz": [1, 0, 0, 0]},
                  "rate_body_dps": [0, 0, )" + num(rate_z_dps) + R"(]}},
    "payloads": [)" + payloads + "]}";
}

inline Shape box(const Vec3& size_m, const Vec3& pos_m = Vec3::Zero()) {
  Shape s;
  s.kind = ShapeKind::kBox;
  s.size_m = size_m;
  s.placement.pos_m = pos_m;
  return s;
}

/// A cylinder, hexagonal prism or sphere of radius r_m and height h_m (axis z), m.
inline Shape revolved(ShapeKind kind, double r_m, double h_m) {
  Shape s;
  s.kind = kind;
  s.radius_m = r_m;
  s.height_m = h_m;
  return s;
}

inline Shape sphere(double r_m) { return revolved(ShapeKind::kSphere, r_m, 0.0); }

/// A fresh, empty directory under the build tree (MAST_BINARY_DIR/test_tmp/rel).
inline std::filesystem::path fresh_dir(const std::string& rel) {
  const std::filesystem::path d = std::filesystem::path(MAST_BINARY_DIR) / "test_tmp" / rel;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

/// s single-quoted for /bin/sh.
inline std::string sh_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// What a `mast` command did: its exit status (-1 if it did not exit) and its output.
struct CliResult {
  int status = -1;
  std::string out;
  std::string err;
};

/// Runs `mast ARGS` (ARGS already quoted for the shell; stdin from /dev/null) with stdout and
/// stderr captured in dir/stdout.txt and dir/stderr.txt.
inline CliResult run_mast(const std::string& args, const std::filesystem::path& dir) {
  const std::filesystem::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd = sh_quote(MAST_CLI_PATH) + " " + args + " </dev/null >" +
                          sh_quote(out.string()) + " 2>" + sh_quote(err.string());
  const int rc = std::system(cmd.c_str());
  CliResult r;
  r.status = rc != -1 && WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

/// Runs `mast ARGS` (as run_mast) with its output discarded: its exit status.
inline int mast_exit_status(const std::string& args) {
  const int rc =
      std::system((sh_quote(MAST_CLI_PATH) + " " + args + " </dev/null >/dev/null 2>&1").c_str());
  return rc != -1 && WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

}  // namespace mast::test

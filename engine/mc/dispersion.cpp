#include "mc/dispersion.hpp"

#include <cmath>
#include <cstdio>
#include <map>

#include "scenario/validate.hpp"

namespace mast {

namespace {

// a standard normal resampled (never clamped) until |z| <= k (k <= 0: no truncation); throws
// DispersionError after kMaxRejections draws beyond k (a k far below kMinTruncateSigma)
double truncated_normal(DrawEngine& rng, double k) {
  for (int attempt = 0; attempt <= kMaxRejections; ++attempt) {
    const double z = rng.normal();
    if (!(k > 0.0) || std::abs(z) <= k) return z;
  }
  char k_text[32];
  std::snprintf(k_text, sizeof k_text, "%g", k);
  throw DispersionError(std::string("truncate_sigma ") + k_text + ": more than " +
                        std::to_string(kMaxRejections) + " draws in a row fell beyond it");
}

BodySpec& body_spec(Scenario& sc, int body) {
  return body == 0 ? static_cast<BodySpec&>(sc.upper_stage)
                   : static_cast<BodySpec&>(sc.payloads[static_cast<size_t>(body - 1)]);
}
// the initial orientation (body -> its frame) and rate (rad/s) of such a body
Quat& initial_quat(Scenario& sc, int body) {
  return body == 0 ? sc.upper_stage.initial_quat_body_to_frame
                   : sc.payloads[static_cast<size_t>(body - 1)].free_initial->quat_body_to_lvlh;
}
Vec3& initial_rate(Scenario& sc, int body) {
  return body == 0 ? sc.upper_stage.initial_rate_body_radps
                   : sc.payloads[static_cast<size_t>(body - 1)].free_initial->rate_body_radps;
}
const Vec3& initial_rate(const Scenario& sc, int body) {
  return body == 0 ? sc.upper_stage.initial_rate_body_radps
                   : sc.payloads[static_cast<size_t>(body - 1)].free_initial->rate_body_radps;
}

// the rules of validate() for what a draw changes
bool mass_valid(const MassProperties& mp) {
  Diagnostics diag;
  validate_mass(mp, "", diag);
  return diag.empty();
}
bool actuator_valid(const ActuatorSpec& a) {
  Diagnostics diag;
  validate_actuator(a, "", diag);
  return diag.empty();
}
bool separation_valid(const Scenario& sc, size_t payload) {
  Diagnostics diag;
  validate_separation(sc, payload, diag);
  validate_release_before_end(sc, payload, diag);
  return diag.empty();
}
bool aocs_valid(const AocsSpec& a) {
  Diagnostics diag;
  validate_aocs(a, diag);
  return diag.empty();
}

// a normal draw around the current value, resampled until accept() holds
template <class Accept>
double draw_scalar(DrawEngine& rng, double current, double sigma_abs, double k, Accept accept,
                   DrawRecord& rec, const std::string& name) {
  for (int attempt = 0; attempt <= kMaxRejections; ++attempt) {
    const double v = current + sigma_abs * truncated_normal(rng, k);
    if (accept(v)) return v;
    ++rec.other_rejections;
  }
  throw DispersionError("dispersion of " + name + ": more than " +
                        std::to_string(kMaxRejections) + " draws broke its rules");
}

}  // namespace

std::uint64_t aocs_noise_seed(std::uint64_t run_seed) {
  return mix64(run_seed ^ 0xA0C5A0C5A0C5A0C5ull);
}

std::uint64_t run_seed(std::uint64_t campaign_seed, std::int64_t run) {
  // two rounds keep neighbouring (seed, run) pairs far apart
  const std::uint64_t s = mix64(campaign_seed + 0x9E3779B97F4A7C15ull);
  return mix64(s ^ mix64(static_cast<std::uint64_t>(run) + 0xD1B54A32D192ED03ull));
}

namespace {

// the draws of apply_dispersions; entry is the index of the entry being drawn
std::shared_ptr<Scenario> draw_entries(const Scenario& sc, DrawEngine& rng, DrawRecord& out,
                                       std::size_t& entry) {
  auto d = std::make_shared<Scenario>(sc);
  // the run's AOCS sensing noise: a stream of its own from the run's seed (replay and the C
  // ABI's draw K reproduce it; every run of a campaign gets other noise)
  d->aocs.noise_seed = aocs_noise_seed(out.seed);
  std::map<std::string, int> used;
  for (size_t ei = 0; ei < sc.dispersions.entries.size(); ++ei) {
    entry = ei;
    const DispersionEntry& e = sc.dispersions.entries[ei];
    const double k = e.truncate_sigma;
    // sigma in the parameter's unit, relative to the nominal (loaded) value
    auto sigma_of = [&](double nominal) { return e.relative ? e.sigma * std::abs(nominal) : e.sigma; };
    for (int b : dispersion_matched_bodies(sc, e)) {
      const std::vector<std::string> names = dispersion_value_names(sc, e, b);
      if (names.empty()) continue;
      auto record = [&](size_t i, double v) {
        out.values.emplace_back(dispersion_unique_name(used, names[i], ei), v);
      };
      const BodySpec& nominal = dispersion_body(sc, b);
      BodySpec& body = body_spec(*d, b);
      MassProperties& mp = body.mass;
      switch (e.parameter) {
        case DispersedParameter::kMassKg: {
          // mass_valid bounds it (a sigma of 1e300 drew 4e299 kg)
          mp.mass_kg = draw_scalar(rng, mp.mass_kg, sigma_of(nominal.mass.mass_kg), k,
                                   [&](double v) {
                                     MassProperties c = mp;
                                     c.mass_kg = v;
                                     return mass_valid(c);
                                   },
                                   out, names[0]);
          record(0, mp.mass_kg);
          break;
        }
        case DispersedParameter::kMoiKgm2:
        case DispersedParameter::kPoiKgm2: {
          const bool moi = e.parameter == DispersedParameter::kMoiKgm2;
          const Mat3& I0 = nominal.mass.inertia_cog_kgm2;
          const Vec3 nom = moi ? Vec3(I0(0, 0), I0(1, 1), I0(2, 2))
                               : Vec3(I0(0, 1), I0(0, 2), I0(1, 2));
          const Mat3& I = mp.inertia_cog_kgm2;
          const Vec3 cur_moi(I(0, 0), I(1, 1), I(2, 2)), cur_poi(I(0, 1), I(0, 2), I(1, 2));
          Mat3 drawn;
          Vec3 v;
          for (int attempt = 0;; ++attempt) {
            if (attempt > kMaxRejections)
              throw DispersionError("dispersion of " + names[0] +
                                    ": the inertia tensor stayed unphysical over " +
                                    std::to_string(kMaxRejections) + " draws");
            const Vec3 cur = moi ? cur_moi : cur_poi;
            for (int c = 0; c < 3; ++c) v[c] = cur[c] + sigma_of(nom[c]) * truncated_normal(rng, k);
            drawn = moi ? inertia_from_moi_poi(v, cur_poi) : inertia_from_moi_poi(cur_moi, v);
            MassProperties c = mp;
            c.inertia_cog_kgm2 = drawn;
            if (mass_valid(c)) break;
            ++out.inertia_rejections;
          }
          mp.inertia_cog_kgm2 = drawn;
          for (size_t c = 0; c < 3; ++c) record(c, v[static_cast<int>(c)]);
          break;
        }
        case DispersedParameter::kCogBodyM: {
          for (int c = 0; c < 3; ++c) {
            mp.cog_body_m[c] = draw_scalar(rng, mp.cog_body_m[c],
                                           sigma_of(nominal.mass.cog_body_m[c]), k,
                                           [&](double v) {
                                             MassProperties cand = mp;
                                             cand.cog_body_m[c] = v;
                                             return mass_valid(cand);
                                           },
                                           out, names[static_cast<size_t>(c)]);
            record(static_cast<size_t>(c), mp.cog_body_m[c]);
          }
          break;
        }
        case DispersedParameter::kAttitudeDeg: {
          // a rotation vector of three normals (body axes), turned after the nominal attitude
          Vec3 rot_deg;
          for (int c = 0; c < 3; ++c) {
            rot_deg[c] = e.sigma * truncated_normal(rng, k);
            record(static_cast<size_t>(c), rot_deg[c]);
          }
          const Vec3 rot = rot_deg * kDegToRad;
          Quat& q = initial_quat(*d, b);
          if (rot.norm() > 0.0) q = (q * Quat(Eigen::AngleAxisd(rot.norm(), rot.normalized()))).normalized();
          break;
        }
        case DispersedParameter::kRateBodyDps: {
          Vec3& w = initial_rate(*d, b);
          const Vec3& w0 = initial_rate(sc, b);
          for (int c = 0; c < 3; ++c) {
            const double dps = w[c] / kDegToRad + sigma_of(w0[c] / kDegToRad) * truncated_normal(rng, k);
            w[c] = dps * kDegToRad;
            record(static_cast<size_t>(c), dps);
          }
          break;
        }
        case DispersedParameter::kAocsNaturalFrequencyRadps:
        case DispersedParameter::kAocsDampingRatio:
        case DispersedParameter::kAocsRateTimeConstantS: {
          AocsSpec& a = d->aocs;
          const AocsSpec& a0 = sc.aocs;
          double& v = e.parameter == DispersedParameter::kAocsNaturalFrequencyRadps
                          ? a.natural_frequency_radps
                          : e.parameter == DispersedParameter::kAocsDampingRatio ? a.damping_ratio
                                                                                 : a.rate_time_constant_s;
          const double v0 = e.parameter == DispersedParameter::kAocsNaturalFrequencyRadps
                                ? a0.natural_frequency_radps
                                : e.parameter == DispersedParameter::kAocsDampingRatio
                                      ? a0.damping_ratio
                                      : a0.rate_time_constant_s;
          v = draw_scalar(rng, v, sigma_of(v0), k,
                          [&](double x) {
                            AocsSpec c = a;
                            (e.parameter == DispersedParameter::kAocsNaturalFrequencyRadps
                                 ? c.natural_frequency_radps
                             : e.parameter == DispersedParameter::kAocsDampingRatio
                                 ? c.damping_ratio
                                 : c.rate_time_constant_s) = x;
                            return aocs_valid(c);
                          },
                          out, names[0]);
          record(0, v);
          break;
        }
        case DispersedParameter::kAocsTorqueLimitNm: {
          Vec3& lim = d->aocs.torque_limit_nm;
          for (int c = 0; c < 3; ++c) {
            lim[c] = draw_scalar(rng, lim[c], sigma_of(sc.aocs.torque_limit_nm[c]), k,
                                 [&](double x) {
                                   AocsSpec cand = d->aocs;
                                   cand.torque_limit_nm[c] = x;
                                   return aocs_valid(cand);
                                 },
                                 out, names[static_cast<size_t>(c)]);
            record(static_cast<size_t>(c), lim[c]);
          }
          break;
        }
        case DispersedParameter::kTSepS:
        case DispersedParameter::kTActS: {
          const size_t pi = static_cast<size_t>(b - 1);
          SeparationSpec& s = d->payloads[pi].separation;
          const SeparationSpec& s0 = sc.payloads[pi].separation;
          // the candidate is tried in place (the drawn scenario is checked as it would run)
          double& value = e.parameter == DispersedParameter::kTSepS ? s.t_sep_s : s.t_act_s;
          const double before = value;
          const double nominal_time =
              e.parameter == DispersedParameter::kTSepS ? s0.t_sep_s : s0.t_act_s;
          const double drawn = draw_scalar(rng, before, sigma_of(nominal_time), k,
                                           [&](double v) {
                                             value = v;
                                             const bool ok = separation_valid(*d, pi);
                                             value = before;
                                             return ok;
                                           },
                                           out, names[0]);
          value = drawn;
          record(0, value);
          break;
        }
        case DispersedParameter::kStrokeM:
        case DispersedParameter::kFkN:
        case DispersedParameter::kFMaxN: {
          auto& acts = d->payloads[static_cast<size_t>(b - 1)].separation.actuators;
          const auto& acts0 = sc.payloads[static_cast<size_t>(b - 1)].separation.actuators;
          size_t n = 0;
          for (size_t i = 0; i < acts.size(); ++i) {
            if (!dispersion_actuator_applies(e.parameter, acts[i])) continue;
            ActuatorSpec& a = acts[i];
            if (e.parameter == DispersedParameter::kFMaxN) {
              a.f_max_n = draw_scalar(rng, a.f_max_n, sigma_of(acts0[i].f_max_n), k,
                                      [&](double v) {
                                        ActuatorSpec c = a;
                                        c.f_max_n = v;
                                        return actuator_valid(c);
                                      },
                                      out, names[n]);
              record(n++, a.f_max_n);
            } else if (e.parameter == DispersedParameter::kFkN) {
              a.f_k_n = draw_scalar(rng, a.f_k_n, sigma_of(acts0[i].f_k_n), k,
                                    [&](double v) {
                                      ActuatorSpec c = a;
                                      c.f_k_n = v;
                                      return actuator_valid(c);
                                    },
                                    out, names[n]);
              record(n++, a.f_k_n);
            } else {
              a.stroke_m = draw_scalar(rng, a.stroke_m, sigma_of(acts0[i].stroke_m), k,
                                       [&](double v) {
                                         ActuatorSpec c = a;
                                         c.stroke_m = v;
                                         return actuator_valid(c);
                                       },
                                       out, names[n]);
              record(n++, a.stroke_m);
            }
          }
          break;
        }
      }
    }
  }
  return d;
}

}  // namespace

std::shared_ptr<Scenario> apply_dispersions(const Scenario& sc, std::uint64_t campaign_seed,
                                            std::int64_t run, DrawRecord& out) {
  out = DrawRecord{};
  out.seed = run_seed(campaign_seed, run);
  DrawEngine rng(out.seed);
  // each draw obeys its own rules already; the rules across values (the separation step
  // against a drawn stroke and mass, the work bounds) are validate()'s: a drawn scenario that
  // breaks one is drawn again, whole, from the run's continuing stream
  for (int attempt = 0;; ++attempt) {
    std::size_t entry = 0;
    std::shared_ptr<Scenario> d;
    out.values.clear();
    try {
      d = draw_entries(sc, rng, out, entry);
    } catch (const DispersionError& err) {
      // name the entry of the dispersions section that cannot be drawn
      const DispersionEntry& e = sc.dispersions.entries[entry];
      // (no comma or quote: the message is a runs.csv field)
      throw DispersionError("/dispersions/" + std::to_string(entry) + " (" +
                            dispersed_parameter_name(e.parameter) + " of " + e.target + "): " +
                            err.what());
    }
    const std::vector<Diagnostic> bad = validate(*d);
    if (bad.empty()) return d;
    ++out.other_rejections;
    if (attempt >= kMaxRejections)
      throw DispersionError("more than " + std::to_string(kMaxRejections) +
                            " drawn scenarios in a row broke a rule; the last: " +
                            diagnostics_text(bad));
  }
}

}  // namespace mast

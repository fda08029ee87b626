// /simulation/environment/atmosphere: the density model of the drag and its parameters.

#include <cmath>

#include "scenario/read_sections.hpp"

namespace mast::detail {

namespace {

// the model's fitted range of solar flux, sfu, and the range of the ap index
constexpr double kMinFlux_sfu = 50.0;
constexpr double kMaxFlux_sfu = 500.0;
constexpr double kMaxAp = 400.0;

}  // namespace

void read_atmosphere(JsonObject& env, AtmosphereSpec& spec) {
  JsonObject atm = env.object("atmosphere", false);
  if (const auto model = atm.string("model", false)) {
    if (*model == "exponential")
      spec.model = AtmosphereModel::kExponential;
    else if (*model == "harris_priester")
      spec.model = AtmosphereModel::kHarrisPriester;
    else if (*model == "nrlmsise00")
      spec.model = AtmosphereModel::kNrlmsise00;
    else
      atm.error("model", "must be \"exponential\", \"harris_priester\" or \"nrlmsise00\" (got \"" +
                             *model + "\")");
  }
  const auto hp_n = atm.number("hp_exponent", false);
  if (atm.check_range("hp_exponent", hp_n, 2.0, 6.0) && hp_n) spec.hp_exponent = *hp_n;

  // space weather of nrlmsise00 (read and checked with any model)
  SpaceWeather& w = spec.space_weather;
  const auto f107 = atm.number("f107_sfu", false);
  if (atm.check_range("f107_sfu", f107, kMinFlux_sfu, kMaxFlux_sfu) && f107) w.f107_sfu = *f107;
  const auto f107_avg = atm.number("f107_avg_sfu", false);
  if (atm.check_range("f107_avg_sfu", f107_avg, kMinFlux_sfu, kMaxFlux_sfu) && f107_avg)
    w.f107_avg_sfu = *f107_avg;
  const auto ap = atm.number("ap_daily", false);
  if (atm.check_range("ap_daily", ap, 0.0, kMaxAp) && ap) w.ap_daily = *ap;
  if (const nlohmann::json* hist = atm.array("ap_3hour", false)) {
    const std::string path = atm.path_of("ap_3hour");
    Diagnostics& diag = atm.diagnostics();
    if (hist->size() != w.ap_3hour.size()) {
      diag.add(path, "must be an array of 6 numbers (got " + std::to_string(hist->size()) +
                         " elements): ap now, 3, 6 and 9 h before, means of 12-33 h and 36-57 h");
    } else {
      bool ok = true;
      for (size_t i = 0; i < hist->size(); ++i) {
        const nlohmann::json& v = (*hist)[i];
        const std::string p = path + "/" + std::to_string(i);
        if (!v.is_number()) {
          diag.add(p, "must be a number");
          ok = false;
          continue;
        }
        const double x = v.get<double>();
        if (!(x >= 0.0 && x <= kMaxAp)) {
          diag.add(p, "must be in [0, 400] (got " + format_number(x) + ")");
          ok = false;
          continue;
        }
        w.ap_3hour[i] = x;
      }
      w.use_ap_3hour = ok;
    }
  }
  atm.finish();
}

}  // namespace mast::detail

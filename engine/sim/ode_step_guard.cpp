#include "sim/ode_step_guard.hpp"

#include <cmath>
#include <sstream>

#include "core/errors.hpp"

namespace mast {

void check_ode_step_inputs(const OdeWorld& w,
                           const std::vector<std::pair<OdeBody, const std::string*>>& bodies,
                           double t0_s, double dt_s) {
  auto fail = [t0_s](const std::string& who, const std::string& what) {
    std::ostringstream s;
    s.precision(12);
    s << what << " at t = " << t0_s << " s, before the ODE step (nothing entered ODE)";
    throw NumericalFailure(who, t0_s, s.str());
  };
  if (!std::isfinite(dt_s) || !(dt_s >= kMinOdeStep_s)) {
    std::ostringstream s;
    s.precision(12);
    s << "an ODE step of " << dt_s << " s, shorter than " << kMinOdeStep_s << " s,";
    fail(bodies.empty() ? std::string("ode") : *bodies.front().second, s.str());
  }
  for (const auto& [b, name] : bodies)
    if (const std::string q = w.step_input_fault(b); !q.empty())
      fail(*name, q + " of " + *name + " cannot enter ODE");
}

}  // namespace mast

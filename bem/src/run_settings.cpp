// checkRunSettings: the rules of a run's settings (time.end and its relation to time.dt,
// the structure's sub-steps, the gauges' names).
#include "nwt/bem/run_settings.h"

#include <algorithm>
#include <cmath>

#include "nwt/bem/detail/str.h"
#include "nwt/bem/error.h"
#include "nwt/bem/time_stepper.h"

namespace nwt::bem {

void checkRunSettings(const RunSettings& run, const TankOptions& tank) {
  const double end = run.end, dt = tank.time.dt;
  if (!(end > 0.0) || !std::isfinite(end)) throw InputError("time.end", detail::cat("time.end = ", end, " s: must be > 0"));
  if (!(dt > 0.0 && dt <= end))
    throw InputError("time.dt", detail::cat("time.dt = ", dt, " s: must be in (0, time.end = ", end, " s]"));
  // At most 1e8 steps: a 1e-8 s step or a 1e6 s run is a typo (the step counter and the
  // output rows stay in range).
  if (!(end / dt <= 1e8))
    throw InputError("time.dt", detail::cat("time.dt = ", dt, " s: must be >= time.end / 1e8 = ", end / 1e8,
                                            " s (it gives ", end / dt, " steps)"));
  checkStructureSubsteps(run.structure_substeps, tank.time.integrator);
  if (run.gauge_names.size() != tank.gauges.size())
    throw InputError("gauges", detail::cat("gauges: ", run.gauge_names.size(), " names (RunSettings::gauge_names) for ",
                                           tank.gauges.size(), " gauges: give one name per gauge"));
}

long calcNumSteps(double t, double dt) { return std::max(0L, static_cast<long>(std::ceil(t / dt - 1e-9))); }

}  // namespace nwt::bem

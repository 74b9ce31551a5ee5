// nwt analyze --decay: the restoring stiffness, the body's own inertia and the equilibrium
// that nwt_decay.py needs, from the run's scenario and summary.json (analyze.h).
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "nwt/analyze.h"
#include "nwt/bem/error.h"
#include "nwt/bem/hydrostatics.h"
#include "nwt/run.h"

namespace fs = std::filesystem;

namespace nwt::app {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// summary.json of the run ({} when unreadable: nwt_analyze.py reports it).
nlohmann::json summaryOf(const std::string& run) {
  std::ifstream in(fs::path(run) / "summary.json");
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  return j.is_discarded() ? nlohmann::json::object() : j;
}

/// The run's scenario: its last checkpoint's, else summary.json's scenario_file.
Scenario runScenarioOf(const std::string& run, const nlohmann::json& summary) {
  if (fs::exists(fs::path(run) / "checkpoint" / "LATEST")) return checkpointScenario(run);
  const std::string file = summary.value("scenario_file", std::string());
  if (file.empty() || !fs::exists(file))
    throw InputError("--decay", fmt::format("RUN {}: neither a checkpoint nor the scenario file `{}`: give --stiffness",
                                            run, file));
  return loadScenario(file);
}

}  // namespace

std::vector<std::string> decayArguments(const AnalyzeOptions& o) {
  std::vector<std::string> args{"--decay", *o.decay};
  if (o.min_amplitude) args.insert(args.end(), {"--min-amplitude", fmt::format("{}", *o.min_amplitude)});
  if (o.skip) args.insert(args.end(), {"--skip", fmt::format("{}", *o.skip)});
  if (o.body) args.insert(args.end(), {"--body", *o.body});
  if (!fs::is_directory(o.run)) return args;  // the script says it is no run folder
  const nlohmann::json summary = summaryOf(o.run);
  const Scenario sc = runScenarioOf(o.run, summary);
  if (sc.bodies.empty()) throw InputError("--decay", fmt::format("RUN {}: the scenario has no bodies", o.run));
  size_t k = 0;
  if (o.body) {
    while (k < sc.bodies.size() && sc.bodies[k].name != *o.body) ++k;
    if (k == sc.bodies.size()) return args;  // the script names the bodies it has
  }
  const BodyOptions& b = sc.bodies[k];
  if (!o.body) args.insert(args.end(), {"--body", b.name});
  // The equilibrium it decays about: the statics the run started from, else the given pose.
  bem::BodyState eq = b.restState();
  const nlohmann::json st = summary.contains("statics") ? summary["statics"]["bodies"].value(b.name, nlohmann::json())
                                                       : nlohmann::json();
  if (st.is_object()) {
    eq.p_WB = Eigen::Vector2d(st["x_m"].get<double>(), st["y_m"].get<double>());
    eq.theta = st["heel_deg"].get<double>() * kPi / 180.0;
    const double x = *o.decay == "sway" ? eq.p_WB.x() : *o.decay == "heave" ? eq.p_WB.y() : eq.theta;
    args.insert(args.end(), {"--equilibrium", fmt::format("{:.17g}", x)});
  }
  args.insert(args.end(), {"--mass", fmt::format("{:.17g}", *o.decay == "roll" ? b.inertia : b.mass)});
  if (o.stiffness) {
    args.insert(args.end(), {"--stiffness", fmt::format("{:.17g}", *o.stiffness)});
    return args;
  }
  double C = 0.0;
  std::string source;
  if (*o.decay == "sway") {
    C = b.mooring.stiffness;
    source = "the mooring's stiffness";
  } else {
    const bem::HydrostaticStiffness h =
        bem::calcHydrostaticStiffness(b.section, eq, b.com_B, sc.tank.fluid.density, sc.tank.fluid.gravity);
    C = *o.decay == "heave" ? h.heave : h.roll;
    source = fmt::format("the lone body's hydrostatic {} stiffness at {}",
                         *o.decay == "heave" ? "heave" : "roll about G",
                         st.is_object() ? "its static equilibrium" : "its given pose");
  }
  if (C > 0.0) args.insert(args.end(), {"--stiffness", fmt::format("{:.17g}", C), "--stiffness-source", source});
  return args;
}

}  // namespace nwt::app

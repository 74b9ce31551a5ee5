// The runners of `nwt run` (runner.h): checkpoint records of the integrator state
// and the Simbody model of a coupled run.
#include "nwt/runner.h"

#include <fmt/format.h>

#include "nwt/bem/error.h"
#include "nwt/scenario/statics.h"
#include "nwt/scenario/structure.h"

namespace nwt::app {

namespace {
std::vector<double> vec(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }
Eigen::VectorXd eig(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}
}  // namespace

void saveSteppingState(CheckpointFile& c, const bem::SteppingState& s) {
  c.putString("sim.kind", s.kind);
  c.putDouble("sim.t", s.t);
  c.putInts("sim.counts", {s.steps, s.evaluations, s.regrids});
  c.putDoubles("sim.y", vec(s.y));
  c.putInt("sim.history", static_cast<long long>(s.history.size()));
  for (size_t k = 0; k < s.history.size(); ++k) c.putDoubles(fmt::format("sim.history.{}", k), vec(s.history[k]));
  c.putInts("sim.segments", {s.segments.begin(), s.segments.end()});
  if (s.model.size() > 0) c.putDoubles("sim.model", vec(s.model));  // none in checkpoints of the exact coupling
}

bem::SteppingState loadSteppingState(const CheckpointFile& c) {
  bem::SteppingState s;
  s.kind = c.getString("sim.kind");
  s.t = c.getDouble("sim.t");
  const auto& n = c.getInts("sim.counts");
  if (n.size() != 2 && n.size() != 3) throw InputError("restart", "checkpoint record `sim.counts` is damaged");
  s.steps = static_cast<long>(n[0]);
  s.evaluations = static_cast<long>(n[1]);
  s.regrids = n.size() == 3 ? static_cast<long>(n[2]) : 0;  // checkpoints before regridding: none
  s.y = eig(c.getDoubles("sim.y"));
  for (long long k = 0; k < c.getInt("sim.history"); ++k)
    s.history.push_back(eig(c.getDoubles(fmt::format("sim.history.{}", k))));
  for (long long g : c.getInts("sim.segments")) s.segments.push_back(static_cast<int>(g));
  if (c.has("sim.model")) s.model = eig(c.getDoubles("sim.model"));
  return s;
}

CoupledRunner::CoupledRunner(const bem::Tank& tank, const Scenario& sc, const bem::TankOptions& o)
    : matter_(system_), forces_(system_) {
  const Structure structure = buildStructure(sc, matter_, forces_);
  std::vector<double> linkLength;
  for (const auto& b : sc.beams) linkLength.push_back(b.link_length);
  std::vector<bem::BodyState> initial;
  for (const auto& b : sc.bodies) initial.push_back(b.initialState());
  SimTK::Force::Gravity(forces_, matter_, -SimTK::YAxis, o.fluid.gravity);
  SimTK::Vector q;  // the equilibrium (docs/statics.md), before the tank's force exists
  if (sc.statics) {
    SimTK::State s0 = system_.realizeTopology();
    statics_ = solveScenarioStatics(sc, system_, s0, structure);
    q = s0.getQ();
    for (size_t k = 0; k < initial.size(); ++k) initial[k] = coupling::calcBodyPose(s0, structure.hulls[k]);
  }
  hydro_ = std::make_unique<coupling::TankHydro>(tank, initial);
  force_ = std::make_unique<coupling::HydroForce>(system_, *hydro_, structure.hulls);
  SimTK::State s = system_.realizeTopology();
  if (sc.statics) s.updQ() = q;
  sim_ = std::make_unique<coupling::CoupledSimulation>(system_, s, o.time.dt, o.time.integrator, *force_,
                                                       sc.run.structure_substeps);
  view_ = std::make_unique<CoupledRecording>(system_, *sim_, *hydro_, *force_, structure.hulls, structure.beams,
                                             linkLength);
  view_->setRigs(structure.rigs);
}

std::unique_ptr<Runner> makeRunner(const bem::Tank& tank, const Scenario& sc) {
  if (sc.bodies.empty()) return std::make_unique<TankRunner>(tank);
  return std::make_unique<CoupledRunner>(tank, sc, sc.tank);
}

std::vector<std::string> recordedBodies(const Scenario& sc) {
  std::vector<std::string> names;
  for (const auto& b : sc.bodies) names.push_back(b.name);
  for (const auto& b : sc.beams) {
    const auto links = beamLinkNames(b.name, b.links);
    names.insert(names.end(), links.begin(), links.end());
  }
  return names;
}

std::vector<std::string> recordedJoints(const Scenario& sc) {
  std::vector<std::string> names;
  for (const auto& b : sc.beams) {
    const auto joints = beamJointNames(b.name, b.links);
    names.insert(names.end(), joints.begin(), joints.end());
  }
  for (const auto& b : sc.bodies)  // the rigs, in the order of Structure::rigs
    if (b.motion.onRig()) names.push_back(b.name + ".rig");
  return names;
}

std::vector<WetDeckSpec> wetDecks(const Scenario& sc) {
  std::vector<WetDeckSpec> decks;
  for (size_t i = 0; i < sc.beams.size(); ++i) {
    const BeamSpec& b = sc.beams[i];
    decks.push_back({b.name, b.from, b.to, b.wet_deck.offset, b.wet_deck.stop_on_contact,
                     fmt::format("beams.{}.wet_deck", i)});
  }
  return decks;
}

}  // namespace nwt::app

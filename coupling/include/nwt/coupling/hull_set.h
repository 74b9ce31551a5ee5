// The hulls of a coupled model, each named once, with its section and the Simbody body
// that carries it (issue 18: one model, stated once). Everything the tank needs about
// the hulls comes from here, in the order they were added: the sections for bem::Tank,
// the bodies for HydroForce and the recorders, the names for the outputs, and the poses
// read from a Simbody State, so that no pose is typed twice and the lists cannot
// disagree (docs/api.md, "Hulls").
//
//   coupling::HullSet hulls;
//   hulls.add("hull1", hull1, section).add("hull2", beam.endBody, section);
//   const bem::Tank tank(options, hulls.getSections());
//   SimTK::State s = system.realizeTopology();               // the model's own poses
//   coupling::TankHydro hydro(tank, hulls.calcPoses(s));
//   coupling::HydroForce force(system, hydro, hulls.getBodies());
//
// Files including this header need -UNDEBUG (linking nwt_coupling adds it).
#pragma once

#include <string>
#include <vector>

#include <Simbody.h>

#include "nwt/bem/geometry/body.h"
#include "nwt/coupling/statics.h"

namespace nwt::coupling {

class HullSet {
 public:
  /// Adds a hull: `name` (its column prefix in bodies.csv, and what messages call it),
  /// the body whose frame B the `section` is given in. Throws InputError("hulls") for an
  /// empty or repeated name, a body added twice, Ground, or a body not in a subsystem.
  HullSet& add(const std::string& name, const SimTK::MobilizedBody& body, const bem::HullSection& section);

  int size() const { return static_cast<int>(hulls_.size()); }
  /// The sections in B, in the order added (for bem::Tank).
  std::vector<bem::HullSection> getSections() const;
  /// The bodies, in the order added (for HydroForce, CoupledRecording).
  std::vector<SimTK::MobilizedBody> getBodies() const;
  std::vector<std::string> getNames() const;
  /// The pose of every hull (p_WB [m], theta [rad], velocities [m/s, rad/s]) in `state`,
  /// realised here to Velocity if it is not yet: the Simbody model is the one source of
  /// the poses (a hull on a beam sits where its beam puts it).
  std::vector<bem::BodyState> calcPoses(const SimTK::State& state) const;
  /// The hulls for solveStatics, with the poses of `state` as the given ones.
  std::vector<StaticsHull> calcStaticsHulls(const SimTK::State& state) const;

 private:
  struct Hull {
    std::string name;
    SimTK::MobilizedBody body;
    bem::HullSection section;
  };
  std::vector<Hull> hulls_;
};

}  // namespace nwt::coupling

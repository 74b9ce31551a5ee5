// Builds the Simbody model of a scenario's bodies and beams (docs/structure.md):
// every body not carried by a beam is a root (free: Planar on Ground, or a rig's
// Sliders and Pin when motion.dofs holds some; fixed: Weld; prescribed: Planar with a Motion); a beam hangs its links off body `from` and
// carries body `to`, welded to its last link. Part of nwt::scenario (installed,
// docs/api.md "A scenario's Simbody model"); files including it need -UNDEBUG
// (linking nwt::scenario adds it).
//
//   const nwt::app::Scenario sc = nwt::app::loadScenario("data/catamaran.yaml");
//   SimTK::MultibodySystem system;  SimTK::SimbodyMatterSubsystem matter(system);
//   SimTK::GeneralForceSubsystem forces(system);
//   const nwt::app::Structure structure = nwt::app::buildStructure(sc, matter, forces);
//   nwt::coupling::HullSet hulls = nwt::app::hullSet(sc, structure);  // add your own after
#pragma once

#include <Simbody.h>

#include <vector>

#include "nwt/bodies/beam_builder.h"
#include "nwt/bodies/rig.h"
#include "nwt/coupling/hull_set.h"
#include "nwt/scenario/scenario.h"

namespace nwt::app {

struct Structure {
  std::vector<SimTK::MobilizedBody> hulls;  ///< in the order of Scenario::bodies
  std::vector<bodies::Beam> beams;          ///< in the order of Scenario::beams
  /// The rigs of the bodies on one (BodyMotionOptions::onRig), in the order of
  /// Scenario::bodies, and those bodies' indices.
  std::vector<bodies::Rig> rigs;
  std::vector<int> rig_bodies;
};

/// Adds the bodies and beams to `matter`/`forces` (no gravity, no water).
Structure buildStructure(const Scenario& sc, SimTK::SimbodyMatterSubsystem& matter,
                         SimTK::GeneralForceSubsystem& forces);

/// The hulls of `structure` (built by buildStructure from `sc`): each body of sc.bodies
/// with its name and section and the MobilizedBody carrying it, in the order of
/// sc.bodies, so the tank's sections and HydroForce's bodies agree. Hulls added to the
/// model in C++ go on with HullSet::add. Throws InputError("hulls") as HullSet::add does
/// (a structure not built from `sc`).
coupling::HullSet hullSet(const Scenario& sc, const Structure& structure);

/// The natural frequencies [Hz] of the dry structure of `sc` (no water, no gravity;
/// bodies::calcDryModes), lowest first, rigid-body modes as 0: `nwt modes`.
/// Throws nwt::InputError (key "bodies") for a scenario without bodies.
std::vector<double> dryModes(const Scenario& sc);

}  // namespace nwt::app

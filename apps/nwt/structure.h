// Builds the Simbody model of a scenario's bodies and beams (docs/structure.md):
// every body not carried by a beam is a root (free: Planar on Ground; fixed: Weld;
// prescribed: Planar with a Motion); a beam hangs its links off body `from` and
// carries body `to`, welded to its last link.
#pragma once

#include <Simbody.h>

#include <vector>

#include "nwt/bodies/beam_builder.h"
#include "nwt/scenario/scenario.h"

namespace nwt::app {

struct Structure {
  std::vector<SimTK::MobilizedBody> hulls;  ///< in the order of Scenario::bodies
  std::vector<bodies::Beam> beams;          ///< in the order of Scenario::beams
};

/// Adds the bodies and beams to `matter`/`forces` (no gravity, no water).
Structure buildStructure(const Scenario& sc, SimTK::SimbodyMatterSubsystem& matter,
                         SimTK::GeneralForceSubsystem& forces);

/// The natural frequencies [Hz] of the dry structure of `sc` (no water, no gravity;
/// bodies::calcDryModes), lowest first, rigid-body modes as 0: `nwt modes`.
/// Throws nwt::InputError (key "bodies") for a scenario without bodies.
std::vector<double> dryModes(const Scenario& sc);

}  // namespace nwt::app

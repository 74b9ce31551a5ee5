// The Simbody model the bodies tests build on: a system with its matter and force
// subsystems (no gravity unless a test adds it).
#pragma once

#include <Simbody.h>

namespace nwt_test {

struct Model {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
};

}  // namespace nwt_test

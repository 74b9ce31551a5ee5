// A soft horizontal mooring: the linear spring and dashpot that hold a model in a wave
// tank against the slow wave-drift force (docs/scenario.md, `bodies.N.mooring`).
//
// A line from the anchor x_A [m] (a vertical guide in the tank frame W: the line stays
// horizontal) to the station p_B [m] fixed in body B pulls with
//   F_W = (-k (x_P - x_A) - c v_P,x, 0, 0),   x_P, v_P,x: the station's x [m], x velocity [m/s] in W,
// applied at the station, so a station away from B's centre of mass also rolls the body
// (moment (p_P - p_com) x F). k [N/m per metre of width], c [N s/m per metre of width],
// like the tank's other per-unit-width loads. Potential energy k (x_P - x_A)^2 / 2 [J/m]
// (Simbody's system energy includes it; the dashpot's power -c v_P,x^2 is dissipated).
// Files including this header need -UNDEBUG (linking nwt_bodies adds it).
#pragma once

#include <Simbody.h>

namespace nwt::bodies {

/// Mooring parameters (all per metre of the tank's width).
struct MooringOptions {
  double stiffness = 0.0;        ///< k [N/m] >= 0
  double damping = 0.0;          ///< c [N s/m] >= 0
  SimTK::Vec2 point_B{0, 0};     ///< station p_B [m] in the body frame B
  double anchor_x = 0.0;         ///< x_A [m] in W: the station's x where the line is slack
};

/// Adds the mooring of `body` to `forces` and returns the force element. Throws
/// InputError(key + ".stiffness" / ".damping", ...) for a negative or non-finite k or c,
/// and InputError(key) when both are 0 (a mooring that does nothing) or the point or
/// anchor is not finite. `key` names the input in messages (e.g. "bodies.1.mooring").
SimTK::Force::Custom addMooring(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& body,
                                const MooringOptions& m, const std::string& key = "mooring");

/// The mooring's horizontal force F_x [N/m] on the body at a state realised to Velocity:
/// -k (x_P - x_A) - c v_P,x.
double calcMooringForce(const SimTK::State& s, const SimTK::MobilizedBody& body, const MooringOptions& m);

}  // namespace nwt::bodies

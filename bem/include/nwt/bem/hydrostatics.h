// The hydrostatic stiffness of one hull section in still water, per metre of width: what a
// decay test's restoring is (nwt analyze --decay, docs/waves.md) and what sets the natural
// roll frequency of a lone hull (bodies.N.damping: ikeda, Kato's friction frequency).
#pragma once

#include <Eigen/Core>

#include "nwt/bem/body.h"

namespace nwt::bem {

struct HydrostaticStiffness {
  double heave = 0.0;  ///< K33 = -dF_y/dy = rho g b_wl [N/m per metre]
  double roll = 0.0;   ///< K44 = -dM_G/dtheta at constant displacement = rho g A GM [N m/rad per metre]
  double area = 0.0;   ///< the submerged area A [m^2] at the pose
};

/// The stiffness of `hull` at `pose` about its centre of mass com_B (in B), for the still
/// water y_W = level, density rho [kg/m^3] and gravity g [m/s^2], by central differences of the
/// exact hydrostatic load (HullSection::calcSubmerged: F = rho g A e_y at the centroid c):
///   K33 = rho g (A(y - h) - A(y + h)) / (2 h),
///   K44 = -(M(theta + h) - M(theta - h)) / (2 h),  M = rho g A (c_x - G_x) about G,
/// each rolled pose refloated to the area at `pose` (Newton on the heave), h = 1e-6 of the
/// section's size. Exact to O(h^2) for the polygon; a circle is its 720-gon (calcSubmerged).
/// Throws InputError("pose") when the section does not pierce the level at `pose`.
HydrostaticStiffness calcHydrostaticStiffness(const HullSection& hull, const BodyState& pose,
                                              const Eigen::Vector2d& com_B, double density, double gravity,
                                              double level = 0.0);

}  // namespace nwt::bem

// Active absorption at a piston or flap in linear theory, as code: the transfer
// functions behind the paddle's absorbing filter (active_absorber.h, docs/waves.md
// "Active absorption at the paddle").
//
// Complex amplitudes at e^{-i w t}. A paddle whose stroke at the still-water level has
// the velocity U makes at its face (x = 0) the surface elevation (G + E) U: G [s] that of
// the progressive wave, E [s] that of its evanescent modes,
//   G = (i w / g) c_0 cosh(k_0 h) / (-i w),  E = sum_{j >= 1} (i w / g) c_j cosh(k_j h) / (-i w),
// with the modes c_j of paddleModes (second_order.h: a piston, or a flap hinged at the
// depth d below the still water, face x = X (1 + z/d)). G is real (|G| w = H/S, Biesel), E
// imaginary. A wave a_in coming back to the paddle is reflected by the paddle at rest as a_in
// (a wall), so the elevation measured at the paddle is eta_p = 2 a_in + (G + E) U and the wave
// leaving it a_out = a_in + G U. With U = U_0 + U_c, U_0 the target motion (G U_0 the wave
// asked for), a_out = G U_0 for every a_in when
//   U_c = K (eta_p - (G + E) U_0),   K = -1 / (G - E)   [1/s]:
// the paddle's velocity is corrected from the elevation measured at it minus the elevation
// its target motion makes there (Schäffer & Klopman 2000, "Review of multidirectional active
// wave absorption methods", J. Waterway, Port, Coastal, Ocean Eng. 126(2), 88-97: the
// principle, and that the evanescent part of the elevation at the paddle must be in the
// transfer function; the flap's and the piston's G and E here follow from the modes of
// linear wavemaker theory, Dean & Dalrymple 1991 ch. 6, with the flap's shape integral).
// With any gain K the reflection coefficient of the paddle is
//   R = |1 + K (G - E)| / |1 - K (G + E)|;
// K = 0 (no absorption) gives R = 1, the ideal K gives R = 0. In shallow water (kh -> 0)
// E -> 0 and G -> sqrt(h/g) (piston), sqrt(h/g) / 2 (flap hinged at the bottom: the
// depth-mean velocity is U/2): the piston's K -> -sqrt(g/h), the classic shallow-water absorber.
#pragma once

#include <complex>

namespace nwt::bem::analytic {

/// G and E [s] (header) of a paddle: arm = 0 a piston, arm = d in (0, depth] a flap hinged
/// d below the still water; omega [rad/s] > 0; `evanescent` modes (E converges like 1/J^2:
/// 128 modes give it to 1e-4 of itself at kh in [1, 4]). Throws InputError for bad arguments.
struct PaddleElevation {
  std::complex<double> G, E;  ///< [s]
};
PaddleElevation paddleElevationTransfer(double omega, double depth, double gravity, double arm,
                                        int evanescent = 128);

/// The ideal gain K = -1 / (G - E) [1/s].
std::complex<double> idealAbsorptionGain(const PaddleElevation& p);

/// The paddle's reflection coefficient R = |1 + K (G - E)| / |1 - K (G + E)| [-] with the
/// gain K [1/s] (header).
double absorptionReflection(std::complex<double> K, const PaddleElevation& p);

}  // namespace nwt::bem::analytic

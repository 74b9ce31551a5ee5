// Second-order piston and flap wavemaker theory (Schäffer 1996, "Second-order wavemaker theory
// for irregular waves", Ocean Engineering 23(1), 47-88; derived here in complex form,
// docs/waves.md "Second-order generation"). Depth h [m], gravity g [m/s^2], z up from
// the still-water level, x from the paddle at rest.
//
// First order: the stroke X1(t) = sum_n Re(xi_n e^{-i w_n t}) [m] makes
//   phi1 = sum_n Re( e^{-i w_n t} sum_j c_nj cosh k_nj (z + h) e^{i k_nj x} ),
// k_n0 > 0 the progressive root of w^2 = g k tanh kh, k_nj = i kappa_j (j >= 1) the
// evanescent roots (tan kappa h = -w^2 / (g kappa)), and from phi_x = dX1/dt at x = 0,
//   c_nj = -w_n xi_n sinh(k_nj h) / (k_nj^2 N_nj),  N = (sinh 2kh + 2kh) / (4k).
// Second order, for each pair: the free-surface forcing at z = 0,
//   phi2_tt + g phi2_z = -d/dt |grad phi1|^2 + (1/g) phi1_t d/dz (phi1_tt + g phi1_z),
// is met by bound waves P cosh K(z+h) e^{iKx}, K = k_nj + k_ml; the paddle condition
//   phi2_x = dX2/dt - X1 phi1_xx  at x = 0
// then fixes X2 so that the FREE progressive wave at w_n + w_m (wave number k_s) vanishes:
// the projection of the paddle condition on cosh k_s (z + h) is zero.
// Signed frequencies give the difference terms: mode m enters conjugated as w -> -w_m,
// k -> -conj(k), c -> conj(c).
#pragma once

#include <complex>
#include <vector>

namespace nwt::bem::analytic {

using Complex = std::complex<double>;

/// Evanescent root kappa_j [1/m] (j >= 1) of tan(kappa h) = -w^2 / (g kappa), in
/// ((j - 1/2) pi / h, j pi / h); bisection to machine precision. |omega| [rad/s].
double evanescentWaveNumber(double omega, double depth, double gravity, int j);

/// The first-order modes of a paddle at signed angular frequency omega [rad/s]
/// for a unit stroke xi = 1 m at the still-water level: k_0 = sign(omega) k
/// (progressive), k_j = i kappa_j (j = 1..evanescent), c_j [m^2/s per m of stroke].
/// The paddle's face is x = X(t) f(z): a piston f = 1 (arm 0); a flap hinged at z = -d
/// (arm d [m], 0 < d <= h) f = 1 + z/d on [-d, 0] and 0 below (a fixed wall under the
/// hinge), the face of angle atan(X/d) exactly. From phi_x = dX1/dt f at x = 0,
///   c_nj = -w_n xi_n L_nj / (k_nj N_nj),  L = int_{-h}^0 f cosh k (z+h) dz
/// (a piston: L = sinh(kh)/k, the header's formula).
struct PaddleModes {
  double omega = 0.0;
  double arm = 0.0;        ///< [m] 0: piston; else the flap's hinge depth d below the still water
  std::vector<Complex> k;  ///< [1/m]
  std::vector<Complex> c;  ///< [m/s] potential amplitude per m of stroke
  std::vector<Complex> sh, ch;  ///< sinh(k_j h), cosh(k_j h) [-] (for the pair sums)
};
using PistonModes = PaddleModes;
/// Throws InputError for arm < 0 or arm > depth.
PaddleModes paddleModes(double omega, double depth, double gravity, int evanescent, double arm = 0.0);
inline PistonModes pistonModes(double omega, double depth, double gravity, int evanescent) {
  return paddleModes(omega, depth, gravity, evanescent, 0.0);
}

/// The flap's shape integrals [m^2 and m], u = z + h, u_0 = h - d (for a piston, f = 1, f' = 0):
///   shapeCosh(rho)  = int_{-h}^0 f(z) cosh(rho u) dz = (1/d) int_{u_0}^h (u - u_0) cosh(rho u) du,
///   shapeSlope(rho) = int_{-h}^0 f'(z) sinh(rho u) dz = (1/d) int_{u_0}^h sinh(rho u) du,
/// closed forms, or 16-point Gauss-Legendre where |rho| h < 0.5 (the closed forms cancel).
Complex shapeCosh(Complex rho, double depth, double arm);
Complex shapeSlope(Complex rho, double depth, double arm);

/// How X2 is fixed. FreeMode: the free progressive mode at w_a + w_b is removed
/// (projection on cosh k_s (z + h); exact when the evanescent series converges).
/// DepthIntegral: the depth-integrated volume flux of the paddle condition is matched
/// instead; with no evanescent modes this is Madsen (1971) (test_second_order.cpp).
enum class PaddleProjection { FreeMode, DepthIntegral };

/// The ordered-pair transfer g_ab [1/m]: the second-order stroke amplitude at
/// e^{-i (w_a + w_b) t} per unit stroke of a and of b, from the products with a's
/// factor first (each carrying the 1/2 of Re(A)Re(B)). w_a + w_b must not be 0.
/// A flap (a.arm > 0; b.arm must equal it): the paddle condition on x = X(z, t),
///   phi2_x = dX2/dt f - X1 f phi1_xx + X1 f' phi1_z  at x = 0,
/// the last term the face's slope, projected on cosh k_s (z+h) with the shape integrals
/// above, and X2 the stroke at the still-water level (S = shapeCosh(k_s)).
Complex paddleOrderedTransfer(const PaddleModes& a, const PaddleModes& b, double depth, double gravity,
                              PaddleProjection p = PaddleProjection::FreeMode);
inline Complex pistonOrderedTransfer(const PistonModes& a, const PistonModes& b, double depth, double gravity,
                                     PaddleProjection p = PaddleProjection::FreeMode) {
  return paddleOrderedTransfer(a, b, depth, gravity, p);
}

/// Number of evanescent modes the wavemaker uses (the transfer functions converge
/// like 1/J: J = 32 is within about 1.5% of J = 160 for kh in [1, 4]).
constexpr int kSecondOrderEvanescentModes = 32;

/// Second-order piston stroke, as X2(t) = Re sum_{n <= m} G+_nm xi_n xi_m e^{-i (w_n + w_m) t}
///   + Re sum_{w_n > w_m} G-_nm xi_n conj(xi_m) e^{-i (w_n - w_m) t}   [m].
/// G+ [1/m] for w1, w2 > 0 (w1 == w2: the self term g_nn, else g_nm + g_mn);
/// G- [1/m] for w1 > w2 > 0 (g_{n,conj m} + g_{conj m,n}). Throws InputError otherwise.
Complex pistonSumTransfer(double w1, double w2, double depth, double gravity,
                          int evanescent = kSecondOrderEvanescentModes,
                          PaddleProjection p = PaddleProjection::FreeMode);
Complex pistonDifferenceTransfer(double w1, double w2, double depth, double gravity,
                                 int evanescent = kSecondOrderEvanescentModes,
                                 PaddleProjection p = PaddleProjection::FreeMode);
/// The same for a flap hinged arm = d [m] below the still water (0 < d <= h; 0: the
/// piston), X1 and X2 strokes at the still-water level.
Complex flapSumTransfer(double w1, double w2, double depth, double gravity, double arm,
                        int evanescent = kSecondOrderEvanescentModes);
Complex flapDifferenceTransfer(double w1, double w2, double depth, double gravity, double arm,
                               int evanescent = kSecondOrderEvanescentModes);

/// Madsen (1971), "On the generation of long waves", J. Geophys. Res. 76(36): the
/// second-order stroke amplitude [m] of a piston making the regular wave of height
/// H [m] at omega [rad/s]: X2 = H^2 / (32 h) (3 cosh kh / sinh^3 kh - 2 / m1) sin 2wt
/// for X1 = (S/2) sin wt, m1 = H/S the Biesel transfer function.
double madsenPistonStroke(double wave_height, double omega, double depth, double gravity);

}  // namespace nwt::bem::analytic

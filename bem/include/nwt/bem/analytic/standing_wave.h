// Third-order standing wave in finite depth: Tadjbakhsh, I. & Keller, J. B. (1960),
// "Standing surface waves of finite amplitude", J. Fluid Mech. 8(3), 442-451.
//
// TK work in units k = g = 1 (x^ = kx, y^ = ky, eta^ = k eta, phi^ = phi sqrt(k^3/g)),
// with the phase tau = omega t_TK and the expansion (their notation eps^{n+1}/n!)
//   eta^ = eps eta_0 + eps^2 eta_1 + eps^3/2 eta_2,   phi^ = eps phi_0 + eps^2 phi_1 + eps^3/2 phi_2,
//   omega^ = omega/sqrt(gk) = w0 + eps^2/2 w2,   w0 = sqrt(tanh kh),
//   w2 = (9 w0^-7 - 12 w0^-3 - 3 w0 - 2 w0^5) / 32                      (TK frequency correction)
//   eta_0 = sin tau cos x
//   eta_1 = [(w0^2 + w0^-2) + (w0^-2 - 3 w0^-6) cos 2tau] cos 2x / 8
//   eta_2 = b11 sin tau cos x + b13 sin tau cos 3x + b31 sin 3tau cos x + b33 sin 3tau cos 3x
//     b11 = (3 w0^-8 + 6 w0^-4 - 5 + 2 w0^4) / 32
//     b13 = 3 (9 w0^-8 + 27 w0^-4 - 15 + w0^4 + 2 w0^8) / 128
//     b31 = (3 w0^-8 + 18 w0^-4 - 5) / 128
//     b33 = 3 (-9 w0^-12 + 3 w0^-8 - 3 w0^-4 + 1) / 128
//   phi_0 = w0^-1 cos tau cos x C1,   C_n = cosh n(y+h) / cosh nh
//   phi_1 = (w0 - w0^-3) tau/8 - (3 w0 + w0^-3) sin 2tau / 16 - 3/16 (w0 - w0^-7) sin 2tau cos 2x C2
//   phi_2 = beta13 cos tau cos 3x C3 + beta31 cos 3tau cos x C1 + beta33 cos 3tau cos 3x C3
//     beta13 = (1 + 3 w0^4)(3 w0^-9 - 5 w0^-1 + 2 w0^3) / 128
//     beta31 = (9 w0^-9 + 62 w0^-5 - 31 w0^-1) / 128
//     beta33 = (1 + 3 w0^4)(-9 w0^-13 + 22 w0^-9 - 13 w0^-5) / 128
// with Bernoulli's constant zero (phi_t + |grad phi|^2/2 + eta = 0 on the surface).
// The steady part of eta_1 is (w0^2 + w0^-2)/8: a widely copied transcription has
// (w0^2 - w0^-2)/8, which leaves an O(eps^2) residual in the dynamic condition; the
// "+" sign is the consistent one (it gives the classical deep-water eta = a cos x +
// (ka^2/2) cos 2x at maximum displacement). test_standing_wave.cpp checks that the
// kinematic and dynamic surface conditions leave residuals O(eps^4), which pins
// every coefficient above, w2 included. (Coefficients as transcribed from TK's
// third-order solution, e.g. in the erdc/air-water-vv "wavesloshing" benchmark; TK's
// own equation numbers are not quoted here because they were not checked against
// the paper's text: the residual test is the reference for their correctness.)
//
// Frequency: omega = sqrt(gk) [w0 + (eps^2/2) w2]. Deep water (w0 -> 1, w2 -> -1/4):
// omega = sqrt(gk) (1 - (ka)^2/8) + O((ka)^4), the Rayleigh (1915) / Penney & Price
// (1952) result; omega^2 = gk (1 - (ka)^2/4) is the same statement to this order.
// Validity: eps << 1 and, in shallow water, eps / (kh)^3 << 1 (w2 grows like w0^-7).
//
// Conventions here: t = 0 is the instant of maximum displacement (TK's tau = pi/2),
// when the fluid is at rest and Phi = 0 everywhere; x = 0 is an antinode (crest for
// a > 0); y = 0 is the still-water level, the bottom is y = -h. The amplitude a is
// the first-harmonic amplitude of eta(x, 0), which fixes eps through
// k a = eps + (eps^3/2)(b11 - b31).
#pragma once

namespace nwt::bem::analytic {

/// Linear standing/progressive wave frequency sqrt(g k tanh kh) [rad/s].
/// k [1/m], depth [m], gravity [m/s^2] > 0; throws nwt::InputError otherwise.
double linearOmega(double k, double depth, double gravity);

struct StandingWave {
  double a = 0.0;        ///< [m] first-harmonic amplitude of eta(x, 0)
  double k = 0.0;        ///< [1/m] wave number (wavelength 2 pi / k)
  double h = 0.0;        ///< [m] still-water depth
  double g = 0.0;        ///< [m/s^2] gravity
  double epsilon = 0.0;  ///< [-] TK expansion parameter (= ka + O((ka)^3))
  double omega0 = 0.0;   ///< [rad/s] linear frequency sqrt(gk tanh kh)
  double omega = 0.0;    ///< [rad/s] third-order frequency sqrt(gk) (w0 + eps^2 w2 / 2)

  double period() const;  ///< 2 pi / omega [s]
  /// Initial elevation eta(x, t = 0) [m]: first, second and third harmonics.
  double eta0(double x) const;
  /// Elevation eta(x, t) [m] to third order; t [s] from maximum displacement.
  double eta(double x, double t) const;
  /// Velocity potential Phi(x, y, t) [m^2/s] to third order (Phi(x, y, 0) = 0),
  /// satisfying the dynamic condition with zero Bernoulli constant.
  double potential(double x, double y, double t) const;
};

/// Lamb (1932, Hydrodynamics, 6th ed., art. 348): the amplitude ratio a(t) / a0 =
/// exp(-2 nu k^2 t) of a small wave of wave number k [1/m] > 0 under a viscosity nu
/// [m^2/s] >= 0 after t [s] >= 0. For Tian et al.'s (2012) free-surface conditions with
/// a constant nu (bem/breaking.h) it holds for eta and phi alike at any depth (linear
/// theory); the energy decays as its square. Throws nwt::InputError for bad arguments
/// (keys "wavenumber", "viscosity", "time").
double viscousDecay(double nu, double k, double t);

/// Builds the TK standing wave of first-harmonic amplitude a [m] (finite, any sign),
/// wave number k [1/m] > 0 on depth h [m] > 0 under gravity g [m/s^2] > 0.
/// Throws nwt::InputError (keys "amplitude", "wavenumber", "depth", "gravity").
StandingWave tadjbakhshKeller(double a, double k, double h, double g);

}  // namespace nwt::bem::analytic

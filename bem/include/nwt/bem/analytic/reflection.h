// Incident and reflected regular waves from the first harmonics at wave gauges on a
// flat bottom, as code: the analytic reference of the wave report (summary.json
// `incident_wave`), of the absorption checks and of the bottom-profile validation.
//
// At gauge p (x_p [m]) the first harmonic of the elevation, eta_p = Re(Z_p e^{i w t}),
// is the sum of a wave travelling toward +x (incident) and one toward -x (reflected):
//   Z_p = A_I e^{-i k x_p} + A_R e^{+i k x_p},   w^2 = g k tanh k h,
// A_I, A_R the complex amplitudes [m] at x = 0. Two gauges give them exactly (Goda &
// Suzuki 1976); three or more by least squares (Mansard & Funke 1980), which is the
// same fit for two. The fit is singular when every gauge spacing is a multiple of half
// a wavelength: the normal matrix [[n, S*], [S, n]], S = sum_p e^{2 i k x_p}, has the
// eigenvalues n -+ |S|. Its spacing number q = |S| / n [-] is |cos k dx| for two gauges
// dx apart, so Goda & Suzuki's range of good spacings, 0.05 < dx / L < 0.45 (modulo
// L / 2), is q < cos(pi / 10) = 0.951; beyond it noise in Z is amplified by more than
// sqrt((1 + q) / (1 - q)) = 6.3 and the result is flagged (`well_spaced` false).
// References: Goda, Y. & Suzuki, Y. (1976), "Estimation of incident and reflected waves
// in random wave experiments", Proc. 15th Int. Conf. Coastal Eng., 828-845; Mansard,
// E. P. D. & Funke, E. R. (1980), "The measurement of incident and reflected spectra
// using a least squares method", Proc. 17th Int. Conf. Coastal Eng., 154-172.
#pragma once

#include <complex>
#include <vector>

namespace nwt::bem::analytic {

/// Incident and reflected first harmonics on a constant depth.
struct WaveSeparation {
  std::complex<double> incident, reflected;  ///< [m] complex amplitudes A_I, A_R at x = 0
  double reflection = 0.0;                   ///< Kr = |A_R| / |A_I| [-]
  /// [-] ||Z - fit|| / ||Z||: 0 for two gauges; with more, what the two waves do not
  /// explain (evanescent modes, unsteady waves, a sloping bottom).
  double residual = 0.0;
  double spacing = 0.0;     ///< q = |sum_p e^{2 i k x_p}| / n [-] (header), in [0, 1]
  bool well_spaced = true;  ///< q < kGodaSuzukiSpacing: within Goda & Suzuki's range
};

/// cos(pi / 10): the spacing number q at dx / L = 0.05 and 0.45, the ends of Goda &
/// Suzuki's (1976) range for two gauges.
constexpr double kGodaSuzukiSpacing = 0.95105651629515357;

/// The spacing number q = |sum_p e^{2 i k x_p}| / n [-] of gauges at x [m] for the wave
/// number k [1/m] (header): 0 best, 1 singular.
double gaugeSpacingNumber(double k, const std::vector<double>& x);

/// Goda & Suzuki (1976): the two-gauge separation in closed form,
///   A_I = (Z1 e^{i k x2} - Z2 e^{i k x1}) / (2 i sin k (x2 - x1)),
///   A_R = (Z2 e^{-i k x1} - Z1 e^{-i k x2}) / (2 i sin k (x2 - x1)),
/// k [1/m], x1 != x2 [m], Z [m]. Throws nwt::InputError ("gauges") when
/// |sin k (x2 - x1)| < 1e-6 (the gauges half a wavelength apart, or at one place).
WaveSeparation separateGodaSuzuki(double k, double x1, double x2, std::complex<double> Z1,
                                  std::complex<double> Z2);

/// Mansard & Funke (1980) least-squares separation at one frequency: the gauges at
/// x[p] [m] recorded the complex amplitudes Z[p] [m]; fits Z[p] = A_I e^{-i k x[p]} +
/// A_R e^{+i k x[p]} for the wave number k [1/m]. Throws nwt::InputError ("gauges") for
/// fewer than 2 gauges, a size mismatch, or a singular fit: q > 1 - 2e-6 (a normal
/// matrix of condition number above 1e6: every spacing a multiple of half a wavelength).
WaveSeparation separateReflection(double k, const std::vector<double>& x,
                                  const std::vector<std::complex<double>>& Z);

}  // namespace nwt::bem::analytic

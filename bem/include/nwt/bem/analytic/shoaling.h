// Linear shoaling of a wave of fixed frequency over a gently varying depth, and the
// separation of incident and reflected waves from gauge records, as code: the
// analytic references of the bottom-profile validation (docs/validation.md).
// References: Dean & Dalrymple (1991), "Water wave mechanics for engineers and
// scientists", sec. 4.6 (energy flux, Green's law); Mansard & Funke (1980), "The
// measurement of incident and reflected spectra using a least squares method",
// Proc. 17th Int. Conf. Coastal Eng., 154-172.
#pragma once

#include <complex>
#include <vector>

namespace nwt::bem::analytic {

/// Linear shoaling coefficient Ks = A(h) / A(h0) = sqrt(cg(h0) / cg(h)) [-]: the
/// energy flux E cg of a wave of frequency omega [rad/s] conserved between the depths
/// h0 and h [m] (no reflection, no refraction). Throws nwt::InputError on
/// non-positive arguments.
double shoalingCoefficient(double omega, double h0, double h, double gravity);

/// Green's law, the shallow-water limit of shoalingCoefficient: (h0 / h)^(1/4) [-].
double greenLaw(double h0, double h);

/// Incident and reflected first harmonics on a constant depth.
struct WaveSeparation {
  std::complex<double> incident, reflected;  ///< [m] complex amplitudes at x = 0
  double reflection = 0.0;                   ///< Kr = |reflected| / |incident| [-]
};

/// Mansard & Funke (1980) least-squares separation at one frequency: the gauges at
/// x[p] [m] recorded the complex amplitudes Z[p] [m] (eta = Re(Z e^{i omega t}));
/// fits Z[p] = A_I e^{-i k x[p]} + A_R e^{+i k x[p]} (A_I travelling toward +x) for
/// the wave number k [1/m]. Needs >= 2 gauges whose spacings are not multiples of
/// half a wavelength (else the fit is singular): throws nwt::InputError otherwise.
WaveSeparation separateReflection(double k, const std::vector<double>& x,
                                  const std::vector<std::complex<double>>& Z);

}  // namespace nwt::bem::analytic

// Wave spectra and the linear components drawn from them: the irregular and the
// focused (NewWave) wavemaker signals (docs/waves.md).
//  * JONSWAP (Hasselmann et al. 1973), in terms of Hs and Tp:
//      S(f) = Hs^2 / (16 fp) * x^-5 exp(-5/4 x^-4) gamma^r / I(gamma),  x = f / fp,
//      r = exp(-(x - 1)^2 / (2 sigma^2)), sigma = 0.07 (x <= 1) or 0.09 (x > 1),
//    with I(gamma) = int_0^inf x^-5 exp(-5/4 x^-4) gamma^r dx computed numerically,
//    so that m0 = int_0^inf S df = Hs^2 / 16 exactly; gamma = 1 is Pierson-Moskowitz.
//  * Pierson-Moskowitz (Bretschneider form): S(f) = 5/16 Hs^2 fp^4 f^-5 exp(-5/4 (fp/f)^4),
//    I(1) = 1/5 in closed form.
//  * Table: S(f) [m^2/Hz] linear between the given points, 0 outside.
// A component i of the linear sea has the elevation a_i cos(k_i x - omega_i t + phi_i).
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "nwt/bem/tank/tank_options.h"

namespace nwt::bem {

class WaveSpectrum {
 public:
  /// Throws InputError (keys wavemaker.hs, wavemaker.tp, wavemaker.gamma,
  /// wavemaker.spectrum_file) when hs <= 0, tp <= 0, gamma outside [1, 20], or a
  /// table that is not >= 2 strictly increasing finite f >= 0 with finite S >= 0, S not all 0.
  explicit WaveSpectrum(const SpectrumOptions& o);
  /// S(f) [m^2/Hz] at f [Hz] (0 for f <= 0).
  double density(double f) const;
  /// fp = 1/tp [Hz] (Table with tp = 0: the table's frequency of the largest S).
  double peakFrequency() const { return fp_; }
  /// The lowest and highest frequency of a Table [Hz] (0, inf for the analytic spectra).
  double tableMin() const;
  double tableMax() const;
  const SpectrumOptions& options() const { return o_; }

 private:
  SpectrumOptions o_;
  double fp_ = 0.0, norm_ = 0.0;  // norm_ = 1 / I(gamma)
};

/// I(gamma) = int_0^inf x^-5 exp(-5/4 x^-4) gamma^r(x) dx [-] (JONSWAP shape at fp = 1):
/// composite Simpson on [0.25, 12] (4000 intervals) plus the tail beyond 12 in closed form
/// (gamma^r = 1 there to double precision); I(1) = 1/5.
double jonswapShapeIntegral(double gamma);

/// One linear component: elevation a cos(k x - omega t + phase) and the paddle
/// stroke at the still-water level X = stroke sin(omega t - phase) that makes it
/// (stroke = a / (H/S), the Biesel transfer function of the paddle).
struct WaveComponent {
  double f = 0.0;       ///< [Hz]
  double omega = 0.0;   ///< [rad/s]
  double k = 0.0;       ///< [1/m] from omega^2 = g k tanh kh
  double a = 0.0;       ///< [m] wave amplitude
  double phase = 0.0;   ///< [rad]
  double stroke = 0.0;  ///< [m] paddle amplitude at the still-water level
};

/// The component band of a signal: `components` bands of width df = (f_max - f_min)/N,
/// component i at the band centre f_min + (i + 1/2) df.
struct ComponentBand {
  int n = 0;
  double f_min = 0.0, f_max = 0.0;  ///< [Hz]
  double df() const { return (f_max - f_min) / n; }
  double frequency(int i) const { return f_min + (i + 0.5) * df(); }
};
/// The band of wavemaker options (0 = defaults 0.5 fp and 3 fp). Throws InputError
/// (wavemaker.components, wavemaker.f_min, wavemaker.f_max) unless 1 <= N <= 1e5
/// and 0 < f_min < f_max finite.
ComponentBand componentBand(const WavemakerOptions& o, const WaveSpectrum& s);

/// Uniform doubles in [0, 1) from std::mt19937_64 (whose sequence the C++ standard
/// fixes): u = (x >> 11) 2^-53 of each raw 64-bit output, the same on every machine.
class PortableUniform {
 public:
  explicit PortableUniform(std::uint64_t seed) : gen_(seed) {}
  double next() { return static_cast<double>(gen_() >> 11) * 0x1.0p-53; }

 private:
  std::mt19937_64 gen_;
};

/// The paddle's transfer function H/S [-] (bieselFlap or bieselPiston) at wave number k [1/m].
double paddleTransfer(const WavemakerOptions& o, double k, double depth);

/// Irregular sea: phases phi_i = 2 pi u_i for i = 0..N-1 (the first N draws), then,
/// with random_amplitudes, a_i = sqrt(-2 ln(1 - u) S(f_i) df) (Rayleigh, mean square
/// 2 S df; the next N draws), else a_i = sqrt(2 S(f_i) df).
std::vector<WaveComponent> irregularComponents(const WavemakerOptions& o, double depth, double gravity);
/// The spectrum whose shape a focused group takes: `o` with hs = 1 m where hs is not
/// given (> 0), since the group's height is wavemaker.crest.
SpectrumOptions getFocusedShape(const SpectrumOptions& o);
/// NewWave group (Tromans, Anaturk & Hagemeijer 1991): a_i = crest S_i df / sum_j S_j df,
/// phi_i = omega_i focus_t - k_i focus_x, so that every crest meets at (focus_x, focus_t).
/// Only the spectrum's shape is used (spectrum.hs may be 0).
std::vector<WaveComponent> focusedComponents(const WavemakerOptions& o, double depth, double gravity);
/// Bichromatic (or any few given) components: f_i = frequencies[i], a_i = amplitudes[i],
/// phase 0, stroke a_i / (H/S). Throws InputError (wavemaker.frequencies,
/// wavemaker.amplitudes) unless both lists have the same length >= 1, every f is finite
/// > 0 and distinct, every a finite >= 0.
std::vector<WaveComponent> givenComponents(const WavemakerOptions& o, double depth, double gravity);
/// Linear elevation sum_i a_i cos(k_i x - omega_i t + phi_i) [m] at x [m], t [s].
double linearElevation(const std::vector<WaveComponent>& c, double x, double t);

}  // namespace nwt::bem

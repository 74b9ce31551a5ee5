// The largest stable and accurate time step of the free surface (`time.dt: auto`):
// the integrators' amplification on the free surface's oscillations y' = i omega y,
// the phase error they leave per wave period, and the step that keeps both the mesh's
// shortest wave stable and the wavemaker's highest frequency within a phase tolerance.
#pragma once

#include <complex>
#include <limits>

#include "nwt/bem/tank/tank_options.h"

namespace nwt::bem {

/// The step's linear map on y' = i omega y at x = omega dt [-]: its principal root,
/// the one that tends to e^{i x} (RK4: R(i x) = sum_k (i x)^k / k!, k = 0..4; ABM4:
/// PECE, AB4 predictor and AM4 corrector with the final evaluation, as TimeStepper
/// and CoupledSimulation step the fluid). Throws std::invalid_argument for x < 0.
std::complex<double> calcOscillatorAmplification(Integrator method, double x);

/// The spectral radius of that map at x [-], its parasitic roots included: the growth
/// of the fastest-growing mode per step. > 1 is unstable.
double calcOscillatorGrowth(Integrator method, double x);
/// The same at any z = lambda dt of y' = lambda y (a damped mode: Re z < 0; breaking.h's
/// eddy viscosity): |R(z)| for RK4, the largest root of ABM4 PECE's step map.
double calcAmplificationGrowth(Integrator method, std::complex<double> z);

/// The phase error per period of an oscillation resolved with x = omega dt:
/// |arg r(x) - x| 2 pi / x [rad]. To leading order 2 pi |C| x^4 with C the local error
/// constant (RK4: 1/120; ABM4 PECE: 19/720, AM4's).
double calcPhaseErrorPerPeriod(Integrator method, double x);

/// The bound on omega dt that `time.dt: auto` keeps for the mesh's shortest wave
/// [-]: RK4 2.4 (its stability limit on the imaginary axis is 2 sqrt 2); ABM4 0.8
/// (its growth jumps from 1.005 at 0.9 to 1.12 at 1.0; the seed catamaran runs at 0.79
/// and 0.83 and tangles at 0.93, 0.98 and 1.11, docs/scenario.md).
double getOscillatorStepBound(Integrator method);

/// The growth of the free surface's waves over a run [-, natural log per step]: the
/// largest over the mesh's waves of k h = theta in (0, pi] radians a node (x = x_N
/// sqrt(theta / pi), the deep-water dispersion) of ln calcOscillatorGrowth(x), with the
/// smoothing's response R(theta) = 1 - sin^{2p}(theta / 2) (SurfaceFilter of
/// `smoothingPoints` = 2p + 1 nodes; 5: sin^4) applied once every `smoothingEvery`
/// steps (0 = none): max_theta [ln g(x) + ln R(theta) / n]. ABM4 PECE's
/// principal root grows on the imaginary axis (1.0065 a step at x = 0.75), so without
/// smoothing the two-node wave (theta = pi) grows by g(x_N) each step; the smoothing
/// removes it and leaves the slower growth of longer mesh waves. RK4 damps: <= 0.
/// `xN` >= 0 is omega_N dt.
double calcMeshWaveGrowthRate(Integrator method, double xN, int smoothingEvery, int smoothingPoints = 5);

/// The growth of the mesh's waves that `time.dt: auto` allows over a run [-, natural
/// log]: e^3 = 20. Measured on data/catamaran_irregular.yaml (no smoothing): the runs
/// tangled once the two-node wave had grown by e^7-e^11 (dt = 0.019 s at 33 s,
/// 0.0203 s at 34 s, 0.0125 s at 69 s, 0.01 s at 158 s) and dt = 0.005 s (e^1.0 over
/// 600 s) completed.
constexpr double kMeshWaveGrowthLog = 3.0;

/// The highest frequency the wavemaker makes [Hz]: a regular wave's frequency, the
/// largest of a bichromatic pair, a spectrum's band edge f_max (componentBand's
/// default 3 fp when 0); 0 for a file signal and for a wavemaker that does not move.
/// Throws InputError as componentBand and WaveSpectrum do.
double calcTopWaveFrequency(const WavemakerOptions& w);

/// The frequency of the shortest wave a free surface of node spacing dx carries, the
/// two-node wave k = pi / dx in deep water: omega_N = sqrt(g pi / dx) [rad/s].
/// `gravity` [m/s^2], `dx` [m] > 0.
double calcShortestWaveFrequency(double gravity, double dx);

/// Inputs of the automatic step: everything in SI.
struct AutoTimeStepInputs {
  Integrator method = Integrator::ABM4;
  double gravity = 9.81;      ///< [m/s^2]
  double dx_min = 0.0;        ///< [m] the free surface's smallest node spacing, > 0
  double f_top = 0.0;         ///< [Hz] highest wave frequency to keep accurate; 0 = none (stability only)
  double phase_error = 1e-4;  ///< [rad] allowed phase error per period at f_top, > 0
  double wave_speed = 0.0;    ///< [m/s] c of the Courant-type advice c dt / dx_min <= 1 (reported only); 0 = none
  double duration = 0.0;      ///< [s] the run's length (time.end) for the growth limit; 0 = none
  int smoothing_every = 0;    ///< [steps] mesh.smoothing_every (0 = none), for the growth limit
  int smoothing_points = 5;   ///< [nodes] mesh.smoothing_points, the filter's width
  /// [m] > 0 with smoothing_points > 5 and mesh.smoothing_contact_nodes N: the spacing from
  /// which on the wide filter is taken to act alone (MeshOptions::spacingAtNodes(N / 2));
  /// the growth limit is then the worse of the 5-point filter at dx_min and the wide one at
  /// dx_wide. 0 = the wide filter everywhere (at dx_min).
  double dx_wide = 0.0;
};

/// The step chosen and what chose it.
struct AutoTimeStep {
  double dt = 0.0;              ///< [s] the step: the lesser of the two limits, rounded down to 3 significant digits
  double dt_stability = 0.0;    ///< [s] getOscillatorStepBound / omega_N
  double dt_accuracy = std::numeric_limits<double>::infinity();  ///< [s] phase_error met at f_top
  /// [s] the longest step whose mesh waves grow by at most e^kMeshWaveGrowthLog over the
  /// run: (duration / dt) calcMeshWaveGrowthRate(omega_N dt, smoothing_every, smoothing_points) <= 3
  double dt_growth = std::numeric_limits<double>::infinity();
  /// [s] dx_min / wave_speed, the Courant-type advice: reported (and warned of), not a
  /// limit of the step; the seed catamaran runs at c dt / dx = 1.56 (docs/scenario.md)
  double dt_courant = std::numeric_limits<double>::infinity();
  double omega_nyquist = 0.0;   ///< [rad/s] the mesh's shortest wave: sqrt(g pi / dx_min) (deep water)
  double phase_error = 0.0;     ///< [rad] the tolerance met at f_top (AutoTimeStepInputs::phase_error)
};

/// dt for `time.dt: auto`: the largest step with omega_N dt <= getOscillatorStepBound
/// (omega_N = sqrt(g k), k = pi / dx_min, the two-node wave: Dommermuth & Yue's
/// dt^2 <= 8 dx / (pi g) for RK4), calcPhaseErrorPerPeriod(2 pi f_top dt) <=
/// phase_error and the mesh waves' growth over the run within kMeshWaveGrowthLog
/// (dt_growth), rounded down to three significant digits (e.g. 0.0174 s). It does not depend on the outputs: rows between steps are interpolated
/// (nwt/output/output_schedule.h). The Courant-type time dx_min / wave_speed is only
/// reported. Throws InputError (keys time.dt_phase_error, mesh.free_surface_spacing)
/// for a tolerance or spacing that is not positive.
AutoTimeStep calcAutoTimeStep(const AutoTimeStepInputs& in);

}  // namespace nwt::bem

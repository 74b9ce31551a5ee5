// Plain options of a 2D numerical wave tank. SI units throughout; every field
// states its unit. The tank frame W has x along the tank (the wavemaker at rest
// stands at x = 0), y up, and y = 0 at the still-water level; the bottom is at
// y = -depth (or on the piecewise-linear profile TankGeometryOptions::bottom).
// A TankOptions is validated by Tank's constructor (InputError): the one set of rules (the scenario loader's too).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "nwt/bem/tank/surface_filter.h"

namespace nwt::bem {

enum class WavemakerType { None, Flap, Piston };
enum class Integrator { RK4, ABM4 };
/// How dPhi/dt on the wavemaker (and bodies) is obtained for the pressure.
enum class DphiDtMethod {
  BoundaryValueProblem,  ///< solved from its own BVP on the same matrix (default)
  BackwardDifference     ///< the seed's first-order backward difference of Phi
};
enum class InitialSurface { Still, StandingWave, SolitaryWave };

struct FluidOptions {
  double density = 1000.0;  ///< rho [kg/m^3]
  double gravity = 9.81;    ///< g [m/s^2]
};

/// One point of a piecewise-linear bottom: the bed lies at y = -depth at x.
struct BottomPoint {
  double x = 0.0;      ///< [m] along the tank
  double depth = 0.0;  ///< [m] below the still-water level, > 0
};

struct TankGeometryOptions {
  double length = 10.0;  ///< L [m], distance from the wavemaker at rest to the far wall
  /// h [m], still-water depth at the wavemaker (the flat bottom y = -h when `bottom`
  /// is empty); the wavemaker's transfer function uses it.
  double depth = 1.0;
  /// Piecewise-linear bottom d(x) [m]: points with x strictly increasing from 0 to L,
  /// every depth > 0 and finite, bottom.front().depth == depth; empty = flat at
  /// `depth`. Tank puts a corner (double node) at every kink; points where the
  /// profile does not kink (collinear neighbours) are no corners. With a piston
  /// the first piece must be level and its kink beyond the piston's reach
  /// (x_1 > wavemaker.amplitude + mesh.bottom_spacing); a standing or solitary
  /// initial wave needs a flat profile. Tank throws InputError otherwise.
  std::vector<BottomPoint> bottom;
};

/// The wavemaker's signal X(t), the horizontal stroke at the still-water level
/// (docs/waves.md): a sine, a sum of linear components drawn from a spectrum, a
/// focused (NewWave) group, or a table replayed from a file.
enum class WaveSignal { Regular, Irregular, Focused, File, Bichromatic };
/// How the paddle side absorbs the waves that come back to it (docs/waves.md): Zone, the
/// generating-absorbing zone of TankOptions::absorber only (nothing when its length is 0);
/// Active, the paddle's stroke corrected from the elevation measured at it
/// (active_absorber.h), without a zone; Both.
enum class Absorption { Zone, Active, Both };
/// A wave spectrum S(f) [m^2/Hz] (bem/include/nwt/bem/waves/wave_spectrum.h).
enum class SpectrumType { Jonswap, PiersonMoskowitz, Table };

struct SpectrumOptions {
  SpectrumType type = SpectrumType::Jonswap;
  double hs = 0.0;     ///< [m] significant wave height Hm0 = 4 sqrt(m0) (Jonswap, PiersonMoskowitz)
  double tp = 0.0;     ///< [s] peak period (Jonswap, PiersonMoskowitz; Table: 0 = its peak)
  double gamma = 3.3;  ///< [-] JONSWAP peak enhancement, in [1, 20]
  std::vector<double> table_f;  ///< [Hz] Table: strictly increasing frequencies
  std::vector<double> table_S;  ///< [m^2/Hz] Table: S(f) >= 0, linear in between, 0 outside
  std::string source;           ///< Table: the file it was read from, for messages ("" = code)
};

/// A paddle signal sampled in time (signal File): X(t) [m] (kind Stroke: the stroke
/// at the still-water level, piston or flap) or theta(t) [rad] (kind Angle: flap).
struct PaddleTable {
  enum class Kind { Stroke, Angle };
  Kind kind = Kind::Stroke;
  std::vector<double> t;      ///< [s] strictly increasing, >= 4 samples
  std::vector<double> value;  ///< [m] or [rad]
  std::string source;         ///< file name for messages ("" = given in code)
  std::vector<int> lines;     ///< line of each sample in `source` (empty = row index + 2)
};

/// Wavemaker at x = 0. For a flap the angle theta(t) is prescribed so that the
/// horizontal displacement at y = 0 is X(t) = ramp(t) * signal(t); a piston moves
/// as a whole by X(t). Signal Regular: amplitude * sin(2 pi f t).
struct WavemakerOptions {
  WavemakerType type = WavemakerType::Flap;
  double hinge_height = 0.0;  ///< l [m] of the flap hinge above the bottom, 0 <= l < h (a flap only)
  double frequency = 1.0;     ///< f [Hz]; Regular: of the sine; every signal: sets the beach damping
  double amplitude = 0.0;     ///< [m] half the stroke at the still-water level (Regular)
  /// [m] target linear wave height (Regular); when > 0 the Wavemaker derives the
  /// amplitude from it by the Biesel transfer function, amplitude = H / (2 H/S)
  /// (regularAmplitude in wavemaker.h); an amplitude > 0 given too must equal it.
  double wave_height = 0.0;
  double ramp = 2.0;  ///< [s] duration of the smooth (quintic) start-up and stop ramps
  /// [s] time at which the motion starts to ramp down (over `ramp`); > 0, +inf = never.
  double stop = std::numeric_limits<double>::infinity();

  WaveSignal signal = WaveSignal::Regular;
  SpectrumOptions spectrum;  ///< Irregular, Focused
  int components = 200;      ///< [-] Irregular, Focused: number of linear components, in [1, 100000]
  double f_min = 0.0;        ///< [Hz] lowest component band edge; 0 = 0.5 / tp
  double f_max = 0.0;        ///< [Hz] highest band edge; 0 = 3 / tp
  std::uint64_t seed = 0;    ///< Irregular: seed of std::mt19937_64 for the random phases
  bool random_amplitudes = false;  ///< Irregular: Rayleigh amplitudes (else sqrt(2 S df))
  double focus_x = 0.0;      ///< [m] Focused: where the linear group crests
  double focus_t = 0.0;      ///< [s] Focused: when it crests
  double crest = 0.0;        ///< [m] Focused: linear crest amplitude, sum of the a_i
  PaddleTable table;         ///< File
  /// [Hz] Bichromatic: the components' frequencies (> 0, distinct), each making the
  /// linear wave a_i cos(k_i x - omega_i t) with a_i = amplitudes[i] [m] (>= 0).
  std::vector<double> frequencies;
  std::vector<double> amplitudes;  ///< [m] Bichromatic: wave amplitudes, one per frequency
  /// [-] 1: linear paddle motion; 2: plus the second-order correction of Schäffer (1996)
  /// that cancels the spurious free sum- and difference-frequency waves (piston or
  /// flap; every signal but File; second_order_paddle.h). Wavemaker throws InputError
  /// (wavemaker.order) for other values or a File signal.
  int order = 1;
  /// The paddle side's absorption (Zone: as before active absorption existed). Active and
  /// Both need a wavemaker with linear components (not None, not File) and frequency > 0
  /// (the filter's design frequency); Active no absorber zone, Both one (ActiveAbsorber
  /// throws InputError("wavemaker.absorption") otherwise).
  Absorption absorption = Absorption::Zone;
};

/// Absorbing beach: a damping zone on the free surface ending at the far wall
/// (and optionally a second one starting at x = 0, for radiation problems).
/// In it  Dy/Dt = v - nu(x) y  and  DPhi/Dt = ... - nu(x) Phi, with
/// nu(x) = strength * omega * ((x - x0)/length)^2, x0 = L - length, omega = 2 pi f.
struct BeachOptions {
  bool enabled = false;
  double length = 0.0;    ///< [m] length of the damping zone
  double strength = 1.0;  ///< [-] nu_max / omega
  /// [m] length of a second zone at x = 0 (nu = strength omega ((x1 - x)/x1)^2,
  /// x1 = left_length); 0 = none. Only with wavemaker type None, enabled, and left_length + length < L.
  double left_length = 0.0;
};

/// Generating-absorbing zone in front of the wavemaker (wave_absorber.h): on the free
/// surface in [start, start + length] the elevation and the potential relax towards the
/// linear wave the paddle is asked to make, so waves reflected by the bodies are absorbed
/// there instead of re-reflecting from the paddle. length = 0: off.
/// The scenario loader's defaults when an `absorber` section is given: start = tank.depth,
/// length = kZoneWavelengths wavelengths of wavemaker.frequency; strength = 0.3. Measured
/// in a 1 m deep flap tank at 1 Hz (docs/waves.md): the wave coming back leaves it again
/// with 0.43 % of its amplitude (3 wavelengths, strength 0.3), 11 % with 1.6 wavelengths
/// at strength 1 (the default until 2026-12).
constexpr double kZoneWavelengths = 3.0;
struct AbsorberOptions {
  double start = 0.0;     ///< x_a [m] of the zone's paddle-side end (> 0, past the paddle's evanescent near field)
  double length = 0.0;    ///< L [m] of the zone; 0 = no zone
  double strength = 0.3;  ///< [-] nu_max / omega, omega = 2 pi wavemaker.frequency (1 until 2026-12)
  /// [s] time at which the zone switches on (over one period 1 / wavemaker.frequency);
  /// NaN = after the ramp and the slowest component's front has crossed the zone.
  double on = std::numeric_limits<double>::quiet_NaN();
  bool enabled() const { return length > 0.0; }
};

struct MeshOptions {
  /// Most nodes one line of the boundary (the free surface, a wall, the bottom) may
  /// get from its spacing: length / spacing <= 1e5 (a dense BEM matrix of 1e5 nodes
  /// takes 80 GB, so a finer spacing is a typo). Tank throws InputError beyond it.
  static constexpr double kMaxNodesPerLine = 1e5;
  double free_surface_spacing = 0.05;  ///< [m] initial spacing of free-surface nodes
  /// [m] initial free-surface spacing at the bodies' waterline points, growing
  /// linearly to free_surface_spacing over body_transition (the contact of the free
  /// surface with a hull is resolved like the hull's waterline elements); 0 = off.
  /// Tank throws InputError outside {0} U [free_surface_spacing / 100, free_surface_spacing].
  double body_spacing = 0.0;
  double body_transition = 0.5;  ///< [m] > 0 and finite (body_spacing)
  /// The waterline spacing h [m] the contact treatments scale with (waterline.h, jet_cut.h):
  /// body_spacing, else (0) free_surface_spacing.
  double waterlineSpacing() const { return body_spacing > 0.0 ? body_spacing : free_surface_spacing; }
  /// [m] the initial layout's spacing `nodes` nodes from a waterline point (gradedNodes'
  /// law h = body_spacing + (free_surface_spacing - body_spacing) d / body_transition, so
  /// h = body_spacing e^{nodes (free_surface_spacing - body_spacing) / body_transition}),
  /// at most free_surface_spacing; free_surface_spacing without body_spacing.
  double spacingAtNodes(double nodes) const {
    if (body_spacing <= 0.0) return free_surface_spacing;
    return std::min(free_surface_spacing,
                    body_spacing * std::exp(nodes * (free_surface_spacing - body_spacing) / body_transition));
  }
  double wall_spacing = 0.05;          ///< [m] node spacing on walls and wavemaker
  double bottom_spacing = 0.1;         ///< [m] node spacing on the bottom
  /// Smoothing of y and Phi every n steps (SurfaceFilter, surface_filter.h); 0 = off.
  int smoothing_every = 0;
  /// [nodes] the filter's width 2p + 1: 5 (Longuet-Higgins & Cokelet), 7, 9, 11 or 13, the
  /// response 1 - sin^{2p}(k h / 2). Tank throws InputError for any other value.
  int smoothing_points = 5;
  /// [nodes] the filter's strength rises linearly over this many nodes from a hull's
  /// contact (SurfaceFilter::taper); 0 = none. Tank throws InputError below 0.
  int smoothing_taper = 0;
  /// [nodes] within this many nodes of a hull's contact the filter blends linearly to the
  /// 5-point one (SurfaceFilter::contact_nodes); 0 = none. Tank throws InputError below 0.
  int smoothing_contact_nodes = 0;
  /// The filter of smoothing_points, smoothing_taper and smoothing_contact_nodes.
  SurfaceFilter smoothingFilter() const {
    return SurfaceFilter{smoothing_points, smoothing_taper, smoothing_contact_nodes};
  }
  /// Free-surface regridding (bem/geometry/regrid.h): a check every regrid_every steps (0 with
  /// regrid_ratio > 0: every step; both 0: off, the default). Tank throws InputError
  /// for regrid_every < 0.
  int regrid_every = 0;
  /// [-] 0: every check regrids every segment; > 1: only the segments whose spacing
  /// drifted by more than this ratio from its target (spacingDrift). Tank throws
  /// InputError outside {0} U (1, inf).
  double regrid_ratio = 0.0;
};

/// The dense linear solve of each BEM evaluation (BemSolver).
enum class LinearSolver {
  Direct,     ///< a fresh LU factorisation of every evaluation's matrix
  Iterative,  ///< GMRES preconditioned with the LU of an earlier evaluation
  Auto        ///< per solve, whichever the cost model finds cheaper (BemSolver)
};

/// How the hull loads at zero body acceleration (BodyLoads::F0) are integrated.
enum class BodyLoadsMethod {
  /// int Phi_t0 m_i ds by Green's second identity with the added-mass modes psi_i,
  /// the V_n Phi_ss term integrated by parts along each straight hull segment
  /// (Tank::calcBodyLoads): converges at the hulls' sharp corners.
  GreenIdentity,
  /// the Bernoulli pressure of the dPhi/dt solve integrated over the hull: its
  /// Neumann data V_n Phi_ss ~ r^(pi/beta - 2) is not integrable at a convex corner
  /// (fluid angle beta > pi; 271 degrees at the seed's bilges), and the load grows
  /// as such a corner is resolved (docs/validation.md, "The seed's checks").
  PressureIntegral
};

struct SolverOptions {
  LinearSolver linear = LinearSolver::Auto;
  BodyLoadsMethod body_loads = BodyLoadsMethod::GreenIdentity;
  /// [-] GMRES stops at ||A x - b|| <= tolerance ||b|| (each right-hand side).
  double tolerance = 1e-12;
  /// [-] GMRES iterations before it refactorises (then solves directly), in [1, kMaxGmresIterations = 200].
  int max_iterations = 12;
};

/// The time discretisation of the model. How long a run goes and the structure's
/// sub-steps are the run's (RunSettings, run_settings.h).
struct TimeOptions {
  double dt = 0.01;   ///< [s] time step, > 0 (and in (0, RunSettings::end])
  Integrator integrator = Integrator::RK4;
  DphiDtMethod dphidt = DphiDtMethod::BoundaryValueProblem;
  /// [-] ABM4 only: the corrector's evaluation of a step solves on the predictor's
  /// influence matrices and LU when no boundary node has moved more than this
  /// fraction of its element's chord since the predictor's evaluation (Tank::reevaluate),
  /// in [0, 1e-3]; 0 assembles every evaluation.
  double corrector_reuse = 1e-5;
};

/// Initial free surface. Standing wave: eta = a cos(k x) (+ the Tadjbakhsh &
/// Keller higher-order terms), Phi = 0, k = mode * pi / L. Solitary wave of
/// height `amplitude` centred at `x0`.
struct InitialOptions {
  InitialSurface type = InitialSurface::Still;
  double amplitude = 0.0;  ///< [m] crest amplitude a (standing) or height H (solitary)
  int mode = 1;            ///< [-] standing-wave mode number (k = mode pi / L)
  double x0 = 0.0;         ///< [m] solitary-wave crest position at t = 0
};

/// What a breaking crest in open water does (breaking.h, docs/waves.md "Breaking crests").
enum class BreakingMode {
  Model,  ///< the crest is damped by Tian et al.'s eddy viscosity and the run goes on
  Stop,   ///< the run stops (RunError, exit 3) naming the crest
};
struct BreakingOptions {
  BreakingMode mode = BreakingMode::Model;  ///< scenario key waves.breaking
  /// [-] B_th: a crest breaks when B = u / c >= threshold (Barthelemy et al. 2018: 0.85), in (0, 2].
  double threshold = 0.85;
  /// [-] alpha of the eddy viscosity nu = alpha H_b L_b / T_b (Tian, Perlin & Choi 2010, 2012: 0.02), >= 0.
  double alpha = 0.02;
};

/// A wave gauge; its name (the gauges.csv column) is the run's (RunSettings::gauge_names).
struct GaugeOptions {
  double x = 0.0;    ///< [m] position along the tank
  /// Record the paddle's linear incident wave eta_I(x, t) (incident_wave.h) instead of
  /// the free surface: the reference of a body's RAO that the body's own reflection and
  /// the travel from a gauge elsewhere do not spoil. Tank throws InputError without a
  /// wavemaker or with signal file.
  bool incident = false;
};

struct TankOptions {
  FluidOptions fluid;
  TankGeometryOptions tank;
  WavemakerOptions wavemaker;
  BeachOptions beach;
  AbsorberOptions absorber;
  MeshOptions mesh;
  SolverOptions solver;
  TimeOptions time;
  InitialOptions initial;
  std::vector<GaugeOptions> gauges;
  BreakingOptions breaking;
};

}  // namespace nwt::bem

// The 2D numerical wave tank: an immutable model (Tank) and a free-surface state
// (FreeSurfaceState). Fully nonlinear mixed Eulerian-Lagrangian free surface
// (seed Eq. 7): free-surface nodes are fluid particles,
//   Dx/Dt = grad Phi,   DPhi/Dt = -g y + |grad Phi|^2 / 2   (p = 0 on the surface),
// with, in the absorbing beach, -nu(x) y added to Dy/Dt and -nu(x) Phi to DPhi/Dt.
// Wall, bottom and wavemaker nodes are laid anew at every evaluation and slide
// along their boundaries; the free-surface end nodes stay on the walls.
#pragma once

#include <Eigen/Core>

#include "nwt/bem/detail/isa_check.h"
#include <vector>

#include "nwt/bem/waves/active_absorber.h"
#include "nwt/bem/solver/bem_solver.h"
#include "nwt/bem/geometry/body.h"
#include "nwt/bem/geometry/boundary.h"
#include "nwt/bem/waves/breaking_zone.h"
#include "nwt/bem/tank/tank_options.h"
#include "nwt/bem/waves/incident_wave.h"
#include "nwt/bem/waves/wave_absorber.h"
#include "nwt/bem/waves/wavemaker.h"

namespace nwt::bem {

class CornerSingularities;

/// Free-surface nodes ordered from the wavemaker (left) to the far wall (right).
/// With bodies the surface is cut into segments: segment 0 runs from the wavemaker
/// to the first body, segment k from body k-1 to body k, the last one to the far
/// wall; their end nodes sit on the walls and hulls.
struct FreeSurfaceState {
  Eigen::VectorXd x, y, phi;  ///< [m], [m], [m^2/s]
  std::vector<int> segments;  ///< node count of each segment, left to right (sum = size())
  /// The paddle's active absorber states (ActiveAbsorber: [m, m s, m]); empty without it.
  Eigen::VectorXd paddle;
  int size() const { return static_cast<int>(x.size()); }
  int numSegments() const { return static_cast<int>(segments.size()); }
  int segmentStart(int g) const;
  /// Flat vector [x; y; phi; paddle] for the time integrators.
  Eigen::VectorXd pack() const;
  /// Inverse of pack(); `segments` empty = one segment and no paddle states; else the
  /// values after the 3 sum(segments) node values are the paddle states.
  static FreeSurfaceState unpack(const Eigen::VectorXd& v, const std::vector<int>& segments = {});
};

/// Everything one evaluation of the tank computes at time t.
struct TankEvaluation {
  double t = 0;
  BoundaryMesh mesh;
  BemSolver solver;
  Eigen::VectorXd phi, phin;     ///< per mesh node [m^2/s], [m/s]
  Eigen::VectorXd phis, phiss;   ///< Phi_s [m/s], Phi_ss [1/s] per mesh node (BoundaryMesh::tangentialDerivatives of phi)
  Eigen::MatrixX2d u_fs;         ///< fluid velocity at the free-surface state nodes [m/s]
  Eigen::VectorXd dstate;        ///< time derivative of FreeSurfaceState::pack()
  /// The generating-absorbing zone at this evaluation (wave_absorber.h), per mesh node:
  /// nu [1/s] (0 outside the zone and off the free surface), and where nu > 0 the
  /// target eta_I [m], Phi_I [m^2/s]; empty without a zone. The state derivative and
  /// the dPhi/dt problem both read it (Tank::calcAbsorberTargets).
  Eigen::VectorXd zoneNu, zoneEta, zonePhi;
  int fsPiece = -1, wmPiece = -1;  ///< the last free-surface piece (segment 0) and the wavemaker
  std::vector<int> fsPieces;        ///< mesh piece of each free-surface segment
  std::vector<int> segments;        ///< the state's segmentation
  RigidMotion wavemaker;
  std::vector<BodyState> bodies;    ///< body states of this evaluation
  /// Set by the driver before evaluate(): the breaking crests being damped
  /// (breaking.h); empty: none (evaluate() leaves it as it is).
  std::vector<BreakingZone> breaking;
  /// -2 nu phi_zz [m^2/s^2] per node, the eddy viscosity's part of the surface Phi_t
  /// (addBreakingDamping); empty without zones.
  Eigen::VectorXd breakingPhit;
  // Filled by calcBodyLoads():
  bool hasBodyLoads = false;
  BodyLoads loads;
  Eigen::VectorXd phit0;         ///< dPhi/dt at zero body acceleration, per node
  Eigen::MatrixXd psi;           ///< dPhi/dt per unit acceleration of each body mode (N x 3 nb)
  // Filled by calcPressure():
  bool hasPressure = false;
  Eigen::VectorXd phit;          ///< dPhi/dt per node [m^2/s^2]
  Eigen::VectorXd bodyAccel;     ///< the body accelerations calcPressure used (3 nb; empty = zero)
  Eigen::VectorXd pressure;      ///< [Pa] per node (0 on the free surface)
};

/// Integrated measurements of one evaluation.
struct TankMeasurements {
  double volume = 0;          ///< fluid area per unit width [m^2]
  double kinetic = 0;         ///< rho/2 int Phi Phi_n ds [J/m]
  double potential = 0;       ///< rho g int y dA - its still-water value [J/m]
  Eigen::Vector2d wavemakerForce{0, 0};  ///< int p n ds over the wavemaker [N/m]
  /// [fx, fy, mz] at each body origin, in W [N/m, N/m, N m/m]: F0 - Ma a of
  /// calcBodyLoads with the accelerations of calcPressure (solver.body_loads =
  /// green_identity), or the integrated pressure (pressure).
  std::vector<Eigen::Vector3d> bodyLoads;
  double wavemakerMoment = 0; ///< about the hinge (flap) or the bottom end (piston) [N m/m]
  double wavemakerPower = 0;  ///< int p V.n ds [W/m], rate of work done on the fluid
};

/// Checks the geometry of TankGeometryOptions::bottom (at least 2 points, x from 0
/// increasing strictly to L, depths > 0 and finite, the first depth = `depth`) and
/// returns the bed corners in W [m], (x, -d), without the points where the profile
/// does not kink; an empty profile gives the flat bottom {(0, -h), (L, -h)}. Throws
/// InputError naming `tank.bottom`, `tank.bottom.<i>` or `tank.depth`. Tank's
/// constructor adds the rules that involve the wavemaker, the mesh and the gauges.
std::vector<Eigen::Vector2d> bottomCorners(const TankGeometryOptions& tank);

/// The largest displacement of a node between two boundaries with the same pieces
/// and node counts, in chords of a's element that holds it: max over elements e of
/// a and their two nodes i of |p_i(b) - p_i(a)| / chord_e(a) [-]; infinity when the
/// pieces (their kinds or node counts) differ.
double calcBoundaryChange(const BoundaryMesh& a, const BoundaryMesh& b);

class Tank {
 public:
  /// Validates the options (InputError with key, value and unit). `hulls` are the
  /// sections of the bodies floating in the tank (in the order of BodyState lists).
  explicit Tank(const TankOptions& options, std::vector<HullSection> hulls = {});

  const TankOptions& getOptions() const { return o_; }
  const Wavemaker& getWavemaker() const { return wm_; }

  int getNumBodies() const { return static_cast<int>(hulls_.size()); }
  const std::vector<HullSection>& getHulls() const { return hulls_; }

  /// Initial free surface (still water, standing wave or solitary wave), cut by
  /// the bodies at their initial poses. Throws InputError when a body does not
  /// pierce the still surface, bodies overlap or leave the tank.
  FreeSurfaceState initialState(const std::vector<BodyState>& bodies = {}) const;

  /// Builds the boundary at time t, solves the Phi problem and fills the state
  /// derivative. Throws RunError on a broken free surface (crossing nodes, a
  /// surface end leaving its wall, non-finite values) or a body leaving the tank.
  void evaluate(double t, const FreeSurfaceState& s, TankEvaluation& ev) const;
  void evaluate(double t, const FreeSurfaceState& s, const std::vector<BodyState>& bodies,
                TankEvaluation& ev) const;
  /// evaluate() at a state near that of `ev`, an evaluation at the same time t [s]
  /// and segmentation (an ABM4 step's corrector after its predictor): the boundary,
  /// the boundary values, the Phi solve and the derivative are those of (s, bodies),
  /// but when no node of the new boundary lies farther than time.corrector_reuse (> 0)
  /// chords of its element from the node of ev's boundary (calcBoundaryChange), the
  /// solve keeps ev's influence matrices and LU instead of assembling: their error is
  /// O(that displacement), the ABM4 corrector's change O(dt^5). Returns true when it
  /// kept them (Profile::reuses). Throws what evaluate() throws.
  bool reevaluate(double t, const FreeSurfaceState& s, const std::vector<BodyState>& bodies,
                  TankEvaluation& ev) const;

  /// Solves the dPhi/dt problem on the factorisation of `ev` and fills the
  /// pressure on every node (Bernoulli, seed Eq. 15). With bodies, `bodyAccel`
  /// gives [a_x, a_y, alpha] of each body origin (3 nb); calcBodyLoads() must
  /// have run; nullptr = zero accelerations.
  void calcPressure(TankEvaluation& ev, const Eigen::VectorXd* bodyAccel = nullptr) const;

  /// The exact added-mass decomposition dPhi/dt = phit0 + sum_j a_j psi_j over the
  /// 3 rigid modes of every body (1 + 3 nb right-hand sides on one factorisation):
  /// fills ev.loads (F0, Ma), ev.phit0 and ev.psi.
  const BodyLoads& calcBodyLoads(TankEvaluation& ev) const;

  /// The seed's alternative: dPhi/dt on the wavemaker from a backward difference
  /// of Phi at the same material point of the wavemaker, between `prev` (an
  /// evaluation at t - dt) and `ev`. Fills ev.phit / ev.pressure on Neumann nodes.
  void calcPressureBackwardDifference(TankEvaluation& ev, const TankEvaluation& prev) const;

  /// Phi on every body's wetted surface at the time of `ev`, by contour coordinate.
  BodySurfacePhi recordBodyPhi(const TankEvaluation& ev) const;
  /// The seed's explicit scheme for bodies: the pressure on each hull from Bernoulli
  /// (Eq. 15) with DPhi/Dt following the hull point by a backward difference between
  /// `prev` (an earlier time) and `ev`, integrated to loads. No added mass: the
  /// returned Ma is zero and F0 is the whole load (it lags the accelerations).
  BodyLoads calcBodyLoadsBackwardDifference(TankEvaluation& ev, const BodySurfacePhi& prev) const;

  TankMeasurements calcMeasurements(const TankEvaluation& ev) const;

  /// Surface elevation [m] at x [m] from the free-surface spline.
  double calcElevation(const FreeSurfaceState& s, double x) const;
  /// What gauge g records at time t [s]: calcElevation(s, x_g), or for an incident gauge
  /// (GaugeOptions::incident) the paddle's linear wave eta_I(x_g, t) (incident_wave.h) [m].
  double calcGauge(const FreeSurfaceState& s, int g, double t) const;
  /// The paddle's linear incident wave (empty without a wavemaker or with signal file).
  const IncidentWave& getIncidentWave() const { return incident_; }
  /// The paddle's active absorber (off unless wavemaker.absorption is active or both).
  const ActiveAbsorber& getActiveAbsorber() const { return active_; }
  /// The paddle's stroke X [m] at the still-water level and (flap) angle theta [rad] at
  /// time t [s] in state s: the prescribed one, plus the active absorber's correction.
  void calcPaddle(double t, const FreeSurfaceState& s, double& X, double& theta) const;

  /// The smoothing of y and Phi on each free-surface segment by `filter` (surface_filter.h;
  /// the default: Longuet-Higgins & Cokelet's 5 points, f_j <- (-f_{j-2} + 4 f_{j-1} +
  /// 10 f_j + 4 f_{j+1} - f_{j+2}) / 16 on nodes j = 2 .. n-3 of each segment of at least
  /// 7 nodes, the response 1 - sin^4(k h / 2): 0 for the two-node wave).
  static void smooth(FreeSurfaceState& s, const SurfaceFilter& filter = {});
  /// The same linear map on the y and phi thirds of `v`, laid out like
  /// FreeSurfaceState::pack() with these `segments` (the paddle's states after them are
  /// left as they are; a derivative of the state: the
  /// integrator's history, carried through a smoothing).
  static void smoothPacked(Eigen::Ref<Eigen::VectorXd> v, const std::vector<int>& segments,
                           const SurfaceFilter& filter = {});

  /// nu(x) of the absorbing beach [1/s].
  double calcBeachDamping(double x) const;

  /// Potential energy of the still tank, rho g int y dA at rest [J/m]:
  /// -rho g int_0^L d(x)^2 / 2 dx, exact on each linear piece of the bottom
  /// (dx (d0^2 + d0 d1 + d1^2) / 6 per piece).
  double getStillPotential() const { return stillPotential_; }
  /// Fluid area of the still tank [m^2]: int_0^L d(x) dx (trapezoids, exact).
  double getStillVolume() const { return stillVolume_; }

  /// Depth d(x) [m] of the bottom profile below y = 0 at x [m] (linear between the
  /// points; the first and last piece extended beyond [0, L]).
  double calcDepth(double x) const;
  /// The bottom's corners in W [m]: (x, -d) at x = 0, at every kink and at x = L
  /// (points where the profile does not kink are dropped). Flat tank: 2 points.
  const std::vector<Eigen::Vector2d>& getBottomCorners() const { return bed_; }

 private:
  void checkState(double t, const FreeSurfaceState& s, const std::vector<BodyState>& bodies) const;
  /// Whether the nodes j - 1 and j of segment g, out of x order, are one of the first
  /// kContactFoldPairs pairs from a hull's contact, the one farther from it within
  /// kContactFoldPairs h of that hull's outline (h the waterline spacing, mesh.body_spacing,
  /// else mesh.free_surface_spacing): the surface folded over its contact along
  /// the face (a wedge or film closing, a run-up on an overhanging face), which the
  /// after-step treatment cuts (jet_cut.h); checkState lets that one through.
  bool isContactFold(const FreeSurfaceState& s, const std::vector<BodyState>& bodies, int g, int j) const;
  void solveOnBoundary(const FreeSurfaceState& s, const std::vector<BodyState>& bodies, TankEvaluation& ev) const;
  /// ev.zoneNu, zoneEta, zonePhi on ev.mesh at ev.t: the zone's damping and, in one
  /// batch (WaveAbsorber::targets), its target at the free-surface nodes inside it.
  void calcAbsorberTargets(TankEvaluation& ev) const;
  std::vector<Piece> buildPieces(double t, const FreeSurfaceState& s, TankEvaluation& ev) const;
  /// The paddle's stroke and its first rate at (t, s), the active absorber's correction
  /// included; the acceleration is the prescribed one (solveOnBoundary adds the correction's).
  void paddleStroke(double t, const FreeSurfaceState& s, double& X, double& Xd, double& Xdd) const;
  /// Initial free-surface nodes x [m] from a to b (ends included): spacing
  /// mesh.free_surface_spacing, refined toward the ends at bodies to mesh.body_spacing
  /// (gradedNodes of bem/geometry/regrid.h, the law a regrid restores).
  std::vector<double> surfaceNodes(double a, double b, bool bodyAtA, bool bodyAtB) const;
  /// Closest point of body k's hull to r_W (the waterline node's projection).
  Eigen::Vector2d projectOnHull(int k, const BodyState& b, const Eigen::Vector2d& r_W) const;
  void appendBodyPieces(int k, const BodyState& b, const Eigen::Vector2d& right,
                        const Eigen::Vector2d& left, std::vector<Piece>& P) const;
  /// Known part of Phi_tn on every Neumann node (wavemaker and body motion at zero
  /// body acceleration), from Phi_s and Phi_ss.
  Eigen::VectorXd calcKnownPhitn(const TankEvaluation& ev, const Eigen::VectorXd& phis,
                                 const Eigen::VectorXd& phiss) const;
  /// int phit0 m_i ds over the hulls for every body mode i (3 nb), by Green's
  /// identity with the modes psi_i (SolverOptions::body_loads = GreenIdentity).
  /// `phit`, `phitn`: the solved columns of calcBodyLoads (0: phit0, 1 + i: psi_i).
  /// `cs`: Phi (column 0) and psi_i (1 + i) near the hull corners.
  Eigen::VectorXd calcPhit0Moments(const TankEvaluation& ev, const Eigen::MatrixXd& phit,
                                   const Eigen::MatrixXd& phitn, const CornerSingularities& cs) const;
  Eigen::VectorXd calcSurfacePhit(const TankEvaluation& ev, const Eigen::VectorXd& phis) const;
  void fillPressure(TankEvaluation& ev, const Eigen::VectorXd& phis) const;
  /// Throws InputError when body k (pose b) touches or crosses the bottom profile.
  void checkClearsBottom(int k, const BodyState& b) const;
  TankOptions o_;
  std::vector<HullSection> hulls_;
  Wavemaker wm_;
  WaveAbsorber absorber_;  ///< the zone in front of the paddle (absorber.*), after wm_
  ActiveAbsorber active_;  ///< the paddle's active absorption (wavemaker.absorption), after wm_
  IncidentWave incident_;  ///< the paddle's linear wave (incident gauges), after wm_
  double stillPotential_ = 0, stillVolume_ = 0;
  std::vector<Eigen::Vector2d> bed_;  ///< getBottomCorners()
};

}  // namespace nwt::bem

// HydroForce: exact (implicit) added-mass coupling of a HydroModel with Simbody.
// Equations: hydro_force.h and docs/coupling.md.
#include "nwt/coupling/hydro_force.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "nwt/bem/detail/str.h"
#include "nwt/bem/error.h"
#include "nwt/coupling/tank_hydro.h"

namespace nwt::coupling {

using SimTK::GeneralForceSubsystem;
using SimTK::MobilizedBody;
using SimTK::MobilizedBodyIndex;
using SimTK::MultibodySystem;
using SimTK::SimbodyMatterSubsystem;
using SimTK::SpatialVec;
using SimTK::State;
using SimTK::UIndex;
using SimTK::Vec3;

/// The results of one force evaluation: a lazy Stage::Dynamics cache entry of the
/// State (calcForce writes it and marks it realised).
struct HydroResults {
  std::vector<bem::BodyState> bodies;  ///< the body states passed to the model
  bem::BodyLoads loads;                ///< F0 [N/m, N/m, N m/m], Ma [kg/m, kg m/m, kg m^2/m]
  Eigen::VectorXd applied;             ///< F0 - Ma a (3 nb)
  Eigen::VectorXd accel;               ///< a (3 nb) [m/s^2, m/s^2, rad/s^2]
};

/// The loads of a structure sub-step: a discrete variable of the State (it
/// invalidates Stage::Dynamics).
struct FrozenLoads {
  bool active = false;
  bem::BodyLoads loads;
};

class HydroForceImpl : public SimTK::Force::Custom::Implementation {
 public:
  HydroForceImpl(const MultibodySystem& system, HydroModel& model, std::vector<MobilizedBody> bodies)
      : system_(system), model_(model), bodies_(std::move(bodies)) {
    for (const MobilizedBody& b : bodies_) {
      ids_.push_back(b.getMobilizedBodyIndex());
      stations_.push_back(Vec3(0));
    }
  }

  int getNumBodies() const { return static_cast<int>(bodies_.size()); }
  const HydroResults& results(const State& s) const {
    return SimTK::Value<HydroResults>::downcast(subsystem().getCacheEntry(s, resultsIndex_));
  }
  const FrozenLoads& frozen(const State& s) const {
    return SimTK::Value<FrozenLoads>::downcast(subsystem().getDiscreteVariable(s, frozenIndex_));
  }
  FrozenLoads& updFrozen(State& s) const {
    return SimTK::Value<FrozenLoads>::updDowncast(subsystem().updDiscreteVariable(s, frozenIndex_));
  }

  void setSubsystemIndex(SimTK::SubsystemIndex ix) { subsys_ = ix; }

  const SimTK::Subsystem& subsystem() const { return system_.getSubsystem(subsys_); }

  void realizeTopology(State& s) const override {
    const SimbodyMatterSubsystem& matter = system_.getMatterSubsystem();
    if (matter.getNumConstraints() > 0) {
      throw InputError("bodies.constraints",
                       "HydroForce: the matter subsystem has " + std::to_string(matter.getNumConstraints()) +
                           " Constraint(s); constraints are not supported yet by the added-mass solve "
                           "(use mobilizers, Weld, Motion or force elements instead)");
    }
    for (int i = subsys_ + 1; i < system_.getNumSubsystems(); ++i) {
      if (SimTK::ForceSubsystem::isInstanceOf(system_.getSubsystem(SimTK::SubsystemIndex(i)))) {
        throw InputError("bodies.forces",
                         "HydroForce: a force subsystem was created after HydroForce's; create HydroForce "
                         "after all other forces so that their totals are complete when it runs");
      }
    }
    const int nz = model_.getFluidStateSize();
    const Eigen::VectorXd z0 = model_.getInitialFluidState();
    if (z0.size() != nz) {
      throw InputError("fluid.state", "HydroModel::getInitialFluidState() has size " + std::to_string(z0.size()) +
                                          ", getFluidStateSize() is " + std::to_string(nz));
    }
    SimTK::Vector zinit(nz);
    for (int i = 0; i < nz; ++i) zinit[i] = z0[i];
    z0_index_ = subsystem().allocateZ(s, zinit);
    const int nb = getNumBodies();
    HydroResults empty;
    empty.bodies.resize(nb);
    empty.loads.F0 = empty.applied = empty.accel = Eigen::VectorXd::Zero(3 * nb);
    empty.loads.Ma = Eigen::MatrixXd::Zero(3 * nb, 3 * nb);
    resultsIndex_ = subsystem().allocateLazyCacheEntry(s, SimTK::Stage::Dynamics, new SimTK::Value<HydroResults>(empty));
    frozenIndex_ = subsystem().allocateDiscreteVariable(s, SimTK::Stage::Dynamics, new SimTK::Value<FrozenLoads>());
  }

  SimTK::Real calcPotentialEnergy(const State&) const override { return 0; }

  /// The bodies' poses and velocities in W (Stage::Velocity); RunError off the x-y plane.
  void calcBodyStates(const State& s, std::vector<bem::BodyState>& out) const {
    out.resize(bodies_.size());
    for (size_t k = 0; k < bodies_.size(); ++k) {
      const SimTK::Transform& X = bodies_[k].getBodyTransform(s);
      const SimTK::Mat33& R = X.R().asMat33();
      const SpatialVec& V = bodies_[k].getBodyVelocity(s);
      if (std::abs(R(2, 2) - 1.0) > 1e-9 || std::abs(V[0][0]) + std::abs(V[0][1]) + std::abs(V[1][2]) > 1e-9) {
        throw RunError(s.getTime(),
                       "HydroForce: body " + std::to_string(k) + " left the x-y plane (its mobilizer is not planar)");
      }
      bem::BodyState& b = out[k];
      b.p_WB = {X.p()[0], X.p()[1]};
      b.theta = std::atan2(R(1, 0), R(0, 0));
      b.v_WB = {V[1][0], V[1][1]};
      b.omega = V[0][2];
    }
  }

  void calcForce(const State& s, SimTK::Vector_<SpatialVec>& bodyForces, SimTK::Vector_<Vec3>&,
                 SimTK::Vector&) const override {
    const SimbodyMatterSubsystem& matter = system_.getMatterSubsystem();
    const int nb = static_cast<int>(bodies_.size());
    const int n = matter.getNumMobilities();
    const double t = s.getTime();
    HydroResults& res = SimTK::Value<HydroResults>::updDowncast(subsystem().updCacheEntry(s, resultsIndex_));
    bem::BodyLoads& loads = res.loads;

    // 1. Body states and the fluid model.
    calcBodyStates(s, res.bodies);
    const int nz = model_.getFluidStateSize();
    Eigen::VectorXd& zdot = zdot_;  // persistent: no allocation per evaluation
    const FrozenLoads& fz = frozen(s);
    if (fz.active) {
      zdot.setZero(nz);
      loads.F0 = fz.loads.F0;
      loads.Ma = fz.loads.Ma;
    } else {
      ++evaluations_;
      const SimTK::Vector& zs = subsystem().getZ(s);
      Eigen::VectorXd z(nz);
      for (int i = 0; i < nz; ++i) z[i] = zs[z0_index_ + i];
      model_.evaluate(t, z, res.bodies, zdot, loads);
    }
    if (zdot.size() != nz || loads.F0.size() != 3 * nb || loads.Ma.rows() != 3 * nb || loads.Ma.cols() != 3 * nb) {
      throw RunError(t, "HydroForce: HydroModel::evaluate returned zdot of size " + std::to_string(zdot.size()) +
                            " (expected " + std::to_string(nz) + "), F0 of size " + std::to_string(loads.F0.size()) +
                            " and Ma of " + std::to_string(loads.Ma.rows()) + "x" + std::to_string(loads.Ma.cols()) +
                            " (expected " + std::to_string(3 * nb) + ")");
    }
    SimTK::Vector& zd = subsystem().updZDot(s);
    NWT_ASSERT(zd.hasContiguousData() && zd.size() >= z0_index_ + nz, "HydroForce: ZDot not contiguous");
    std::copy(zdot.data(), zdot.data() + nz, &zd[0] + int(z0_index_));

    // 2.-5. The accelerations a of the origins. With no mobility at all (every body
    //    welded to Ground) nothing moves: a = 0 exactly, and Simbody's residual and
    //    calcM, which index their empty vectors, are not called.
    if (n == 0) {
      res.accel.setZero(3 * nb);
    } else {
      calcAccelerations(s, loads, res.accel);
    }

    // 6. F = F0 - Ma a applied at each origin, in Ground.
    res.applied = loads.F0 - loads.Ma * res.accel;
    if (!res.applied.allFinite() || !zdot.allFinite()) {
      throw RunError(t, "HydroForce: non-finite hydrodynamic load or fluid derivative");
    }
    for (int k = 0; k < nb; ++k) {
      bodyForces[ids_[k]] +=
          SpatialVec(Vec3(0, 0, res.applied[3 * k + 2]), Vec3(res.applied[3 * k], res.applied[3 * k + 1], 0));
    }
    subsystem().markCacheValueRealized(s, resultsIndex_);
    if (!fz.active) model_.setAccelerations(res.accel);
  }

  // Steps 2-5 of calcForce for n > 0 mobilities: a = J_F udot_F + b' with udot_F from
  // (M_FF + J_F^T Ma J_F) udot_F = -r_F + J_F^T (F0 - Ma b') (hydro_force.h). Throws
  // RunError(t) when that matrix is not positive definite.
  void calcAccelerations(const State& s, const bem::BodyLoads& loads, Eigen::VectorXd& accel) const {
    const SimbodyMatterSubsystem& matter = system_.getMatterSubsystem();
    const int nb = static_cast<int>(bodies_.size());
    const int n = matter.getNumMobilities();
    const double t = s.getTime();
    // 2. Residual of the other forces with udot = 0 on the free u's, known on the others.
    //    The other forces are the system's Stage::Dynamics totals, which hold every
    //    force of the earlier force subsystems (gravity included) at this point; the
    //    bodyForces/mobilityForces arguments are this subsystem's own (empty) arrays.
    const SimTK::Array_<UIndex>& known = matter.getKnownUDotIndex(s);
    const SimTK::Array_<UIndex>& freeU = matter.getFreeUDotIndex(s);
    SimTK::Vector udot0(n, 0.0);
    if (!known.empty()) {
      SimTK::Vector udotAll;
      SimTK::Vector_<SpatialVec> A_GB;
      matter.calcAccelerationIgnoringConstraints(s, SimTK::Vector(n, 0.0),
                                                 SimTK::Vector_<SpatialVec>(matter.getNumBodies(), SpatialVec(Vec3(0), Vec3(0))),
                                                 udotAll, A_GB);
      for (UIndex u : known) udot0[u] = udotAll[u];
    }
    const SimTK::Vector& otherMobility = system_.getMobilityForces(s, SimTK::Stage::Dynamics);
    const SimTK::Vector_<SpatialVec>& otherBody = system_.getRigidBodyForces(s, SimTK::Stage::Dynamics);
    SimTK::Vector& r = r_;
    matter.calcResidualForceIgnoringConstraints(s, otherMobility, otherBody, udot0, r);

    // 3. M, planar Jacobian rows [vx, vy, wz] of each origin and the bias. (Persistent
    //    buffers: this runs at every force evaluation, many times per step when the
    //    structure is sub-stepped.)
    matter.calcM(s, M_);
    calcPlanarJacobian(s);
    matter.calcBiasForFrameJacobian(s, ids_, stations_, JFdotu_);
    Eigen::MatrixXd& J = J_;
    Eigen::VectorXd& bias = bias_;
    bias.resize(3 * nb);
    NWT_ASSERT(M_.hasContiguousData(), "Simbody matrices not contiguous");
    for (int k = 0; k < nb; ++k)
      for (int i = 0; i < 3; ++i) bias[3 * k + i] = JFdotu_[6 * k + kRow[i]];
    for (UIndex u : known) bias += J.col(u) * udot0[u];

    // 4. (M_FF + J_F^T Ma J_F) udot_F = -r_F + J_F^T (F0 - Ma b').
    const Eigen::Map<const Eigen::MatrixXd> Mm(&M_(0, 0), n, n);
    const int nf = static_cast<int>(freeU.size());
    Eigen::MatrixXd& JFree = JFree_;
    Eigen::MatrixXd& A = A_;
    Eigen::VectorXd& rhs = rhs_;
    if (nf == n) {  // no prescribed motion: the free set is every u, in order
      JFree = J;
      A = Mm;
      rhs.resize(n);
      for (int i = 0; i < n; ++i) rhs[i] = -r[i];
    } else {
      JFree.resize(3 * nb, nf);
      A.resize(nf, nf);
      rhs.resize(nf);
      for (int i = 0; i < nf; ++i) {
        JFree.col(i) = J.col(freeU[i]);
        rhs[i] = -r[freeU[i]];
        for (int j = 0; j < nf; ++j) A(i, j) = Mm(int(freeU[i]), int(freeU[j]));
      }
    }
    const Eigen::MatrixXd& Ma = loads.Ma;
    A.noalias() += JFree.transpose() * Ma * JFree;
    rhs.noalias() += JFree.transpose() * (loads.F0 - Ma * bias);
    Eigen::VectorXd udotF = Eigen::VectorXd::Zero(nf);
    if (nf > 0) {
      ldlt_.compute(A);
      if (ldlt_.info() != Eigen::Success || !ldlt_.isPositive()) {
        throw RunError(t, "HydroForce: M + J^T Ma J is not positive definite: the added-mass matrix Ma is not "
                          "symmetric positive semi-definite (a HydroModel's Ma, or a hull whose wetted surface has "
                          "degenerated, such as a free surface folded at its waterline)");
      }
      udotF = ldlt_.solve(rhs);
    }

    // 5. a = J_F udot_F + b'.
    accel = JFree * udotF + bias;
  }

  // J_ = the rows [vx, vy, wz] of each body's frame Jacobian (3 nb x n), one row per
  // multiplyByFrameJacobianTranspose (a unit force or torque on one body): 3 nb O(n)
  // passes, where calcFrameJacobian forms all six rows of every body.
  void calcPlanarJacobian(const State& s) const {
    const SimbodyMatterSubsystem& matter = system_.getMatterSubsystem();
    const int nb = static_cast<int>(bodies_.size()), n = matter.getNumMobilities();
    J_.resize(3 * nb, n);
    unitF_.resize(nb);
    unitF_ = SpatialVec(Vec3(0), Vec3(0));
    for (int k = 0; k < nb; ++k)
      for (int i = 0; i < 3; ++i) {
        double& unit = unitF_[k][kRow[i] / 3][kRow[i] % 3];  // [torque; force], as the rows [w; v]
        unit = 1.0;
        matter.multiplyByFrameJacobianTranspose(s, ids_, stations_, unitF_, jrow_);
        unit = 0.0;
        for (int u = 0; u < n; ++u) J_(3 * k + i, u) = jrow_[u];
      }
  }
  // The planar rows vx, vy, wz of a body's six frame-Jacobian rows [w; v].
  static constexpr int kRow[3] = {3, 4, 2};

  const MultibodySystem& system_;
  HydroModel& model_;
  std::vector<MobilizedBody> bodies_;
  SimTK::Array_<MobilizedBodyIndex> ids_;
  SimTK::Array_<Vec3> stations_;
  SimTK::SubsystemIndex subsys_;
  // Indices into the State, set at realizeTopology (Simbody's own elements keep
  // theirs the same way).
  mutable SimTK::ZIndex z0_index_;
  mutable SimTK::CacheEntryIndex resultsIndex_;
  mutable SimTK::DiscreteVariableIndex frozenIndex_;
  // A statistic over every State, not a result of one (as Simbody's realization counts).
  mutable long evaluations_ = 0;
  // Work buffers of calcForce: they hold no result (each evaluation overwrites them
  // before reading them), only allocations reused between evaluations.
  mutable SimTK::Vector r_, JFdotu_, jrow_;
  mutable SimTK::Vector_<SpatialVec> unitF_;
  mutable SimTK::Matrix M_;
  mutable Eigen::MatrixXd J_, JFree_, A_;
  mutable Eigen::VectorXd bias_, rhs_, zdot_;
  mutable Eigen::LDLT<Eigen::MatrixXd> ldlt_;
};

namespace {
/// With a TankHydro model: where a body is joined to a hull, the joint is on the hull's
/// section (bem::HullSection::requireAttachment: within a quarter of its size), so that no
/// beam hangs in the air. Checked: a hull joined to a body (at the hull's M frame: a hull
/// welded to a beam's end), a body on a hull by a moving mobilizer (a pin: its hinge), and
/// a body welded to a hull that carries further bodies (a beam's link 1, at its inboard
/// end). Not checked: a body welded to a hull that carries nothing (a lumped mass, a
/// ballast, a rigid beam modelled as one bar): a weld's frame is arbitrary, so its origin
/// need not touch the hull. Hulls on Ground, on other hulls or on a rig (bodies that hang
/// from Ground through no hull) are not checked.
bool hasChildren(const SimbodyMatterSubsystem& matter, MobilizedBodyIndex i) {
  for (MobilizedBodyIndex j(i + 1); j < matter.getNumBodies(); ++j)
    if (matter.getMobilizedBody(j).getParentMobilizedBody().getMobilizedBodyIndex() == i) return true;
  return false;
}

/// Whether a hull is among `b` and its ancestors (a beam's link hangs from its root
/// hull; a rig's carriage hangs from Ground alone).
bool hangsFromAHull(const SimbodyMatterSubsystem& matter, const MobilizedBody& b, const std::map<int, int>& hullOf) {
  for (MobilizedBodyIndex i = b.getMobilizedBodyIndex(); i != SimTK::GroundIndex;
       i = matter.getMobilizedBody(i).getParentMobilizedBody().getMobilizedBodyIndex())
    if (hullOf.count(i)) return true;
  return false;
}

void checkAttachments(const SimbodyMatterSubsystem& matter, const HydroModel& model,
                      const std::vector<MobilizedBody>& hulls) {
  const auto* tank = dynamic_cast<const TankHydro*>(&model);
  if (!tank) return;
  const std::vector<bem::HullSection>& sections = tank->getTank().getHulls();
  std::map<int, int> hullOf;  // MobilizedBodyIndex -> hull k
  for (std::size_t k = 0; k < hulls.size(); ++k) hullOf[hulls[k].getMobilizedBodyIndex()] = static_cast<int>(k);
  for (MobilizedBodyIndex i(1); i < matter.getNumBodies(); ++i) {
    const MobilizedBody& b = matter.getMobilizedBody(i);
    const MobilizedBody& parent = b.getParentMobilizedBody();
    const auto self = hullOf.find(i), up = hullOf.find(parent.getMobilizedBodyIndex());
    if ((self == hullOf.end()) == (up == hullOf.end()) || parent.isGround()) continue;
    const bool child = self != hullOf.end();  // the hull is b itself, joined at its M frame
    if (!child && MobilizedBody::Weld::isInstanceOf(b) && !hasChildren(matter, i)) continue;  // a welded lone mass
    if (child && !hangsFromAHull(matter, parent, hullOf)) continue;  // on a rig (bodies/rig.h): its axle may be anywhere
    const int k = child ? self->second : up->second;
    const Vec3 p = child ? b.getDefaultOutboardFrame().p() : b.getDefaultInboardFrame().p();
    sections[k].requireAttachment(
        {p[0], p[1]},
        bem::detail::cat("HydroForce: the joint of MobilizedBody ", int(child ? parent.getMobilizedBodyIndex() : i),
                         " (a beam's link?) to hull ", k),
        "bodies", bem::detail::cat("body ", k));
  }
}

HydroForceImpl* checkedImpl(MultibodySystem& system, HydroModel& model, std::vector<MobilizedBody>& bodies) {
  if (bodies.empty()) throw InputError("bodies", "HydroForce: no bodies given");
  if (model.getNumBodies() != static_cast<int>(bodies.size())) {
    throw InputError("bodies", "HydroForce: the HydroModel has " + std::to_string(model.getNumBodies()) +
                                   " bodies, " + std::to_string(bodies.size()) + " MobilizedBodies given");
  }
  if (model.getFluidStateSize() < 0 || model.getInitialFluidState().size() != model.getFluidStateSize()) {
    throw InputError("fluid.state", "HydroForce: HydroModel::getInitialFluidState() size " +
                                        std::to_string(model.getInitialFluidState().size()) +
                                        " differs from getFluidStateSize() " +
                                        std::to_string(model.getFluidStateSize()));
  }
  const SimbodyMatterSubsystem& matter = system.getMatterSubsystem();
  std::set<int> seen;
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const MobilizedBody& b = bodies[k];
    if (b.isEmptyHandle() || !b.isInSubsystem() ||
        b.getMatterSubsystem().getMySubsystemIndex() != matter.getMySubsystemIndex()) {
      throw InputError("bodies", "HydroForce: body " + std::to_string(k) + " is not in the system's matter subsystem");
    }
    if (b.isGround()) throw InputError("bodies", "HydroForce: body " + std::to_string(k) + " is Ground");
    if (!seen.insert(b.getMobilizedBodyIndex()).second) {
      throw InputError("bodies", "HydroForce: body " + std::to_string(k) + " is given twice");
    }
  }
  if (matter.getNumConstraints() > 0) {
    throw InputError("bodies.constraints", "HydroForce: the matter subsystem has " +
                                               std::to_string(matter.getNumConstraints()) +
                                               " Constraint(s); constraints are not supported yet by the "
                                               "added-mass solve (use mobilizers, Weld, Motion or force elements)");
  }
  checkAttachments(matter, model, bodies);
  return new HydroForceImpl(system, model, bodies);
}
}  // namespace

HydroForce::HydroForce(MultibodySystem& system, HydroModel& model, std::vector<MobilizedBody> bodies)
    : forces_(std::make_unique<GeneralForceSubsystem>(system)) {
  impl_ = checkedImpl(system, model, bodies);
  impl_->setSubsystemIndex(forces_->getMySubsystemIndex());
  force_ = SimTK::Force::Custom(*forces_, impl_);  // takes ownership of impl_
}

HydroForce::~HydroForce() = default;

const bem::BodyLoads& HydroForce::getLoads(const State& state) const { return impl_->results(state).loads; }
const Eigen::VectorXd& HydroForce::getAppliedLoads(const State& state) const {
  return impl_->results(state).applied;
}
const Eigen::VectorXd& HydroForce::getAccelerations(const State& state) const { return impl_->results(state).accel; }
const std::vector<bem::BodyState>& HydroForce::getBodyStates(const State& state) const {
  return impl_->results(state).bodies;
}
long HydroForce::getNumEvaluations() const { return impl_->evaluations_; }
int HydroForce::getNumBodies() const { return impl_->getNumBodies(); }

bool HydroForce::remapFluidState(const State& state, long step, Eigen::VectorXd& z, HydroModel::FluidCarry& carry) {
  return impl_->model_.remapFluidState(step, state.getTime(), z, calcBodyStates(state), carry);
}
std::vector<bem::BodyState> HydroForce::calcBodyStates(const State& state) const {
  std::vector<bem::BodyState> b;
  impl_->calcBodyStates(state, b);
  return b;
}
const HydroModel& HydroForce::getModel() const { return impl_->model_; }
HydroModel& HydroForce::updModel() { return impl_->model_; }

void HydroForce::setFrozenLoads(State& state, const bem::BodyLoads& loads) const {
  const int n3 = 3 * impl_->getNumBodies();
  if (loads.F0.size() != n3 || loads.Ma.rows() != n3 || loads.Ma.cols() != n3) {
    throw InputError("loads", bem::detail::cat("HydroForce::setFrozenLoads: F0 of size ", loads.F0.size(), " and Ma of ",
                                               loads.Ma.rows(), "x", loads.Ma.cols(), " (expected ", n3, ")"));
  }
  FrozenLoads& f = impl_->updFrozen(state);
  f.active = true;
  f.loads.F0 = loads.F0;  // no reallocation after the first sub-step
  f.loads.Ma = loads.Ma;
}

void HydroForce::clearFrozenLoads(State& state) const {
  if (impl_->frozen(state).active) impl_->updFrozen(state).active = false;
}

bool HydroForce::isFrozen(const State& state) const { return impl_->frozen(state).active; }

int HydroForce::getFluidYIndex(const State& state) const {
  return state.getNQ() + state.getNU() + state.getZStart(forces_->getMySubsystemIndex()) + impl_->z0_index_;
}

int HydroForce::getFluidStateSize() const { return impl_->model_.getFluidStateSize(); }

Eigen::VectorXd HydroForce::getFluidState(const State& state) const {
  const SimTK::Vector& z = forces_->getZ(state);
  const int nz = impl_->model_.getFluidStateSize();
  Eigen::VectorXd out(nz);
  for (int i = 0; i < nz; ++i) out[i] = z[impl_->z0_index_ + i];
  return out;
}

void HydroForce::setFluidState(State& state, const Eigen::VectorXd& z) const {
  const int nz = impl_->model_.getFluidStateSize();
  if (z.size() != nz) {
    throw InputError("fluid.state", "HydroForce::setFluidState: size " + std::to_string(z.size()) + ", expected " +
                                        std::to_string(nz));
  }
  SimTK::Vector& zs = forces_->updZ(state);
  for (int i = 0; i < nz; ++i) zs[impl_->z0_index_ + i] = z[i];
}

}  // namespace nwt::coupling

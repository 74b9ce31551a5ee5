// Static equilibrium of floating hulls on a Simbody structure: Newton on the free q
// with a finite-difference Jacobian of Simbody's residual plus the exact hydrostatics
// (statics.h, docs/statics.md).
#include "nwt/coupling/statics.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "nwt/bem/error.h"

namespace nwt::coupling {

bem::BodyState calcBodyPose(const SimTK::State& state, const SimTK::MobilizedBody& body) {
  const SimTK::Transform& X = body.getBodyTransform(state);
  const SimTK::Mat33& R = X.R().asMat33();
  bem::BodyState b;
  b.p_WB = {X.p()[0], X.p()[1]};
  b.theta = std::atan2(R(1, 0), R(0, 0));
  return b;
}

namespace {

constexpr double kPi = 3.14159265358979323846;

/// One free generalized coordinate: its q and u slots, its body and its scales.
struct Coordinate {
  int q = 0, u = 0;
  SimTK::MobilizedBodyIndex body;
  bool rotation = false;
};

class StaticsProblem {
 public:
  StaticsProblem(const SimTK::MultibodySystem& system, SimTK::State& s, const std::vector<StaticsHull>& hulls,
                 const StaticsOptions& o)
      : system_(system), matter_(system.getMatterSubsystem()), s_(s), hulls_(hulls), o_(o) {
    system_.realize(s_, SimTK::Stage::Instance);
    for (SimTK::MobilizedBodyIndex i(1); i < matter_.getNumBodies(); ++i) {
      const SimTK::MobilizedBody& b = matter_.getMobilizedBody(i);
      if (b.hasMotion() || b.getNumQ(s_) == 0) continue;
      const bool planar = SimTK::MobilizedBody::Planar::isInstanceOf(b);
      const bool slider = SimTK::MobilizedBody::Slider::isInstanceOf(b);
      if (!planar && !slider && !SimTK::MobilizedBody::Pin::isInstanceOf(b))
        throw InputError("initial.statics", fmt::format("statics: MobilizedBody {} is neither Planar, Pin nor "
                                                        "Slider (only planar structures are supported)", int(i)));
      if (slider && isSway(b)) continue;  // a rig's sway on Ground: neutral, held
      for (int j = 0; j < b.getNumQ(s_); ++j) {
        // Planar q = [theta, x, y]: x of a body on Ground is neutral (sway), held.
        if (planar && j == 1 && b.getParentMobilizedBody().isGround()) continue;
        coords_.push_back({int(b.getFirstQIndex(s_)) + j, int(b.getFirstUIndex(s_)) + j, i, j == 0 && !slider});
      }
    }
    double size = 0.0;
    for (const auto& h : hulls_) {
      if (!h.body.isInSubsystem() || &h.body.getMatterSubsystem() != &matter_)
        throw InputError("initial.statics", fmt::format("statics: body `{}` is not of this system", h.name));
      size = std::max(size, sectionSize(h.section));
      double a;
      Eigen::Vector2d c;
      h.section.calcSubmerged(h.given.p_WB, h.given.theta, std::numeric_limits<double>::max(), a, c);
      fullArea_.push_back(a);
    }
    system_.realize(s_, SimTK::Stage::Position);
    L_ = size;
    W_ = o_.gravity * matter_.calcSystemMass(s_);
    areas_.assign(hulls_.size(), 0.0);
  }

  int size() const { return static_cast<int>(coords_.size()); }
  const std::vector<Coordinate>& coordinates() const { return coords_; }
  long evaluations() const { return evaluations_; }
  double lengthScale() const { return L_; }
  /// s_i [N/m or N m/m]: the residual scale of coordinate i.
  double forceScale(int i) const { return coords_[i].rotation ? W_ * L_ : W_; }
  /// The step scale of coordinate i [m or rad].
  double stepScale(int i) const { return coords_[i].rotation ? 1.0 : L_; }

  Eigen::VectorXd current() const {
    Eigen::VectorXd x(size());
    for (int i = 0; i < size(); ++i) x[i] = s_.getQ()[coords_[i].q];
    return x;
  }

  /// f_i / s_i: the scaled generalized forces on the free coordinates at x (u = 0);
  /// leaves x in the state and the hulls' submerged areas in areas().
  Eigen::VectorXd residual(const Eigen::VectorXd& x) {
    ++evaluations_;
    for (int i = 0; i < size(); ++i) s_.updQ()[coords_[i].q] = x[i];
    s_.updU() = 0;
    system_.realize(s_, SimTK::Stage::Dynamics);
    const SimTK::Vector mobility = system_.getMobilityForces(s_, SimTK::Stage::Dynamics);
    SimTK::Vector_<SimTK::SpatialVec> bodyForces = system_.getRigidBodyForces(s_, SimTK::Stage::Dynamics);
    for (size_t k = 0; k < hulls_.size(); ++k) {
      const bem::BodyState p = calcBodyPose(s_, hulls_[k].body);
      Eigen::Vector2d c_W;
      hulls_[k].section.calcSubmerged(p.p_WB, p.theta, o_.level, areas_[k], c_W);
      if (areas_[k] <= 0.0) continue;
      const SimTK::Vec3 station_B = hulls_[k].body.findStationAtGroundPoint(s_, SimTK::Vec3(c_W.x(), c_W.y(), 0));
      matter_.addInStationForce(s_, hulls_[k].body.getMobilizedBodyIndex(), station_B,
                                SimTK::Vec3(0, o_.density * o_.gravity * areas_[k], 0), bodyForces);
    }
    Eigen::VectorXd f(size());
    if (size() == 0) return f;  // nothing free (Simbody's residual indexes an empty vector without mobilities)
    SimTK::Vector r;
    matter_.calcResidualForceIgnoringConstraints(s_, mobility, bodyForces, SimTK::Vector(matter_.getNumMobilities(), 0.0), r);
    for (int i = 0; i < size(); ++i) f[i] = -r[coords_[i].u] / forceScale(i);
    return f;
  }

  /// d(residual)/dx by central differences, columns scaled by stepScale (d f_s / d xi).
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& x) {
    const int n = size();
    Eigen::MatrixXd J(n, n);
    for (int j = 0; j < n; ++j) {
      const double h = 1e-6 * stepScale(j);
      Eigen::VectorXd xp = x, xm = x;
      xp[j] += h;
      xm[j] -= h;
      J.col(j) = (residual(xp) - residual(xm)) * (stepScale(j) / (2 * h));
    }
    residual(x);  // leave the state at x
    return J;
  }

  const std::vector<double>& areas() const { return areas_; }
  const std::vector<double>& fullAreas() const { return fullArea_; }

  /// The hull that moves most (roll, or heave / L) along the scaled direction v from x:
  /// the one an unstable mode tips over. Leaves the state at x.
  std::string dominantHull(const Eigen::VectorXd& x, const Eigen::VectorXd& v) {
    std::vector<bem::BodyState> at;
    residual(x);
    for (const auto& h : hulls_) at.push_back(calcBodyPose(s_, h.body));
    Eigen::VectorXd xv = x;
    for (int i = 0; i < size(); ++i) xv[i] += 1e-6 * v[i] * stepScale(i);
    residual(xv);
    size_t best = 0;
    double most = -1;
    for (size_t k = 0; k < hulls_.size(); ++k) {
      const bem::BodyState b = calcBodyPose(s_, hulls_[k].body);
      const double m = std::abs(b.theta - at[k].theta) + std::abs(b.p_WB.y() - at[k].p_WB.y()) / L_;
      if (m > most) most = m, best = k;
    }
    residual(x);
    return hulls_[best].name;
  }

  /// The scenario name of the body that coordinate i moves: its hull, or the hull its
  /// beam link hangs from.
  std::string ownerName(int i) const {
    for (SimTK::MobilizedBodyIndex b = coords_[i].body; b != SimTK::GroundIndex;
         b = matter_.getMobilizedBody(b).getParentMobilizedBody().getMobilizedBodyIndex())
      for (const auto& h : hulls_)
        if (h.body.getMobilizedBodyIndex() == b)
          return b == coords_[i].body ? h.name : fmt::format("{} (a link of its beam)", h.name);
    return fmt::format("MobilizedBody {}", int(coords_[i].body));
  }

 private:
  /// A Slider on Ground along W's x (bodies/rig.h: a rig's sway), whose coordinate no
  /// still-water load stiffens.
  static bool isSway(const SimTK::MobilizedBody& b) {
    const SimTK::Vec3 axis = b.getDefaultInboardFrame().R().x();  // the Slider moves along F's x
    return b.getParentMobilizedBody().isGround() && std::abs(axis[1]) < 1e-12 && std::abs(axis[2]) < 1e-12;
  }
  static double sectionSize(const bem::HullSection& s) {
    if (s.shape == bem::HullSection::Shape::Circle) return 2 * s.radius;
    Eigen::Vector2d lo = s.vertices_B[0], hi = lo;
    for (const auto& v : s.vertices_B) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
    return (hi - lo).maxCoeff();
  }

  const SimTK::MultibodySystem& system_;
  const SimTK::SimbodyMatterSubsystem& matter_;
  SimTK::State& s_;
  const std::vector<StaticsHull>& hulls_;
  const StaticsOptions& o_;
  std::vector<Coordinate> coords_;
  std::vector<double> areas_, fullArea_;
  double L_ = 1.0, W_ = 1.0;
  long evaluations_ = 0;
};

/// Throws the InputError of a failed solve: a hull fully submerged (sinks) or dry
/// (leaves the water) at the last iterate, else `why` at the body of the largest residual.
[[noreturn]] void fail(const StaticsProblem& p, const std::vector<StaticsHull>& hulls, const Eigen::VectorXd& f,
                       int iterations, const std::string& why) {
  std::string what, sunk, dry;
  for (size_t k = 0; k < hulls.size(); ++k) {
    if (p.areas()[k] >= p.fullAreas()[k] * (1 - 1e-9)) sunk += (sunk.empty() ? "`" : ", `") + hulls[k].name + "`";
    if (p.areas()[k] <= 0.0) dry += (dry.empty() ? "`" : ", `") + hulls[k].name + "`";
  }
  if (!sunk.empty())
    what = fmt::format("body {} sinks (fully submerged: the buoyancy cannot carry the weight)", sunk);
  else if (!dry.empty())
    what = fmt::format("body {} leaves the water (no submerged area)", dry);
  if (sunk.find(',') != std::string::npos) what.replace(0, 4, "bodies"), what.replace(what.find(" sinks"), 6, " sink");
  if (what.empty() && why.find('`') != std::string::npos) what = why;  // names its body already
  if (what.empty()) {
    Eigen::Index i = 0;
    if (f.size() > 0) f.cwiseAbs().maxCoeff(&i);
    what = fmt::format("{} at body `{}`", why, f.size() > 0 ? p.ownerName(int(i)) : std::string("?"));
  }
  throw InputError("initial.statics",
                   fmt::format("initial.statics: no static equilibrium in still water: {}; last residual "
                               "|f|/(W, W L) = {:.3e} after {} Newton iterations",
                               what, f.size() > 0 ? f.cwiseAbs().maxCoeff() : 0.0, iterations));
}

/// The Newton step -J^-1 f, limited to 0.1 rad / 0.1 L per coordinate (in scaled xi).
bool newtonStep(const Eigen::MatrixXd& J, const Eigen::VectorXd& f, Eigen::VectorXd& dxi) {
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(J);
  qr.setThreshold(1e-12);
  if (qr.rank() < J.cols()) return false;
  dxi = qr.solve(-f);
  const double big = dxi.cwiseAbs().maxCoeff();
  if (big > 0.1) dxi *= 0.1 / big;
  return dxi.allFinite();
}

}  // namespace

StaticsResult solveStatics(const SimTK::MultibodySystem& system, SimTK::State& state,
                           const std::vector<StaticsHull>& hulls, const StaticsOptions& o) {
  if (!(o.tolerance > 0) || o.max_iterations < 1 || !(o.density > 0) || !(o.gravity > 0) || !std::isfinite(o.level))
    throw InputError("initial.statics", "statics: options need tolerance > 0, max_iterations >= 1, density > 0, "
                                        "gravity > 0 and a finite level");
  if (hulls.empty()) throw InputError("initial.statics", "statics: no hulls given");
  const auto wall0 = std::chrono::steady_clock::now();
  StaticsProblem p(system, state, hulls, o);
  const int n = p.size();
  Eigen::VectorXd scale(n);
  for (int i = 0; i < n; ++i) scale[i] = p.stepScale(i);
  Eigen::VectorXd x = p.current();
  Eigen::VectorXd f = p.residual(x);
  Eigen::MatrixXd J;
  StaticsResult out;
  auto merit = [](const Eigen::VectorXd& v) { return v.squaredNorm(); };
  for (; n > 0 && f.cwiseAbs().maxCoeff() > o.tolerance; ++out.iterations) {
    if (out.iterations == o.max_iterations) fail(p, hulls, f, out.iterations, "Newton did not converge");
    J = p.jacobian(x);
    Eigen::VectorXd dxi;
    if (!newtonStep(J, f, dxi)) fail(p, hulls, f, out.iterations, "the stiffness is singular");
    double alpha = 1.0;
    const double m0 = merit(f);
    for (int ls = 0;; ++ls, alpha *= 0.5) {
      if (ls == 30) fail(p, hulls, f, out.iterations, "the line search found no decrease");
      const Eigen::VectorXd xt = x + alpha * dxi.cwiseProduct(scale);
      const Eigen::VectorXd ft = p.residual(xt);
      if (ft.allFinite() && merit(ft) <= (1 - 1e-4 * alpha) * m0) {
        x = xt;
        f = ft;
        break;
      }
    }
    for (size_t k = 0; k < hulls.size(); ++k)
      if (std::abs(calcBodyPose(state, hulls[k].body).theta - hulls[k].given.theta) > kPi / 2)
        fail(p, hulls, f, out.iterations + 1, fmt::format("body `{}` capsizes (heels past 90 deg)", hulls[k].name));
  }
  if (n > 0) {
    // Stability: K = -(J + J^T)/2 in the scaled coordinates must be positive definite
    // (J of the last Newton iteration, one quadratic step from here, or at x).
    if (out.iterations == 0) J = p.jacobian(x);
    const Eigen::MatrixXd K = -0.5 * (J + J.transpose());
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(K);
    out.min_stiffness = eig.eigenvalues()[0];
    if (out.min_stiffness <= 1e-12 * eig.eigenvalues().cwiseAbs().maxCoeff())
      fail(p, hulls, f, out.iterations,
           fmt::format("the equilibrium is unstable (stiffness eigenvalue {:.3e} <= 0): body `{}` capsizes",
                       out.min_stiffness, p.dominantHull(x, eig.eigenvectors().col(0))));
  }
  out.residual = n > 0 ? f.cwiseAbs().maxCoeff() : 0.0;
  out.evaluations = p.evaluations();
  out.free_coordinates = n;
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  system.realize(state, SimTK::Stage::Position);
  for (size_t k = 0; k < hulls.size(); ++k) {
    StaticsBodyResult b;
    b.name = hulls[k].name;
    b.pose = calcBodyPose(state, hulls[k].body);
    b.heel = b.pose.theta;
    b.offset << b.pose.p_WB - hulls[k].given.p_WB, b.pose.theta - hulls[k].given.theta;
    b.area = p.areas()[k];
    double lowest = std::numeric_limits<double>::infinity();
    if (hulls[k].section.shape == bem::HullSection::Shape::Circle)
      lowest = b.pose.toWorld(hulls[k].section.center_B).y() - hulls[k].section.radius;
    else
      for (const auto& v : hulls[k].section.vertices_B) lowest = std::min(lowest, b.pose.toWorld(v).y());
    b.draft = o.level - lowest;
    out.bodies.push_back(b);
  }
  return out;
}

}  // namespace nwt::coupling

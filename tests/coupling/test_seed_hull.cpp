// The seed's catamaran hull (seed section 3, Fig. 6), reconstructed (docs/catamaran.md):
// hydrostatics and free-decay runs with the coupled BEM-Simbody model that MEASURE
// the two natural frequencies the seed states: a single hull's roll (about 0.47 Hz)
// and the rigid catamaran's heave (0.56 Hz).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "nwt/bem/error.h"
#include "nwt/bem/tank/tank.h"
#include "nwt/bodies/hull_builder.h"
#include "nwt/coupling/coupled_simulation.h"
#include "nwt/coupling/hydro_force.h"
#include "nwt/coupling/tank_hydro.h"

using namespace nwt;
using Eigen::Vector2d;

namespace {
constexpr double kRho = 1000.0, kG = 9.81;
constexpr double kMass = 237.3;     // [kg/m] hull mass (seed), used per unit width
constexpr double kInertia = 20.0;   // [kg m^2/m] about the centre of mass (seed)
constexpr double kOutboard = 0.006; // [m] centre of mass outboard of the centre of buoyancy (seed)
constexpr double kBeamMass = 7 * 0.9;  // [kg/m] 7 links of 0.9 kg (seed)
constexpr double kBeamLength = 1.4;    // [m] 7 links of 0.2 m, ends at the hulls' centres of mass

// The LEFT hull (hull 1) in its body frame B (origin at the centre of the still
// waterline, x towards the other hull, y up), counter-clockwise: keel, bottom
// chine (maximum beam 0.6 m), knuckle, deck edge, then the other side; symmetric
// about x = 0. Submerged: six straight segments, i.e. two deadrise bottom panels
// (keel 0.492 m deep, 0.06 m deadrise), two panels narrowing upwards to the
// 0.45 m waterline beam, two vertical sides from 0.1 m below the waterline to the
// deck 0.2 m above it. Area below y = 0: 0.045 + 0.1743 + 0.018 = 0.2373 m^2 =
// m / rho exactly. Why this shape (a waterline narrower than the body below,
// which the seed's heave frequency needs): docs/catamaran.md.
std::vector<Vector2d> hullVertices() {
  return {{0.0, -0.492}, {0.3, -0.432}, {0.225, -0.1}, {0.225, 0.2}, {-0.225, 0.2}, {-0.225, -0.1}, {-0.3, -0.432}};
}
// Centre of mass of the left hull in B: 6 mm outboard (towards -x) of the centre
// of buoyancy (x = 0), 0.304 m below the waterline (KG tuned to the seed's roll
// frequency: GM = 0.091 m).
Vector2d leftCom() { return {-kOutboard, -0.304}; }

// The right hull: the mirror image x -> -x (vertex order reversed to stay CCW).
std::vector<Vector2d> mirrored(const std::vector<Vector2d>& v) {
  std::vector<Vector2d> r;
  for (auto it = v.rbegin(); it != v.rend(); ++it) r.emplace_back(-it->x(), it->y());
  return r;
}

bem::TankOptions stillTank(double L, double dx, double dt, double fBeach, double beach) {
  bem::TankOptions o;
  o.tank.length = L;
  o.tank.depth = 1.0;
  o.wavemaker.type = bem::WavemakerType::None;
  o.wavemaker.frequency = fBeach;
  o.beach = {true, beach, 1.0, beach};
  o.mesh.free_surface_spacing = dx;
  o.mesh.wall_spacing = 2 * dx;
  o.mesh.bottom_spacing = 4 * dx;
  o.time.dt = dt;
  o.time.integrator = bem::Integrator::ABM4;
  return o;
}

// Static equilibrium of a free hull (area and roll): pose (y, theta) of B at which
// the submerged area is m / rho and the centre of buoyancy is below G. Newton.
void equilibrium(const bem::HullSection& s, double area0, const Vector2d& com_B, double x, double& y,
                 double& theta) {
  auto res = [&](double yy, double th) {
    double a;
    Vector2d c;
    s.calcSubmerged({x, yy}, th, 0.0, a, c);
    const double gx = x + std::cos(th) * com_B.x() - std::sin(th) * com_B.y();
    return Vector2d(a - area0, c.x() - gx);
  };
  for (int it = 0; it < 30; ++it) {
    const Vector2d r = res(y, theta);
    if (r.norm() < 1e-13) break;
    const double h = 1e-7;
    Eigen::Matrix2d J;
    J.col(0) = (res(y + h, theta) - r) / h;
    J.col(1) = (res(y, theta + h) - r) / h;
    const Vector2d d = J.lu().solve(-r);
    y += d.x();
    theta += d.y();
  }
}

// Upward and downward zero crossings of x(t) (linear interpolation); the
// frequency from the mean spacing of the first `n` crossings (half periods).
double crossingFrequency(const std::vector<double>& t, const std::vector<double>& x, int n, int& found) {
  std::vector<double> tc;
  for (size_t i = 1; i < x.size(); ++i) {
    if ((x[i - 1] < 0) != (x[i] < 0)) tc.push_back(t[i - 1] + (t[i] - t[i - 1]) * x[i - 1] / (x[i - 1] - x[i]));
  }
  found = static_cast<int>(tc.size());
  if (found < 2) return NAN;
  const int k = std::min(found, n);
  return 1.0 / (2.0 * (tc[k - 1] - tc[0]) / (k - 1));
}

struct Model {
  std::unique_ptr<bem::Tank> tank;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  std::vector<SimTK::MobilizedBody> hulls;
  std::unique_ptr<coupling::TankHydro> hydro;
  std::unique_ptr<coupling::HydroForce> force;
  SimTK::State state;
  void finish(const bem::TankOptions& o, const std::vector<bem::HullSection>& sections,
              const std::vector<bem::BodyState>& initial) {
    SimTK::Force::Gravity(forces, matter, -SimTK::YAxis, o.fluid.gravity);
    tank = std::make_unique<bem::Tank>(o, sections);
    hydro = std::make_unique<coupling::TankHydro>(*tank, initial);
    force = std::make_unique<coupling::HydroForce>(system, *hydro, hulls);
    state = system.realizeTopology();
  }
};

SimTK::Vec2 vec(const Vector2d& v) { return {v.x(), v.y()}; }
}  // namespace

// (c), (d): the submerged area at rest upright is m / rho and the centre of mass is
// 6 mm outboard of the centre of buoyancy (left hull: towards -x; right: +x).
TEST(SeedHull, Hydrostatics) {
  const auto v = hullVertices();
  ASSERT_EQ(v.size(), 7u);
  int wet = 0;
  for (size_t i = 0; i < v.size(); ++i) {
    const Vector2d& a = v[i];
    const Vector2d& b = v[(i + 1) % v.size()];
    if (std::min(a.y(), b.y()) < 0) ++wet;
  }
  EXPECT_EQ(wet, 6);  // six submerged straight segments
  for (int side = 0; side < 2; ++side) {
    const auto verts = side == 0 ? v : mirrored(v);
    const Vector2d com = side == 0 ? leftCom() : Vector2d(-leftCom().x(), leftCom().y());
    const bem::HullSection s = bem::HullSection::polygon(verts, 9);
    double area;
    Vector2d cb;
    s.calcSubmerged({0, 0}, 0, 0, area, cb);
    EXPECT_NEAR(area, kMass / kRho, 1e-6);
    EXPECT_NEAR(com.x() - cb.x(), side == 0 ? -kOutboard : kOutboard, 1e-9);
    if (side == 0) {
      double b = 0;  // waterline beam
      for (size_t i = 0; i < v.size(); ++i) {
        const Vector2d& p = v[i];
        const Vector2d& q = v[(i + 1) % v.size()];
        if ((p.y() < 0) != (q.y() < 0)) b += std::abs(p.x() + (q.x() - p.x()) * p.y() / (p.y() - q.y()));
      }
      const double BM = b * b * b / 12.0 / area, GM = cb.y() + BM - com.y();
      RecordProperty("waterline_beam_m", std::to_string(b));
      RecordProperty("yB_m", std::to_string(cb.y()));
      RecordProperty("BM_m", std::to_string(BM));
      RecordProperty("GM_m", std::to_string(GM));
      EXPECT_GT(GM, 0.0);
    }
  }
}

// (a) Roll free decay of a single (left) hull in 1 m of water, beaches at both
// ends tuned to 0.47 Hz: released 2 deg from its static equilibrium (which heels
// it slightly: G is 6 mm off B), the roll frequency from the zero crossings of
// theta - theta_eq is 0.47 Hz within 5%.
TEST(SeedHull, SingleHullRollFrequency) {
  const double L = 16.0, x0 = 8.0, dt = 0.02;
  const bem::TankOptions o = stillTank(L, 0.08, dt, 0.47, 5.5);
  const bem::HullSection s = bem::HullSection::polygon(hullVertices(), 9);
  double y = 0, th = 0;
  equilibrium(s, kMass / kRho, leftCom(), x0, y, th);
  RecordProperty("equilibrium_heel_deg", std::to_string(th * 180 / M_PI));
  std::printf("single hull equilibrium: y = %.6f m, theta = %.6f rad\n", y, th);
  const double th0 = th + 2.0 * M_PI / 180;
  Model M;
  M.hulls.push_back(bodies::addFreeHull(M.matter, kMass, kInertia, vec(leftCom()), {x0, y}, th0));
  bem::BodyState b;
  b.p_WB = {x0, y};
  b.theta = th0;
  M.finish(o, {s}, {b});
  coupling::CoupledSimulation sim(M.system, M.state, dt, bem::Integrator::ABM4);
  std::vector<double> t, r;
  sim.runTo(9.0, [&](const SimTK::State& st) {
    t.push_back(st.getTime());
    r.push_back(M.hulls[0].getBodyRotation(st).convertRotationToBodyFixedXYZ()[2] - th);
  });
  int n = 0;
  const double f = crossingFrequency(t, r, 8, n);
  RecordProperty("roll_frequency_Hz", std::to_string(f));
  RecordProperty("roll_crossings", std::to_string(n));
  std::printf("roll f = %.4f Hz (%d crossings), heel_eq = %.3f deg\n", f, n, th * 180 / M_PI);
  ASSERT_GE(n, 4);
  EXPECT_NEAR(f / 0.47, 1.0, 0.05);
}

namespace {
// (b) Heave free decay of the rigid catamaran: hull 1 free (Planar), hull 2 (its
// mirror image) and the beam (7 x 0.9 kg, a uniform bar of 1.4 m centred between
// the hulls) welded to hull 1; released 1 cm above its equilibrium (which carries
// the beam too). Returns the frequency from the zero crossings of the heave.
// `spacing`: distance between the hulls' body-frame origins (centre lines).
double catamaranHeave(double spacing, int& crossings, double& yEq) {
  const double L = 16.0, xc = 8.0, dt = 0.02;
  const bem::TankOptions o = stillTank(L, 0.08, dt, 0.56, 5.0);
  const Vector2d c1 = leftCom(), c2(-c1.x(), c1.y());
  const bem::HullSection s1 = bem::HullSection::polygon(hullVertices(), 9);
  const bem::HullSection s2 = bem::HullSection::polygon(mirrored(hullVertices()), 9);
  // Equilibrium draft with the beam: each hull displaces (m + m_beam / 2) / rho.
  double y = 0;
  for (int it = 0; it < 30; ++it) {
    double a, a2;
    Vector2d c;
    s1.calcSubmerged({0, y}, 0, 0, a, c);
    s1.calcSubmerged({0, y + 1e-7}, 0, 0, a2, c);
    y -= (a - (kMass + kBeamMass / 2) / kRho) / ((a2 - a) / 1e-7);
  }
  yEq = y;
  const double lift = 0.01, x1 = xc - spacing / 2;
  Model M;
  auto h1 = bodies::addFreeHull(M.matter, kMass, kInertia, vec(c1), {x1, y + lift}, 0.0);
  SimTK::MobilizedBody::Weld h2(h1, SimTK::Transform(SimTK::Vec3(spacing, 0, 0)),
                                SimTK::Body::Rigid(bodies::planarMassProperties(kMass, kInertia, vec(c2))),
                                SimTK::Transform());
  const double Ib = kBeamMass * kBeamLength * kBeamLength / 12;
  SimTK::MobilizedBody::Weld beam(h1, SimTK::Transform(SimTK::Vec3(spacing / 2, c1.y(), 0)),
                                  SimTK::Body::Rigid(bodies::planarMassProperties(kBeamMass, Ib, {0, 0})),
                                  SimTK::Transform());
  M.hulls = {h1, h2};
  bem::BodyState b1, b2;
  b1.p_WB = {x1, y + lift};
  b2.p_WB = {x1 + spacing, y + lift};
  M.finish(o, {s1, s2}, {b1, b2});
  coupling::CoupledSimulation sim(M.system, M.state, dt, bem::Integrator::ABM4);
  std::vector<double> t, z;
  sim.runTo(7.0, [&](const SimTK::State& st) {
    t.push_back(st.getTime());
    z.push_back(M.hulls[0].getBodyOriginLocation(st)[1] - y);
  });
  return crossingFrequency(t, z, 8, crossings);
}
}  // namespace

// (b) The rigid catamaran's heave frequency is 0.56 Hz within 5%, with the beam
// ends at the hulls' centres of mass (1.4 m apart, centre lines 1.388 m apart)
// and with the beam ends at the hulls' inner sides (centre lines 1.85 m apart:
// the attachment at which the 6 mm offset balances the beam's weight,
// docs/catamaran.md).
TEST(SeedHull, RigidCatamaranHeaveFrequency) {
  const double spacings[] = {kBeamLength - 2 * kOutboard, kBeamLength + 0.45};
  const char* names[] = {"com_1p388", "inner_side_1p85"};
  for (int k = 0; k < 2; ++k) {
    int n = 0;
    double y = 0;
    const double f = catamaranHeave(spacings[k], n, y);
    RecordProperty(std::string("heave_frequency_Hz_") + names[k], std::to_string(f));
    RecordProperty(std::string("heave_crossings_") + names[k], std::to_string(n));
    RecordProperty("equilibrium_y_m", std::to_string(y));
    std::printf("spacing %.3f m: heave f = %.4f Hz (%d crossings), y_eq = %.4f m\n", spacings[k], f, n, y);
    ASSERT_GE(n, 4);
    EXPECT_NEAR(f / 0.56, 1.0, 0.05) << "spacing " << spacings[k];
  }
}

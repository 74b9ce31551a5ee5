// What a RunRecorder reads from a coupled run (a CoupledSimulation of a tank with
// bodies and beams through Simbody): the bodies.csv and joints.csv rows, the body
// energy and the beam links of the snapshots. Shared by `nwt run` and the API
// examples so that both write the same rows.
// Header-only: include it only where nwt_coupling is linked (it uses Simbody, the
// rest of nwt_output does not); files including it need -UNDEBUG like every
// Simbody user (linking nwt_coupling adds it).
#pragma once

#include <Simbody.h>

#include <cmath>
#include <utility>
#include <vector>

#include "nwt/bodies/beam_builder.h"
#include "nwt/bodies/rig.h"
#include "nwt/coupling/coupled_simulation.h"
#include "nwt/coupling/hydro_force.h"
#include "nwt/coupling/tank_hydro.h"
#include "nwt/output/run_recorder.h"

namespace nwt::app {

class CoupledRecording : public RecordedSystem {
 public:
  /// `hulls` in the order of the tank's bodies (and of HydroForce's), `beams` with
  /// the length [m] of their links. Takes the energy of `sim`'s current state as
  /// the bodies' zero: construct it at the start of the run. Everything referred to
  /// must outlive this object.
  CoupledRecording(const SimTK::MultibodySystem& system, coupling::CoupledSimulation& sim,
                   coupling::TankHydro& hydro, const coupling::HydroForce& force,
                   std::vector<SimTK::MobilizedBody> hulls, std::vector<bodies::Beam> beams,
                   std::vector<double> linkLengths)
      : system_(system), sim_(sim), hydro_(hydro), force_(force), hulls_(std::move(hulls)),
        beams_(std::move(beams)), linkLength_(std::move(linkLengths)) {
    E0_ = system_.calcEnergy(sim_.getState());  // the simulation's constructor realised it
  }

  double time() const override { return sim_.getTime(); }
  const bem::TankEvaluation& evaluation() override {
    sim_.realizeCurrent();
    return hydro_.getLastEvaluation();
  }
  bem::FreeSurfaceState surface() const override { return hydro_.calcSurface(force_.getFluidState(sim_.getState())); }
  /// Simbody's kinetic + potential energy (gravity, springs) minus that at the start [J/m].
  double bodyEnergy() override {
    sim_.realizeCurrent();
    return system_.calcEnergy(sim_.getState()) - E0_;
  }
  /// Per hull x, y [m], roll [rad] of its frame origin and the applied loads F0 - Ma a
  /// [N/m, N/m, N m/m]; then per link of every beam its x, y, roll and zero loads.
  std::vector<double> bodyRow() override {
    sim_.realizeCurrent();
    const SimTK::State& s = sim_.getState();
    const Eigen::VectorXd& F = force_.getAppliedLoads(s);
    std::vector<double> row;
    for (size_t k = 0; k < hulls_.size(); ++k) {
      const SimTK::Vec3 p = hulls_[k].getBodyOriginLocation(s);
      row.insert(row.end(), {p[0], p[1], roll(hulls_[k]), F(3 * k), F(3 * k + 1), F(3 * k + 2)});
    }
    for (const auto& beam : beams_)
      for (const auto& L : beam.links) {
        const SimTK::Vec3 p = L.getBodyOriginLocation(s);
        row.insert(row.end(), {p[0], p[1], roll(L), 0.0, 0.0, 0.0});
      }
    return row;
  }
  /// The hulls on a model-test rig (bodies/rig.h), recorded after the beams' joints:
  /// one joints.csv group each (`<body>.rig`).
  void setRigs(std::vector<bodies::Rig> rigs) { rigs_ = std::move(rigs); }
  /// Per joint of every beam (root weld, pins, end weld): angle [rad], moment [N m]
  /// (Eq. 16 on pins, the weld's reaction moment on welds), and Simbody's reaction
  /// rx, ry [N], rmz [N m] on the outboard body at the joint, in the tank frame. Then per
  /// rig: the hull's roll from the rig's rest roll [rad], -rmz (the hull's moment on the
  /// rig), and the rig's force on the hull at its axis point A (bodies::calcRigReaction).
  std::vector<double> jointRow() override {
    sim_.realizeCurrent();
    const SimTK::State& s = sim_.getState();
    std::vector<double> row;
    for (const auto& beam : beams_) {
      const std::vector<SimTK::Vec3> R = bodies::calcBeamReactions(s, beam);
      for (size_t j = 0; j < R.size(); ++j) {
        const int i = static_cast<int>(j);
        const bool pin = i >= 1 && i < beam.size();
        row.insert(row.end(), {pin ? bodies::calcJointAngle(s, beam, i) : 0.0,
                               pin ? bodies::calcJointMoment(s, beam, i) : -R[j][2], R[j][0], R[j][1], R[j][2]});
      }
    }
    for (const auto& rig : rigs_) {
      const SimTK::Vec3 R = bodies::calcRigReaction(s, rig);
      row.insert(row.end(), {roll(rig.hull) - rig.theta0, -R[2], R[0], R[1], R[2]});
    }
    return row;
  }
  bem::EventList takeEvents() override { return sim_.takeEvents(); }
  /// Per beam, each link from its inboard end (its frame origin) to its outboard end (l, 0),
  /// with Simbody's velocities of the two stations.
  std::vector<std::vector<bem::RigidPiece>> beamAxes() override {
    sim_.realizeCurrent();
    const SimTK::State& s = sim_.getState();
    auto v2 = [](const SimTK::Vec3& v) { return Eigen::Vector2d(v[0], v[1]); };
    std::vector<std::vector<bem::RigidPiece>> axes(beams_.size());
    for (size_t b = 0; b < beams_.size(); ++b)
      for (const auto& L : beams_[b].links) {
        const SimTK::Vec3 o(0, 0, 0), e(linkLength_.at(b), 0, 0);
        axes[b].push_back({v2(L.findStationLocationInGround(s, o)), v2(L.findStationLocationInGround(s, e)),
                           v2(L.findStationVelocityInGround(s, o)), v2(L.findStationVelocityInGround(s, e))});
      }
    return axes;
  }
  /// Each beam link from its inboard end (its frame origin) to its outboard end (l, 0).
  std::vector<SnapshotPolyline> structureLines() override {
    const SimTK::State& s = sim_.getState();
    std::vector<SnapshotPolyline> lines;
    int index = 0;
    for (size_t b = 0; b < beams_.size(); ++b)
      for (const auto& L : beams_[b].links) {
        const SimTK::Vec3 p0 = L.getBodyOriginLocation(s);
        const SimTK::Vec3 p1 = L.findStationLocationInGround(s, SimTK::Vec3(linkLength_.at(b), 0, 0));
        lines.push_back({{{p0[0], p0[1]}, {p1[0], p1[1]}}, kBeamLink, index++});
      }
    return lines;
  }

 private:
  double roll(const SimTK::MobilizedBody& b) const {
    const SimTK::Mat33 R = b.getBodyRotation(sim_.getState());
    return std::atan2(R(1, 0), R(0, 0));
  }
  const SimTK::MultibodySystem& system_;
  coupling::CoupledSimulation& sim_;
  coupling::TankHydro& hydro_;
  const coupling::HydroForce& force_;
  std::vector<SimTK::MobilizedBody> hulls_;
  std::vector<bodies::Beam> beams_;
  std::vector<bodies::Rig> rigs_;
  std::vector<double> linkLength_;
  double E0_ = 0.0;
};

}  // namespace nwt::app

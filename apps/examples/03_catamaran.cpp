// Example 3: the seed's elastic catamaran built in C++ with the public API, no
// scenario file. Two hulls (237.3 kg, 20 kg m^2, the reconstructed section of
// docs/catamaran.md) joined by a beam of 7 links (0.9 kg, 0.2 m) with springs of
// 67.71 N m/rad and dashpots of 0.1 N m s, in a 9 m x 1 m flap tank.
// It prints the roll angles, the bending moments and Simbody's joint reactions as it
// runs, and writes the outputs of `nwt run data/catamaran.yaml` through the same
// RunRecorder (gauges.csv, tank.csv, bodies.csv, joints.csv, snapshots/ + tank.pvd,
// airgap.csv by the AirGapRecorder,
// summary.json, plots/; a test compares the two).
// Installed as the apps `catamaran` (example 3) and `trimaran` (example 4); both draw
// plots/ as nwt run does (nwt_plot.py).
//   usage: catamaran [--end T_s] [--out DIR] [--plots background|wait|none]
#include <Simbody.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "nwt/bem/analytic/linear_waves.h"
#include "nwt/bem/tank.h"
#include "nwt/bodies/beam_builder.h"
#include "nwt/bodies/hull_builder.h"
#include "nwt/coupling/coupled_simulation.h"
#include "nwt/coupling/hull_set.h"
#include "nwt/coupling/hydro_force.h"
#include "nwt/coupling/statics.h"
#include "nwt/coupling/tank_hydro.h"
#include "nwt/output/air_gap_recorder.h"
#include "nwt/output/app_options.h"
#include "nwt/output/coupled_recording.h"
#include "nwt/output/run_recorder.h"

int main(int argc, char** argv) {
  using namespace nwt;
  const app::AppOptions args =
      app::parseAppOptions(argc, argv, "catamaran: the outputs of nwt run", {20.0, "runs/catamaran_app"});
  if (args.exit_code >= 0) return args.exit_code;

  // --- the tank: as data/catamaran.yaml -------------------------------------------
  bem::TankOptions o;
  o.tank.length = 9.0;
  o.tank.depth = 1.0;
  o.wavemaker.frequency = 1.0;                                              // [Hz]
  const double k = bem::analytic::waveNumber(2 * M_PI * o.wavemaker.frequency, 1.0, o.fluid.gravity);
  o.wavemaker.amplitude = 0.05 / (2.0 * bem::analytic::bieselFlap(k, 1.0, 0.0));  // H = 50 mm
  o.wavemaker.ramp = 2.0;
  o.wavemaker.stop = 10.0;
  o.mesh.free_surface_spacing = 0.065;
  o.mesh.body_spacing = 0.02;    // [m] at the hulls' waterlines, growing to 0.065 m over
  o.mesh.body_transition = 0.5;  // [m] (docs/validation.md, check 2)
  o.mesh.wall_spacing = 0.1;
  o.mesh.bottom_spacing = 0.3;
  o.time.dt = 0.01;
  o.time.integrator = bem::Integrator::ABM4;
  o.gauges = {{2.0}, {3.0}};                                                // [m] from the flap
  const int structureSubsteps = 3;  // RK4 sub-steps of the beam (its 40 Hz mode) per ABM4 step
  auto section = bem::HullSection::polygon(
      {{0.0, -0.492}, {0.3, -0.432}, {0.225, -0.1}, {0.225, 0.2}, {-0.225, 0.2}, {-0.225, -0.1}, {-0.3, -0.432}}, 9);
  section.node_grading = 1.5;  // nodes graded toward the hull vertices (docs/validation.md, check 2)

  // --- the structure: hull 1 free, the beam hangs off its inner side, hull 2 on the beam
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::MobilizedBody::Planar hull1 = bodies::addFreeHull(matter, 237.3, 20.0, {-0.006, -0.304}, {3.575, 0.0});
  bodies::BeamOptions beamOptions;                                          // 7 x 0.9 kg x 0.2 m, c, d of the seed
  const SimTK::MassProperties hull2Mass = bodies::planarMassProperties(237.3, 20.0, {0.006, -0.304});
  // hull 2's frame relative to the end of the last link (at its inner side, deck level)
  const SimTK::Transform X_EB(SimTK::Vec3(0.225, -0.2, 0.0));
  const bodies::Beam beam = bodies::addBeam(matter, forces, hull1, {0.225, 0.2}, 0.0, beamOptions, &hull2Mass, &X_EB,
                                            {&section, &section});  // ends checked on the hull sections
  const SimTK::MobilizedBody hull2 = beam.endBody;

  // --- gravity, the static equilibrium in still water (docs/statics.md), then the tank
  // as a force element (last), its free surface cut by the hulls at equilibrium -----
  // Each hull named once, with its section and its body: the poses come from the model.
  SimTK::Force::Gravity(forces, matter, -SimTK::YAxis, o.fluid.gravity);
  coupling::HullSet hulls;
  hulls.add("hull1", hull1, section).add("hull2", hull2, section);
  const bem::Tank tank(o, hulls.getSections());
  SimTK::State eq = system.realizeTopology();
  const coupling::StaticsResult statics =
      coupling::solveStatics(system, eq, hulls.calcStaticsHulls(eq), {o.fluid.density, o.fluid.gravity});
  std::printf("statics: %d iterations, residual %.1e, heels %+.4f %+.4f rad\n", statics.iterations, statics.residual,
              statics.bodies[0].heel, statics.bodies[1].heel);
  coupling::TankHydro hydro(tank, hulls.calcPoses(eq));
  coupling::HydroForce force(system, hydro, hulls.getBodies());
  SimTK::State s0 = system.realizeTopology();
  s0.updQ() = eq.getQ();

  // --- outputs: those of nwt run, by the same recorder ---------------------------------
  coupling::CoupledSimulation sim(system, s0, o.time.dt, o.time.integrator, force, structureSubsteps);
  app::CoupledRecording view(system, sim, hydro, force, hulls.getBodies(), {beam}, {beamOptions.link_length});
  app::RecorderOptions ro;
  ro.scenario_name = "catamaran_app";
  ro.snapshot_every = 0.1;                                                  // [s]
  ro.bodies = hulls.getNames();
  for (const auto& n : app::beamLinkNames("beam", beam.size())) ro.bodies.push_back(n);
  ro.joints = app::beamJointNames("beam", beam.size());
  ro.gauges = {"g2", "g3"};  // the gauges.csv columns of o.gauges
  app::RunRecorder recorder(tank, args.out, ro);
  // airgap.csv: the least clearance under the beams' links (wet decks at offset 0), the contacts as events.
  app::AirGapRecorder airGap(tank, args.out, {{"beam", 0, 1, 0.0, false, "beam"}}, ro.output_every);

  auto roll = [](const SimTK::MobilizedBody& b, const SimTK::State& s) {
    const SimTK::Mat33 R = b.getBodyRotation(s);
    return std::atan2(R(1, 0), R(0, 0));
  };
  sim.runTo(args.end, [&](const SimTK::State& s) {
    airGap.record(sim.getNumSteps(), view, recorder);
    recorder.record(sim.getNumSteps(), view);
    if (sim.getNumSteps() % 50 == 0) {
      const std::vector<SimTK::Vec3> R = bodies::calcBeamReactions(s, beam);  // Simbody's reactions
      std::printf("t = %5.2f s  roll1 = %+.4f  roll7 = %+.4f rad  M_j3 = %+7.3f N m  R_root = (%+8.2f, %+8.2f) N\n",
                  s.getTime(), roll(hull1, s), roll(hull2, s), bodies::calcJointMoment(s, beam, 3), R[0][0], R[0][1]);
    }
  });
  airGap.finish(recorder);
  const nlohmann::json summary =
      recorder.finish("completed", 0, sim.getNumSteps(), sim.getNumEvaluations(), sim.getTime());
  std::printf("volume error %.1e, energy balance error %.1e; results in %s/\n",
              summary["volume_error_rel"].get<double>(), summary["energy_balance_error_rel"].get<double>(),
              args.out.c_str());
  app::drawAppPlots(args);  // plots/ by nwt_plot.py, as nwt run (output.plots)
  return 0;
}

// An outside program, written from docs/api.md alone ("A scenario's Simbody model"):
// the trimaran of a scenario file (nwt::scenario), one more hull on one more beam added
// in C++ (a quadrimaran), a short run, and the outputs of `nwt run` (nwt::output).
//   usage: quadrimaran SCENARIO.yaml OUT_DIR [KEY=VALUE ...]   (exit 2 on bad input)
#include <Simbody.h>

#include <cstdio>
#include <string>
#include <vector>

#include "nwt/bodies/beam_builder.h"
#include "nwt/bodies/hull_builder.h"
#include "nwt/core/error.h"
#include "nwt/coupling/coupled_simulation.h"
#include "nwt/coupling/hydro_force.h"
#include "nwt/coupling/statics.h"
#include "nwt/coupling/tank_hydro.h"
#include "nwt/output/coupled_recording.h"
#include "nwt/output/run_recorder.h"
#include "nwt/scenario/scenario.h"
#include "nwt/scenario/structure.h"

int main(int argc, char** argv) try {
  using namespace nwt;
  if (argc < 3) {
    std::fprintf(stderr, "usage: quadrimaran SCENARIO.yaml OUT_DIR [KEY=VALUE ...]\n");
    return 2;
  }
  const app::Scenario sc = app::loadScenario(argv[1], std::vector<std::string>(argv + 3, argv + argc));
  const bem::TankOptions& o = sc.tank;

  // The scenario's bodies and beams in my Simbody system, and its hulls, named.
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  const app::Structure structure = app::buildStructure(sc, matter, forces);
  coupling::HullSet hulls = app::hullSet(sc, structure);

  // One more hull: the last hull's copy, on a beam off its outer deck corner.
  const app::BodyOptions& last = sc.bodies.back();
  bem::HullSection section = last.section;
  section.name = "hull4";
  bodies::BeamOptions beamOptions;  // the seed's beam: 7 links of 0.9 kg, 0.2 m
  beamOptions.name = "beam34";
  const SimTK::MassProperties mass =
      bodies::planarMassProperties(last.mass, last.inertia, {last.com_B.x(), last.com_B.y()});
  const SimTK::Transform X_endB(SimTK::Vec3(0.225, -0.2, 0.0));  // the end at its inner deck corner
  const bodies::Beam beam34 = bodies::addBeam(matter, forces, structure.hulls.back(), {0.225, 0.2}, 0.0, beamOptions,
                                              &mass, &X_endB, {&last.section, &section});
  hulls.add("hull4", beam34.endBody, section);

  // Gravity, the equilibrium in still water, then the tank as the last force element.
  SimTK::Force::Gravity(forces, matter, -SimTK::YAxis, o.fluid.gravity);
  const bem::Tank tank(o, hulls.getSections());
  SimTK::State eq = system.realizeTopology();
  const coupling::StaticsResult statics =
      coupling::solveStatics(system, eq, hulls.calcStaticsHulls(eq), {o.fluid.density, o.fluid.gravity});
  coupling::TankHydro hydro(tank, hulls.calcPoses(eq));
  coupling::HydroForce force(system, hydro, hulls.getBodies());
  SimTK::State s0 = system.realizeTopology();
  s0.updQ() = eq.getQ();

  // The outputs of nwt run: every beam's links in bodies.csv, its joints in joints.csv.
  coupling::CoupledSimulation sim(system, s0, o.time.dt, o.time.integrator, force, sc.run.structure_substeps);
  std::vector<bodies::Beam> beams = structure.beams;
  std::vector<double> linkLengths;
  for (const app::BeamSpec& b : sc.beams) linkLengths.push_back(b.link_length);
  beams.push_back(beam34);
  linkLengths.push_back(beamOptions.link_length);
  app::RecorderOptions ro;
  ro.scenario_name = "quadrimaran";
  ro.scenario_file = sc.path;
  ro.snapshot_every = sc.output.snapshot_every;
  ro.gauges = sc.run.gauge_names;
  ro.bodies = hulls.getNames();
  std::vector<std::string> beamNames;
  for (const app::BeamSpec& b : sc.beams) beamNames.push_back(b.name);
  beamNames.push_back(beamOptions.name);
  for (size_t i = 0; i < beams.size(); ++i) {
    for (const auto& n : app::beamLinkNames(beamNames[i], beams[i].size())) ro.bodies.push_back(n);
    for (const auto& n : app::beamJointNames(beamNames[i], beams[i].size())) ro.joints.push_back(n);
  }
  app::CoupledRecording view(system, sim, hydro, force, hulls.getBodies(), beams, linkLengths);
  app::RunRecorder recorder(tank, argv[2], ro);
  sim.runTo(sc.run.end, [&](const SimTK::State&) { recorder.record(sim.getNumSteps(), view); });
  recorder.finish("completed", 0, sim.getNumSteps(), sim.getNumEvaluations(), sim.getTime());
  std::printf("quadrimaran: %d hulls, statics in %d iterations, %ld steps to t = %.2f s\n", hulls.size(),
              statics.iterations, sim.getNumSteps(), sim.getTime());
  return 0;
} catch (const nwt::InputError& e) {
  std::fprintf(stderr, "%s\n", e.what());
  return 2;
}

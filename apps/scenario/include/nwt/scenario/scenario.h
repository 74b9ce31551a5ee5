// Scenario files: a YAML description of a wave-tank run (docs/scenario.md),
// loaded into validated bem::TankOptions, the run's bem::RunSettings and the output
// options of the app.
// Installed as the CMake target nwt::scenario (docs/api.md): given a file,
//   const auto sc = nwt::app::loadScenario("tank.yaml");
//   const nwt::bem::Tank tank(sc.tank, sc.hullSections());
// Every user error throws nwt::InputError whose key() is the dotted scenario path
// and whose what() reads  "file:line:col: key = value unit: what was expected".
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "nwt/bem/body.h"
#include "nwt/bem/roll_damping.h"
#include "nwt/bem/run_settings.h"
#include "nwt/bem/tank_options.h"
#include "nwt/bem/time_step.h"

namespace nwt::app {

struct OutputOptions {
  double snapshot_every = 0.5;  ///< [s] interval of free-surface snapshots; 0 = off
  double output_every = 0.0;    ///< [s] row interval of the CSV files; 0 = every step
  bool plots = true;            ///< run the plot script after the run
  bool animation = false;       ///< make RUN/plots/tank.mp4 after the run (nwt animate), in the background
};

/// Motion of a body: free (Simbody integrates it), fixed, or a prescribed sine
/// A sin(2 pi f t) S(t / ramp) of one coordinate of its frame origin (S the
/// quintic smoothstep), for radiation tests.
struct BodyMotionOptions {
  enum class Type { Free, Fixed, Heave, Sway, Roll };
  Type type = Type::Free;
  double amplitude = 0.0;  ///< [m] (heave, sway) or [rad] (roll)
  double frequency = 1.0;  ///< [Hz]
  double ramp = 2.0;       ///< [s]
  /// A free body on a model-test rig (keys motion.dofs, motion.axis, motion.rig_mass;
  /// bodies/rig.h): the free motions, the axis point A in the body frame [m] (empty: the
  /// centre of mass) and the mass [kg/m] moving with the body in sway only.
  struct Rig {
    bool sway = true, heave = true, roll = true;
    std::optional<Eigen::Vector2d> axis_B;
    double sway_mass = 0.0;
  } rig;
  /// A free body held in some motion, or carrying a sway rig mass: built on a rig
  /// (bodies::addRigHull) and reported in joints.csv as `<body>.rig`.
  bool onRig() const {
    return type == Type::Free && !(rig.sway && rig.heave && rig.roll && rig.sway_mass == 0.0);
  }
};

/// A rigid body of the scenario (key `bodies`). The tank is 2D: mass and inertia
/// are per unit width of the tank [kg/m], [kg m^2/m].
struct BodyOptions {
  std::string name;
  bem::HullSection section;          ///< in the body frame B
  double mass = 0.0;                 ///< [kg/m]
  double inertia = 0.0;              ///< [kg m^2/m] about the centre of mass
  Eigen::Vector2d com_B{0, 0};       ///< centre of mass in B [m]
  Eigen::Vector2d position{0, 0};    ///< origin of B in the tank at rest [m]
  double roll = 0.0;                 ///< [rad]
  Eigen::Vector3d release{0, 0, 0};  ///< initial offsets dx [m], dy [m], droll [rad]
  BodyMotionOptions motion;
  /// Key `mooring`: a soft horizontal spring and dashpot to the tank (bodies/mooring.h),
  /// anchored where its point is in the rest pose (position, roll). Off when both are 0.
  struct Mooring {
    double stiffness = 0.0;          ///< k [N/m] (per metre of width)
    double damping = 0.0;            ///< c [N s/m]
    Eigen::Vector2d point_B{0, 0};   ///< [m] in the body frame B
    bool enabled() const { return stiffness > 0.0 || damping > 0.0; }
  } mooring;
  /// Key `damping`: linear and quadratic viscous damping on the velocity of the centre of mass
  /// and on the roll rate (bodies/viscous_damping.h), per metre of width; with `roll: ikeda`
  /// the roll terms computed from the section (bem/roll_damping.h) are added to the given ones.
  struct Damping {
    Eigen::Vector3d linear{0, 0, 0};     ///< given [b_sway N s/m^2, b_heave N s/m^2, b_roll N m s/rad]
    Eigen::Vector3d quadratic{0, 0, 0};  ///< given [N s^2/m^3, N s^2/m^3, N m s^2/rad^2]
    /// `roll: ikeda`: Ikeda's eddy making and Kato's friction of the section about the centre of
    /// mass (computed by the loader, with the options it was computed with); empty: `none`.
    std::optional<bem::IkedaRollDamping> ikeda;
    bem::IkedaRollDampingOptions ikeda_options;  ///< its inputs (frequency in rad/s)
    bool enabled() const { return ikeda || linear != Eigen::Vector3d::Zero() || quadratic != Eigen::Vector3d::Zero(); }
    /// The coefficients applied: the given ones plus Ikeda's roll terms.
    Eigen::Vector3d totalLinear() const { return linear + Eigen::Vector3d(0, 0, ikeda ? ikeda->B1() : 0.0); }
    Eigen::Vector3d totalQuadratic() const { return quadratic + Eigen::Vector3d(0, 0, ikeda ? ikeda->B2() : 0.0); }
  } damping;
  /// The pose at t = 0 without statics: the rest pose plus the release offsets (velocities zero).
  /// On a rig (motion.onRig()) droll turns the body about the rig's axis point A, as the
  /// rig's Pin does (bodies::addRigOffsets), so A is at its rest place plus (dx, dy).
  bem::BodyState initialState() const {
    bem::BodyState s = restState(release);
    if (motion.onRig() && release(2) != 0.0) {
      const Eigen::Vector2d a = motion.rig.axis_B.value_or(com_B);
      s.p_WB += Eigen::Rotation2Dd(roll) * a - Eigen::Rotation2Dd(s.theta) * a;
    }
    return s;
  }
  /// The given rest pose (position, roll) plus `offset` [dx m, dy m, droll rad].
  bem::BodyState restState(const Eigen::Vector3d& offset = Eigen::Vector3d::Zero()) const {
    bem::BodyState s;
    s.p_WB = position + offset.head<2>();
    s.theta = roll + offset(2);
    return s;
  }
};

/// An elastic beam between two bodies (key `beams`): a chain of `links` uniform
/// rigid links on pin joints with rotational springs and dashpots (the seed's
/// model), straight at the start from `from_point` on body `from` to `to_point` on
/// body `to`. Body `to` is welded to the last link (it is carried by the beam).
struct BeamSpec {
  std::string name;
  int from = -1, to = -1;                ///< body indices
  Eigen::Vector2d from_point{0, 0};      ///< [m] in the frame of body `from`
  Eigen::Vector2d to_point{0, 0};        ///< [m] in the frame of body `to`
  int links = 7;
  double link_mass = 0.9;                ///< [kg/m] per link, per unit width like the hulls
  double link_length = 0.0;              ///< [m] = distance / links
  double stiffness = 67.71;              ///< c [N m/rad]
  double damping = 0.1;                  ///< d [N m s]
  bool rigid = false;                    ///< weld every joint
  /// Key `wet_deck`: the underside of the cross-structure, `offset` [m] below each link's
  /// axis (0: the links themselves), whose air gap goes to airgap.csv; a contact (clearance
  /// <= 0) is an event, and with `stop_on_contact` (on_contact: stop) it ends the run (exit 3).
  struct WetDeck {
    double offset = 0.0;           ///< [m] >= 0
    bool stop_on_contact = false;  ///< on_contact: stop (default report)
  } wet_deck;
};

struct Scenario {
  std::string name;  ///< key `name`; default: the file stem. Names the output folder.
  std::string path;  ///< the file it was read from (or the origin of a string)
  bem::TankOptions tank;  ///< validated; wavemaker.amplitude already derived from wave_height
  /// time.end, time.structure_substeps and the gauges' names (gauges.#.name),
  /// validated against `tank` (bem::checkRunSettings).
  bem::RunSettings run;
  OutputOptions output;
  std::vector<BodyOptions> bodies;
  std::vector<BeamSpec> beams;
  /// Key initial.statics: start from the static equilibrium in still water, the release
  /// offsets added to it (docs/statics.md). Default: true when a body is free.
  bool statics = false;
  /// The full tree with defaults filled in (numbers as shortest round-trip text,
  /// `wavemaker.amplitude: 0` when derived from `wave_height`, `bodies` as given).
  YAML::Node resolved;
  /// Key `time.dt: auto`: the step chosen (bem::calcAutoTimeStep, already in
  /// tank.time.dt) and the limits that chose it; empty when time.dt is a number.
  /// Its phase_error is key time.dt_phase_error (default AutoTimeStepInputs's).
  std::optional<bem::AutoTimeStep> auto_dt;
  /// Non-fatal advice (e.g. too few free-surface nodes per wavelength), one line each.
  std::vector<std::string> warnings;

  /// The hull section of every body, in the order of `bodies`: the second argument
  /// of bem::Tank(tank, hullSections()). Empty for a tank without bodies.
  std::vector<bem::HullSection> hullSections() const {
    std::vector<bem::HullSection> sections;
    for (const auto& b : bodies) sections.push_back(b.section);
    return sections;
  }
  /// The pose body k's Simbody model is built in: its rest pose with statics (the
  /// release offsets are added to the equilibrium), else its initialState.
  bem::BodyState structurePose(int k) const {
    return statics ? bodies[k].restState() : bodies[k].initialState();
  }
  /// The pose of every body at t = 0 (BodyOptions::initialState), in the order of
  /// `bodies`: the argument of bem::Tank::initialState.
  std::vector<bem::BodyState> initialStates() const {
    std::vector<bem::BodyState> states;
    for (const auto& b : bodies) states.push_back(b.initialState());
    return states;
  }
};

/// One line on the step `time.dt: auto` chose and the limits that chose it, e.g.
/// "time.dt: auto = 0.0203 s: the lesser of stability 0.02038 s (...) and accuracy ...";
/// empty when time.dt is a number.
std::string describeAutoTimeStep(const Scenario& s);

/// Reads and validates the scenario file at `path`. `sets` are `KEY=VALUE`
/// overrides (dotted path, list indices as integers, value parsed as YAML) applied
/// before validation. Throws nwt::InputError: missing/unreadable file, YAML syntax
/// error, unknown key, wrong type, missing required key, value out of range.
Scenario loadScenario(const std::string& path, const std::vector<std::string>& sets = {});

/// As loadScenario, from YAML text; `origin` is used as the file name in messages
/// and for the default `name` (its stem).
Scenario loadScenarioFromString(const std::string& yaml_text, const std::string& origin,
                                const std::vector<std::string>& sets = {});

/// YAML text of `scenario.resolved`, with units (and choices) as comments. Loading
/// it again gives the same options.
std::string resolvedYaml(const Scenario& scenario);

}  // namespace nwt::app

// The outputs of a run, shared by `nwt run` and the API examples: gauges.csv,
// tank.csv, paddle.csv (the wavemaker's X(t) every step, replayable through
// `wavemaker.signal: file`), bodies.csv, joints.csv, snapshots/*.vtp + tank.pvd and summary.json
// (docs/scenario.md "Outputs"), with the bookkeeping behind summary.json (volume
// error, energy balance, wavemaker work, gauge records for the wave-height fit),
// which a checkpoint saves and a restart restores (docs/restart.md).
#pragma once

#include <array>
#include <filesystem>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "nwt/bem/tank/air_gap.h"
#include "nwt/bem/tank/events.h"
#include "nwt/bem/tank/tank.h"
#include "nwt/output/checkpoint_file.h"
#include "nwt/output/csv_writer.h"
#include "nwt/output/output_schedule.h"
#include "nwt/output/runup_recorder.h"
#include "nwt/output/vtk_writer.h"

namespace nwt::app {

/// An extra polyline of a snapshot (a hull outline, a beam link), tank frame [m].
struct SnapshotPolyline {
  std::vector<std::array<double, 2>> points;
  int kind = 0;   ///< the snapshot's piece_kind value (kHullOutline, kBeamLink)
  int body = -1;  ///< the snapshot's `body` value (body or link index)
};

/// piece_kind values of the snapshots: 0..4 the boundary pieces (bem::PieceKind:
/// free surface, bottom, wall, wavemaker, wetted hull), then these.
constexpr int kHullOutline = 5;  ///< a whole hull section at its pose (body = body index)
constexpr int kBeamLink = 6;     ///< a beam link from its inboard to its outboard end (body = link index, over all beams)

/// What the recorder reads from a running simulation at its current step.
class RecordedSystem {
 public:
  virtual ~RecordedSystem() = default;
  virtual double time() const = 0;  ///< [s]
  /// The tank evaluation at the current state, with the pressure.
  virtual const bem::TankEvaluation& evaluation() = 0;
  virtual bem::FreeSurfaceState surface() const = 0;
  /// Kinetic + potential energy of the bodies relative to the start [J/m]; 0 without bodies.
  virtual double bodyEnergy() { return 0.0; }
  /// A bodies.csv row without t: per body, then per beam link: x, y [m], roll [rad]
  /// of the frame origin, fx, fy [N/m], mz [N m/m] (zero loads on links).
  virtual std::vector<double> bodyRow() { return {}; }
  /// A joints.csv row without t: per joint angle [rad], moment [N m], rx, ry [N], rmz [N m].
  virtual std::vector<double> jointRow() { return {}; }
  /// Extra snapshot polylines besides the boundary and the hull outlines (beam links).
  virtual std::vector<SnapshotPolyline> structureLines() { return {}; }
  /// The events since the last call (bem::Driver::takeEvents), which it forgets.
  virtual bem::EventList takeEvents() { return {}; }
  /// Per beam, its links from the inboard to the outboard end as rigid pieces: ends [m]
  /// and their velocities [m/s] in the tank frame (the air gap, air_gap_recorder.h).
  virtual std::vector<std::vector<bem::RigidPiece>> beamAxes() { return {}; }
};

struct RecorderOptions {
  std::string scenario_name;   ///< summary.json "scenario"
  std::string scenario_file;   ///< summary.json "scenario_file"
  double output_every = 0.0;   ///< [s] CSV row interval; 0 = every step
  double snapshot_every = 0.0; ///< [s] snapshot interval; 0 = none
  /// bodies.csv column groups: the bodies, then the beam links (beamLinkNames); empty: no bodies.csv.
  std::vector<std::string> bodies;
  /// joints.csv column groups (beamJointNames); empty: no joints.csv.
  std::vector<std::string> joints;
  /// gauges.csv columns after t: the name of each of the tank's gauges, in the order
  /// of bem::TankOptions::gauges (bem::RunSettings::gauge_names); also summary.json's keys.
  std::vector<std::string> gauges;
  /// The beams' names, in the order of bem::Event::beam (events.csv's `beam` column).
  std::vector<std::string> beams;
};

/// "beam.link1" .. "beam.linkN": the bodies.csv groups of a beam's links.
std::vector<std::string> beamLinkNames(const std::string& beam, int links);
/// "beam.root", "beam.j1" .. "beam.j(N-1)", "beam.end": the joints.csv groups of a beam.
std::vector<std::string> beamJointNames(const std::string& beam, int links);

/// A CSV file of a run: new (its header written), or with `resume` cut to the size the
/// checkpoint recorded under "rec.size.<key>" and appended to. Throws InputError (key
/// "restart") when the file is missing or shorter than recorded; see CsvWriter.
std::unique_ptr<CsvWriter> openRunCsv(const std::filesystem::path& file, const std::vector<std::string>& cols,
                                      const CheckpointFile* resume, const std::string& key, bool exact = false);

class RunRecorder {
 public:
  /// Creates `out`/snapshots and opens the files with their headers. With `resume`
  /// (a checkpoint written by save()), truncates every CSV file to the bytes it
  /// had at the checkpoint, appends to it, and restores the bookkeeping and the
  /// .pvd index. `tank` must outlive the recorder. Throws std::runtime_error on I/O
  /// failure, InputError (key "restart") when a file of the checkpoint is missing
  /// or shorter than recorded, InputError (key "gauges") when options.gauges does not
  /// name every gauge of the tank.
  RunRecorder(const bem::Tank& tank, const std::filesystem::path& out, RecorderOptions options,
              const CheckpointFile* resume = nullptr);

  /// Records step `step` (0 = the initial state): the energy and volume bookkeeping
  /// every step (the wavemaker work by the trapezoid rule), the events of the step
  /// (RecordedSystem::takeEvents, and addEvent's) as rows of events.csv, CSV rows every
  /// output_every and a snapshot every snapshot_every. When output_every is a whole
  /// number of steps (isWholeSteps), the rows are those of every n-th step; otherwise
  /// they are at the times k output_every, interpolated from the steps around them
  /// (RowSampler; each row is written two steps after its time, the last ones by
  /// close()). Snapshots: every n-th step when snapshot_every is n steps, else at the
  /// step nearest each k snapshot_every (SnapshotSchedule).
  void record(long step, RecordedSystem& system);
  /// An event found outside the driver (by an output, e.g. a wet-deck contact), or one
  /// a run reports at its end (bem::Driver::getUnfinishedEvents): written to events.csv
  /// with the next record() or by finish(), counted in summary.json.
  void addEvent(const bem::Event& e) { pending_.push_back(e); }
  /// The events recorded so far (those of the run before a restart included).
  const bem::EventList& events() const { return events_; }
  /// A final snapshot `tank_NNNNNN_last_good.vtp` of the current state (after a run went bad).
  void recordLastGood(RecordedSystem& system);
  /// Stores the bookkeeping and the size of every CSV file in `ckpt` (records "rec.*").
  void save(CheckpointFile& ckpt) const;
  /// Writes the rows still waiting for the steps after them (RowSampler::flush), then
  /// closes the CSV files (idempotent). Throws std::runtime_error if closing fails.
  void close();

  /// summary.json's fields from the bookkeeping: scenario, volume and energy errors,
  /// gauge heights (first harmonic before the first reflection vs linear theory) and
  /// the incident wave split from the reflected one (wave_report.h). The caller adds
  /// status, counts and times.
  nlohmann::json summary() const;
  /// summary.json's `events`: `total`, `counts` per kind (every kind, 0 when none),
  /// `volume_removed_m2` [m^2] and `energy_removed_J_per_m` [J/m] summed over them, and
  /// `list`, the first kMaxListedEvents events (`listed` says how many; events.csv has all).
  nlohmann::json eventsJson() const;
  static constexpr size_t kMaxListedEvents = 1000;
  /// Writes the events added since the last record(), closes the files and writes
  /// out/summary.json atomically: summary(), `status`
  /// ("completed", "failed", "interrupted"), `exit_code`, `steps`, `evaluations`,
  /// `simulated_time_s` [s], and the fields of `extra` (an object). Returns what it wrote.
  nlohmann::json finish(const std::string& status, int exitCode, long steps, long evaluations, double time,
                        const nlohmann::json& extra = nlohmann::json::object());

  double lastVolumeError() const { return lastVolErr_; }  ///< (V - V0) / V0 of the last step
  double maxVolumeError() const { return maxVolErr_; }    ///< max |V - V0| / V0
  const std::filesystem::path& folder() const { return out_; }
  /// The files written so far, relative to folder() (CSV files, tank.pvd).
  std::vector<std::string> files() const;

 private:
  void writeSnapshot(RecordedSystem& system, const std::string& file);
  /// One row of every CSV record but paddle.csv, without t: the gauges, the bodies, the
  /// joints, then tank.csv's columns; written by writeRows.
  std::vector<double> makeRow(RecordedSystem& system, const bem::TankMeasurements& m,
                              const bem::FreeSurfaceState& s, double t, double volErr, double E);
  void writeRows(double t, const std::vector<double>& row);
  void writeReadyRows();
  void writeEvents(RecordedSystem& system);
  void writeEventRows(const bem::EventList& events);
  const bem::Tank& tank_;
  std::filesystem::path out_;
  RecorderOptions opt_;
  long outEvery_ = 1, snapEvery_ = 0;
  std::unique_ptr<RowSampler> rows_;       ///< output_every not a whole number of steps
  std::unique_ptr<SnapshotSchedule> snaps_;  ///< snapshot_every not a whole number of steps
  std::vector<std::pair<double, std::vector<double>>> ready_;
  bool closed_ = false;
  double tQuiet_ = 0.0;
  std::unique_ptr<CsvWriter> gauges_, tankCsv_, paddleCsv_, bodiesCsv_, jointsCsv_, eventsCsv_;
  std::unique_ptr<PvdIndex> pvd_;
  std::unique_ptr<RunupRecorder> runup_;  // with hulls: runup.csv and summary.json's runup
  // bookkeeping (saved in checkpoints)
  std::vector<double> tRec_;
  std::vector<std::vector<double>> etaRec_;
  double V0_ = 0, maxVolErr_ = 0, lastVolErr_ = 0, work_ = 0, lastPower_ = 0, maxE_ = 0, maxBalanceErr_ = 0;
  double E0_ = 0, Estop_ = NAN, maxStopDrift_ = 0;
  long snapCount_ = 0;
  /// [m] the smallest x of the wetted hulls at step 0 (the wave report's first
  /// reflector, wave_report.h); +inf without bodies
  double firstBodyX_ = std::numeric_limits<double>::infinity();
  bem::EventList events_, pending_;
};

}  // namespace nwt::app

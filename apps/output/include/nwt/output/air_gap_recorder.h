// The air gap of a run's wet decks (beams.N.wet_deck, docs/scenario.md "Air gap and
// wet-deck contact"): at every step the least clearance between the free surface
// and each beam's underside (bem::calcAirGap), airgap.csv every output row, and the
// contacts (a clearance at or below 0) as events of the RunRecorder (kind
// wet_deck_contact), one per contact episode; the smallest air gap for summary.json
// and the end report. The tank does not model the deck as a boundary: after a contact
// the water passes through it. Its bookkeeping goes into checkpoints (records
// "airgap.*"), so a restart continues it.
#pragma once

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "nwt/bem/air_gap.h"
#include "nwt/bem/tank.h"
#include "nwt/output/checkpoint_file.h"
#include "nwt/output/csv_writer.h"
#include "nwt/output/run_recorder.h"

namespace nwt::app {

/// One beam's wet deck.
struct WetDeckSpec {
  std::string beam;          ///< the beam's name: airgap.csv's column prefix
  int from = -1, to = -1;    ///< the bodies it joins (the tank's order); the surface between them is measured
  double offset = 0.0;       ///< [m] >= 0: the underside below each link's axis
  bool stop_on_contact = false;  ///< on_contact: stop (else report)
  std::string key;           ///< its scenario key, e.g. "beams.0.wet_deck" (messages)
};

class AirGapRecorder {
 public:
  /// Opens `out`/airgap.csv: `t`, then per deck `<beam>.clearance` [m], `<beam>.x` [m],
  /// `<beam>.velocity` [m/s] (bem::AirGap; nan where no surface lies under the deck),
  /// a row every `output_every` [s] (0 = every step) as the RunRecorder's CSV files.
  /// With `resume`, continues the checkpoint's file and bookkeeping (a checkpoint without
  /// them starts both anew). Throws InputError for a deck whose bodies are not in the tank.
  AirGapRecorder(const bem::Tank& tank, const std::filesystem::path& out, std::vector<WetDeckSpec> decks,
                 double output_every, const CheckpointFile* resume = nullptr);

  /// Step `step` (0 = the initial state), before `rec.record(step, system)`: each deck's
  /// air gap from system.surface(), the evaluation's surface velocities and
  /// system.beamAxes(); a row of airgap.csv every output row; contacts to rec.addEvent.
  /// A contact starts at the step whose clearance is <= 0 after one > 0 (its time by the
  /// cubic Hermite interpolant of the two clearances and their rates, -velocity; its x and
  /// impact velocity interpolated linearly) and ends at the first step > 0 again: its
  /// event (t, x, beam, velocity, span: the largest wetted length over the contact) is
  /// added then, or at once for a deck with stop_on_contact, or by finish().
  void record(long step, RecordedSystem& system, RunRecorder& rec);
  /// Throws RunError (the contact's time and x, the beam and its key) when the last
  /// record() found a contact of a deck with stop_on_contact.
  void stopIfAsked() const;
  /// Adds the events of the contacts still open, closes airgap.csv. Before rec.finish().
  void finish(RunRecorder& rec);
  /// Stores the bookkeeping and the size of airgap.csv in `ckpt` ("airgap.state", "rec.size.airgap").
  void save(CheckpointFile& ckpt) const;

  /// summary.json's `air_gap`: `min_clearance_m`, `t_s`, `x_m`, `velocity_m_s`, `beam`
  /// of the smallest air gap over every step (null when no surface was ever under a deck),
  /// `contacts`, `note`, and the same per beam under `beams` (with `offset_m`).
  nlohmann::json summary() const;
  /// The end report's lines ("  air gap    ...").
  std::string report() const;
  /// The last record()'s air gap of each deck.
  const std::vector<bem::AirGap>& last() const { return last_; }

 private:
  struct Book {  // per deck, saved in checkpoints
    bool contact = false;                   // an episode is open
    bool emitted = false;                   // and its event was added (on_contact: stop)
    double tc = NAN, xc = NAN, vc = NAN, span = 0.0;  // its start, impact velocity, largest wetted length
    double tp = NAN, gp = NAN, vp = NAN, xp = NAN;    // the previous step
    double contacts = 0;
    double gmin = INFINITY, tmin = NAN, xmin = NAN, vmin = NAN;
  };
  static constexpr int kBookSize = 15;
  void update(size_t d, double t, const bem::AirGap& g, RunRecorder& rec);
  bem::Event eventOf(size_t d) const;
  const bem::Tank& tank_;
  std::vector<WetDeckSpec> decks_;
  std::vector<std::pair<int, int>> segments_;  // free-surface segments under each deck
  long outEvery_ = 1;
  std::unique_ptr<CsvWriter> csv_;
  std::vector<Book> book_;
  std::vector<bem::AirGap> last_;
  int stop_ = -1;  // the deck whose contact asks the run to stop
};

}  // namespace nwt::app

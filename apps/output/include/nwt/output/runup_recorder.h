// The run-up on every hull face, a design output: runup.csv (the height above the still
// water of the free surface's contact with each hull's left and right face, and the
// freeboard left to its deck edge, every CSV row) and summary.json's `runup` (each face's
// largest run-up and least freeboard, with their times, over every step). Owned by
// RunRecorder, which saves and restores it with its checkpoints (records "rec.runup").
#pragma once

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "nwt/bem/tank/tank.h"
#include "nwt/output/checkpoint_file.h"
#include "nwt/output/csv_writer.h"

namespace nwt::app {

class RunupRecorder {
 public:
  /// Opens `file` with the columns t, then per hull `<name>.runup_left`,
  /// `<name>.runup_right` [m] (the contact's y in W: its height above the still water
  /// level) and `<name>.freeboard_left`, `<name>.freeboard_right` [m] (the deck edge's y,
  /// bem::HullOutline::deckEdge, less the contact's: negative with water over the deck).
  /// `names`: the tank's hulls' names, in its order. With `resume`, cuts the file to its
  /// size at the checkpoint and restores the extremes; a checkpoint of a build before
  /// runup.csv (no record rec.runup) starts both anew. Throws what CsvWriter throws.
  RunupRecorder(const bem::Tank& tank, const std::filesystem::path& file, std::vector<std::string> names,
                const CheckpointFile* resume);
  /// The contacts of `ev` (its mesh's free-surface ends) at its time: the extremes every
  /// call, a row of runup.csv when `row`.
  void record(const bem::TankEvaluation& ev, bool row);
  /// Records rec.runup (the extremes) and rec.size.runup.
  void save(CheckpointFile& c) const;
  /// {name: {left: {max_m, t_max_s, min_freeboard_m, t_min_freeboard_s}, right: {...}}};
  /// null values before the first record.
  nlohmann::json summary() const;
  void close() { csv_->close(); }

 private:
  const bem::Tank& tank_;
  std::vector<std::string> names_;
  std::unique_ptr<CsvWriter> csv_;
  std::vector<double> ext_;  // per hull, per face (left, right): max run-up, its t, min freeboard, its t
};

}  // namespace nwt::app

// When a run writes its CSV rows and snapshots, apart from its time step: rows at the
// output times k * output_every, interpolated between the steps (dense output), and
// snapshots at the step nearest each k * snapshot_every. So a run that asks for more
// (or fewer) outputs takes the same steps and gives the same results (`time.dt: auto`
// no longer rounds its step to the output interval; docs/scenario.md, "Outputs").
#pragma once

#include <deque>
#include <utility>
#include <vector>

namespace nwt::app {

/// True when `every` [s] is a whole number n >= 1 of steps `dt` [s] to 1e-9 relative: the
/// outputs then come every n steps, at the steps themselves, as before dense output.
bool isWholeSteps(double every, double dt);

/// The rows of a CSV record at the times k * every [s], k = 0, 1, ..., from the rows of
/// the steps: each is the cubic (Lagrange) through the rows of the four steps around it,
/// t_{n-1} .. t_{n+2} with t_n <= k every < t_{n+1} (one-sided at the ends of the run), so
/// an output between steps is as accurate as the fourth-order integrator's steps
/// (tests/apps/test_output_schedule.cpp); a step within 1e-9 dt of an output time gives
/// its row as it is. A row is ready two steps after its time.
class RowSampler {
 public:
  using Row = std::vector<double>;
  /// `every` > 0 [s], `dt` > 0 [s] the run's step.
  RowSampler(double every, double dt) : every_(every), dt_(dt) {}
  /// The step's row `values` at its time t [s] (times increasing); appends the rows
  /// that are now ready, as (k every, values), to `out`.
  void offer(double t, Row values, std::vector<std::pair<double, Row>>& out);
  /// At the end of a run (or where it stopped): the rows up to the last step offered,
  /// from the steps there are.
  void flush(std::vector<std::pair<double, Row>>& out);
  /// The state (the next output's index and the buffered steps), for a checkpoint, and
  /// back. Throws InputError (key "restart") when `v` is not such a state.
  std::vector<double> save() const;
  void restore(const std::vector<double>& v);

 private:
  void emit(double T, std::vector<std::pair<double, Row>>& out) const;
  double every_, dt_;
  long next_ = 0;              ///< index k of the next output time
  std::deque<double> t_;       ///< the last (up to) four steps' times
  std::deque<Row> rows_;       ///< and their rows
};

/// Snapshots at the steps nearest the times k * every [s]: step n writes snapshot k when
/// k every < t_n + dt / 2 (the first step past the midpoint before it), once.
class SnapshotSchedule {
 public:
  SnapshotSchedule(double every, double dt) : every_(every), dt_(dt) {}
  /// True when the step at t [s] takes the next snapshot (and moves on to the one after).
  bool due(double t);
  long next() const { return next_; }     ///< for a checkpoint
  void setNext(long k) { next_ = k; }

 private:
  double every_, dt_;
  long next_ = 0;
};

}  // namespace nwt::app

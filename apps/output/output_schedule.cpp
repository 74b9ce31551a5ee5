#include "nwt/output/output_schedule.h"

#include <fmt/format.h>

#include <cmath>

#include "nwt/bem/error.h"

namespace nwt::app {

bool isWholeSteps(double every, double dt) {
  const double n = every / dt;
  return n >= 1.0 - 1e-9 && std::abs(n - std::round(n)) <= 1e-9 * n;
}

void RowSampler::emit(double T, std::vector<std::pair<double, Row>>& out) const {
  for (size_t i = 0; i < t_.size(); ++i)
    if (std::abs(t_[i] - T) <= 1e-9 * dt_) {  // an output at a step: its row as it is
      out.emplace_back(T, rows_[i]);
      return;
    }
  Row r(rows_.front().size(), 0.0);
  for (size_t i = 0; i < t_.size(); ++i) {
    double w = 1.0;  // Lagrange weight of step i at T
    for (size_t j = 0; j < t_.size(); ++j)
      if (j != i) w *= (T - t_[j]) / (t_[i] - t_[j]);
    for (size_t c = 0; c < r.size(); ++c) r[c] += w * rows_[i][c];
  }
  out.emplace_back(T, std::move(r));
}

void RowSampler::offer(double t, Row values, std::vector<std::pair<double, Row>>& out) {
  t_.push_back(t);
  rows_.push_back(std::move(values));
  if (t_.size() > 4) t_.pop_front(), rows_.pop_front();
  // Ready: an output time at a step, or one before the second newest step once four are
  // known (t_{n-1} .. t_{n+2} around it; at the start, the first four).
  const double last = t_.size() == 4 ? t_[2] : t_.front();
  for (double T = next_ * every_; T <= last + 1e-9 * dt_; T = ++next_ * every_) emit(T, out);
}

void RowSampler::flush(std::vector<std::pair<double, Row>>& out) {
  if (t_.empty()) return;
  for (double T = next_ * every_; T <= t_.back() + 1e-9 * dt_; T = ++next_ * every_) emit(T, out);
}

std::vector<double> RowSampler::save() const {
  std::vector<double> v{static_cast<double>(next_), static_cast<double>(t_.size()),
                        t_.empty() ? 0.0 : static_cast<double>(rows_.front().size())};
  for (size_t i = 0; i < t_.size(); ++i) {
    v.push_back(t_[i]);
    v.insert(v.end(), rows_[i].begin(), rows_[i].end());
  }
  return v;
}

void RowSampler::restore(const std::vector<double>& v) {
  const auto bad = [&] {
    return InputError("restart", fmt::format("checkpoint record rec.rows ({} values) is not a row sampler's state", v.size()));
  };
  if (v.size() < 3 || v[1] < 0 || v[1] > 4 || v[2] < 0) throw bad();
  const size_t n = static_cast<size_t>(v[1]), cols = static_cast<size_t>(v[2]);
  if (v.size() != 3 + n * (cols + 1)) throw bad();
  next_ = static_cast<long>(v[0]);
  t_.clear(), rows_.clear();
  for (size_t i = 0, p = 3; i < n; ++i, p += cols + 1) {
    t_.push_back(v[p]);
    rows_.emplace_back(v.begin() + static_cast<long>(p) + 1, v.begin() + static_cast<long>(p + 1 + cols));
  }
}

bool SnapshotSchedule::due(double t) {
  if (!(next_ * every_ < t + 0.5 * dt_)) return false;
  while (next_ * every_ < t + 0.5 * dt_) ++next_;  // one snapshot a step, however short `every`
  return true;
}

}  // namespace nwt::app

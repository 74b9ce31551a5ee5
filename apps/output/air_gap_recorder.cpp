// The air gap of a run's wet decks: airgap.csv, the contacts as events, the smallest
// air gap (air_gap_recorder.h).
#include "nwt/output/air_gap_recorder.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "nwt/bem/error.h"

namespace fs = std::filesystem;

namespace nwt::app {
namespace {

/// The root s in [0, 1] of the cubic Hermite interpolant of g over a step of length h from
/// g0 > 0 (rate r0) to g1 <= 0 (rate r1), by bisection; linear when a rate is not finite.
double contactFraction(double g0, double r0, double g1, double r1, double h) {
  if (!std::isfinite(r0) || !std::isfinite(r1)) return g0 / (g0 - g1);
  auto H = [&](double s) {
    const double s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * g0 + (s3 - 2 * s2 + s) * h * r0 + (-2 * s3 + 3 * s2) * g1 + (s3 - s2) * h * r1;
  };
  double a = 0.0, b = 1.0;
  for (int it = 0; it < 60; ++it) (H(0.5 * (a + b)) > 0.0 ? a : b) = 0.5 * (a + b);
  return 0.5 * (a + b);
}

nlohmann::json orNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

AirGapRecorder::AirGapRecorder(const bem::Tank& tank, const fs::path& out, std::vector<WetDeckSpec> decks,
                               double output_every, const CheckpointFile* resume)
    : tank_(tank), decks_(std::move(decks)) {
  const int nb = tank.getNumBodies();
  std::vector<std::string> cols{"t"};
  for (const WetDeckSpec& d : decks_) {
    if (d.from < 0 || d.to < 0 || d.from >= nb || d.to >= nb || d.from == d.to)
      throw InputError(d.key, fmt::format("{}: beam `{}` joins bodies {} and {}, not two of the tank's {} bodies",
                                          d.key, d.beam, d.from, d.to, nb));
    segments_.emplace_back(std::min(d.from, d.to) + 1, std::max(d.from, d.to));
    for (const char* c : {".clearance", ".x", ".velocity"}) cols.push_back(d.beam + c);
  }
  const double dt = tank.getOptions().time.dt;
  outEvery_ = std::max(1L, std::lround(output_every / dt));
  // A checkpoint of a build before airgap.csv: the file and the bookkeeping start anew.
  const bool known = resume && resume->has("rec.size.airgap") && resume->has("airgap.state");
  csv_ = openRunCsv(out / "airgap.csv", cols, known ? resume : nullptr, "airgap");
  book_.resize(decks_.size());
  last_.resize(decks_.size());
  if (!known) return;
  const std::vector<double>& v = resume->getDoubles("airgap.state");
  if (v.size() != kBookSize * decks_.size())
    throw InputError("restart", fmt::format("checkpoint record airgap.state holds {} values for {} wet decks",
                                            v.size(), decks_.size()));
  for (size_t d = 0; d < decks_.size(); ++d) {
    const double* b = &v[kBookSize * d];
    book_[d] = {b[0] != 0.0, b[1] != 0.0, b[2], b[3], b[4], b[5], b[6], b[7], b[8], b[9], b[10],
                b[11], b[12], b[13], b[14]};
  }
}

void AirGapRecorder::save(CheckpointFile& c) const {
  c.putInt("rec.size.airgap", static_cast<long long>(fs::file_size(csv_->path())));  // rows are flushed
  std::vector<double> v;
  for (const Book& b : book_)
    v.insert(v.end(), {double(b.contact), double(b.emitted), b.tc, b.xc, b.vc, b.span, b.tp, b.gp, b.vp, b.xp,
                       b.contacts, b.gmin, b.tmin, b.xmin, b.vmin});
  c.putDoubles("airgap.state", v);
}

void AirGapRecorder::record(long step, RecordedSystem& sys, RunRecorder& rec) {
  const bem::TankEvaluation& ev = sys.evaluation();
  const bem::FreeSurfaceState s = sys.surface();
  const std::vector<std::vector<bem::RigidPiece>> axes = sys.beamAxes();
  const double t = sys.time();
  NWT_ASSERT(axes.size() >= decks_.size(), "AirGapRecorder: the system has fewer beams than wet decks");
  stop_ = -1;
  std::vector<double> row{t};
  for (size_t d = 0; d < decks_.size(); ++d) {
    const bem::AirGap g = bem::calcAirGap(s, ev.dstate, segments_[d].first, segments_[d].second,
                                          bem::calcUnderside(axes[d], decks_[d].offset));
    last_[d] = g;
    update(d, t, g, rec);
    row.insert(row.end(), {g.clearance, g.x, g.velocity});
  }
  if (step % outEvery_ == 0) csv_->writeRow(row);
}

void AirGapRecorder::update(size_t d, double t, const bem::AirGap& g, RunRecorder& rec) {
  Book& b = book_[d];
  const bool wet = g.clearance <= 0.0;  // false for NaN: no surface under the deck
  if (wet && !b.contact) {
    double s = 1.0;  // the contact's start within the step, from the previous step's gap
    if (b.gp > 0.0 && t > b.tp) s = contactFraction(b.gp, -b.vp, g.clearance, -g.velocity, t - b.tp);
    b.contact = true;
    b.emitted = false;
    b.tc = s < 1.0 ? b.tp + s * (t - b.tp) : t;
    b.xc = s < 1.0 ? b.xp + s * (g.x - b.xp) : g.x;
    b.vc = s < 1.0 && std::isfinite(b.vp) ? b.vp + s * (g.velocity - b.vp) : g.velocity;
    b.span = g.wetted;
    b.contacts += 1;
    if (decks_[d].stop_on_contact) {
      rec.addEvent(eventOf(d));
      b.emitted = true;
      stop_ = static_cast<int>(d);
    }
  } else if (wet) {
    b.span = std::max(b.span, g.wetted);
  } else if (b.contact) {
    if (!b.emitted) rec.addEvent(eventOf(d));
    b.contact = false;
  }
  if (g.clearance < b.gmin) b.gmin = g.clearance, b.tmin = t, b.xmin = g.x, b.vmin = g.velocity;
  b.tp = t, b.gp = g.clearance, b.vp = g.velocity, b.xp = g.x;
}

bem::Event AirGapRecorder::eventOf(size_t d) const {
  const Book& b = book_[d];
  bem::Event e;
  e.kind = bem::EventKind::WetDeckContact;
  e.t = b.tc;
  e.x = b.xc;
  e.beam = static_cast<int>(d);
  e.velocity = b.vc;
  e.span = b.span;
  return e;
}

void AirGapRecorder::stopIfAsked() const {
  if (stop_ < 0) return;
  const Book& b = book_[stop_];
  throw RunError(b.tc, b.xc,
                 fmt::format("wet-deck contact: the free surface reached the underside of beam `{}` ({:.4g} m below "
                             "its links) at x = {:.4f} m, closing at {:.4g} m/s; stopped as {}.on_contact: stop asks",
                             decks_[stop_].beam, decks_[stop_].offset, b.xc, b.vc, decks_[stop_].key));
}

void AirGapRecorder::finish(RunRecorder& rec) {
  for (size_t d = 0; d < decks_.size(); ++d)
    if (book_[d].contact && !book_[d].emitted) {
      rec.addEvent(eventOf(d));
      book_[d].emitted = true;
    }
  csv_->close();
}

nlohmann::json AirGapRecorder::summary() const {
  nlohmann::json beams = nlohmann::json::object();
  int best = -1;
  double contacts = 0;
  for (size_t d = 0; d < decks_.size(); ++d) {
    const Book& b = book_[d];
    contacts += b.contacts;
    if (std::isfinite(b.gmin) && (best < 0 || b.gmin < book_[best].gmin)) best = static_cast<int>(d);
    beams[decks_[d].beam] = {{"offset_m", decks_[d].offset},   {"min_clearance_m", orNull(b.gmin)},
                             {"t_s", orNull(b.tmin)},          {"x_m", orNull(b.xmin)},
                             {"velocity_m_s", orNull(b.vmin)}, {"contacts", static_cast<long>(b.contacts)}};
  }
  const Book none;
  const Book& m = best >= 0 ? book_[best] : none;
  return {{"min_clearance_m", orNull(m.gmin)},
          {"t_s", orNull(m.tmin)},
          {"x_m", orNull(m.xmin)},
          {"velocity_m_s", orNull(m.vmin)},
          {"beam", best >= 0 ? nlohmann::json(decks_[best].beam) : nlohmann::json(nullptr)},
          {"contacts", static_cast<long>(contacts)},
          {"note", "the wet deck is not a boundary of the tank: after a contact the water passes through it"},
          {"beams", beams}};
}

std::string AirGapRecorder::report() const {
  std::string r;
  for (size_t d = 0; d < decks_.size(); ++d) {
    const Book& b = book_[d];
    r += fmt::format("  air gap    {}: ", decks_[d].beam);
    if (!std::isfinite(b.gmin)) {
      r += "no free surface under the deck\n";
      continue;
    }
    r += fmt::format("least {:.4g} m at t = {:.3f} s, x = {:.3f} m", b.gmin, b.tmin, b.xmin);
    const long n = static_cast<long>(b.contacts);
    if (n == 0) r += "; no wet-deck contact\n";
    else
      r += fmt::format("; {} wet-deck contact{} (events.csv); the deck is not a boundary of the tank: the water "
                       "passed through it\n",
                       n, n == 1 ? "" : "s");
  }
  return r;
}

}  // namespace nwt::app

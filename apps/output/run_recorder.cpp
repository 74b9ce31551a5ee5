#include "nwt/output/run_recorder.h"

#include <fmt/format.h>

#include <cmath>
#include <utility>

#include "nwt/bem/error.h"
#include "nwt/bem/waves/wavemaker.h"
#include "nwt/output/json_writer.h"
#include "nwt/output/wave_report.h"

namespace fs = std::filesystem;

namespace nwt::app {
namespace {

/// Abscissa and value of the top of the parabola through (x0, y0), (x1, y1), (x2, y2),
/// x0 < x1 < x2, y1 the largest; (x1, y1) when the three are collinear.
std::pair<double, double> parabolaTop(double x0, double y0, double x1, double y1, double x2, double y2) {
  const double d0 = (y1 - y0) / (x1 - x0), d1 = (y2 - y1) / (x2 - x1), c = (d1 - d0) / (x2 - x0);
  if (!(c < 0.0)) return {x1, y1};
  const double b = d0 - c * (x0 + x1);  // y = c x^2 + b x + const
  const double xt = -b / (2.0 * c);
  return {xt, y1 + c * (xt - x1) * (xt - x1) + (b + 2.0 * c * x1) * (xt - x1)};
}

// A focused signal's measured focus: the largest recorded elevation over the gauges
// and time, its time and height refined by the parabola through the neighbouring
// rows, its place by the parabola through the gauges beside it along x.
nlohmann::json measuredFocus(const bem::TankOptions& o, const std::vector<std::string>& names,
                             const std::vector<double>& t, const std::vector<std::vector<double>>& eta) {
  const auto& w = o.wavemaker;
  if (w.signal != bem::WaveSignal::Focused || eta.empty() || t.size() < 3) return nullptr;
  size_t gi = 0, ti = 1;
  for (size_t g = 0; g < eta.size(); ++g)
    for (size_t i = 1; i + 1 < t.size(); ++i)
      if (eta[g][i] > eta[gi][ti]) gi = g, ti = i;
  const auto [tf, crest] = parabolaTop(t[ti - 1], eta[gi][ti - 1], t[ti], eta[gi][ti], t[ti + 1], eta[gi][ti + 1]);
  double xf = o.gauges[gi].x;
  int lo = -1, hi = -1;  // the nearest gauges on either side along x
  for (size_t g = 0; g < eta.size(); ++g) {
    const double x = o.gauges[g].x;
    if (x < xf && (lo < 0 || x > o.gauges[lo].x)) lo = static_cast<int>(g);
    if (x > xf && (hi < 0 || x < o.gauges[hi].x)) hi = static_cast<int>(g);
  }
  if (lo >= 0 && hi >= 0 && eta[gi][ti] >= eta[lo][ti] && eta[gi][ti] >= eta[hi][ti])
    xf = parabolaTop(o.gauges[lo].x, eta[lo][ti], xf, eta[gi][ti], o.gauges[hi].x, eta[hi][ti]).first;
  return {{"x_m", xf}, {"t_s", tf}, {"crest_m", crest}, {"gauge", names[gi]},
          {"asked_x_m", w.focus_x}, {"asked_t_s", w.focus_t}, {"linear_crest_m", w.crest}};
}

// The boundary pieces of an evaluation, then the hull outlines at their poses and
// the extra lines, with phi, phi_n and the pressure on the boundary (0 elsewhere).
Snapshot makeSnapshot(const bem::Tank& tank, const bem::TankEvaluation& ev,
                      const std::vector<SnapshotPolyline>& extra) {
  Snapshot s;
  s.time = ev.t;
  const auto& m = ev.mesh;
  std::vector<double> phi, phin, p;
  std::vector<int> kind, body;
  for (int k = 0; k < m.numPieces(); ++k) {
    std::vector<int> line;
    for (int j = 0; j < m.pieceSize(k); ++j) {
      const int i = m.node(k, j);
      line.push_back(static_cast<int>(s.points.size()));
      s.points.push_back({m.position(i).x(), m.position(i).y()});
      phi.push_back(ev.phi(i));
      phin.push_back(ev.phin(i));
      p.push_back(ev.hasPressure ? ev.pressure(i) : 0.0);
      kind.push_back(static_cast<int>(m.piece(k).kind));
      body.push_back(m.piece(k).kind == bem::PieceKind::Body ? m.piece(k).tag : -1);
    }
    s.lines.push_back(std::move(line));
  }
  std::vector<SnapshotPolyline> lines;
  for (int k = 0; k < tank.getNumBodies() && k < static_cast<int>(ev.bodies.size()); ++k) {
    const bem::HullSection& h = tank.getHulls()[k];
    SnapshotPolyline pl{{}, kHullOutline, k};
    std::vector<Eigen::Vector2d> pts_B = h.vertices_B;
    if (h.shape == bem::HullSection::Shape::Circle) {
      pts_B.clear();
      for (int j = 0; j < 64; ++j)
        pts_B.push_back(h.center_B + h.radius * Eigen::Vector2d(std::cos(2 * M_PI * j / 64), std::sin(2 * M_PI * j / 64)));
    }
    if (!pts_B.empty()) pts_B.push_back(pts_B.front());  // closed
    for (const auto& q : pts_B) {
      const Eigen::Vector2d w = ev.bodies[k].toWorld(q);
      pl.points.push_back({w.x(), w.y()});
    }
    lines.push_back(std::move(pl));
  }
  lines.insert(lines.end(), extra.begin(), extra.end());
  for (const auto& pl : lines) {
    if (pl.points.empty()) continue;
    std::vector<int> line;
    for (const auto& q : pl.points) {
      line.push_back(static_cast<int>(s.points.size()));
      s.points.push_back(q);
      phi.push_back(0.0);
      phin.push_back(0.0);
      p.push_back(0.0);
      kind.push_back(pl.kind);
      body.push_back(pl.body);
    }
    s.lines.push_back(std::move(line));
  }
  s.point_data = {{"phi", phi}, {"phi_n", phin}, {"pressure", p}};
  s.point_ints = {{"piece_kind", kind}, {"body", body}};
  return s;
}

std::vector<std::string> withSuffixes(const std::vector<std::string>& names, std::initializer_list<const char*> sfx) {
  std::vector<std::string> cols{"t"};
  for (const auto& n : names)
    for (const char* c : sfx) cols.push_back(n + c);
  return cols;
}

// Opens a CSV file: fresh, or (resume) cut to its size at the checkpoint and appended to.
std::unique_ptr<CsvWriter> openCsv(const fs::path& file, const std::vector<std::string>& cols,
                                   const CheckpointFile* resume, const std::string& key, bool exact = false) {
  if (resume) {
    const auto size = static_cast<std::uintmax_t>(resume->getInt("rec.size." + key));
    std::error_code ec;
    const std::uintmax_t now = fs::file_size(file, ec);
    if (ec || now < size)
      throw InputError("restart", fmt::format("`{}` is {} than at the checkpoint ({} bytes): cannot continue it",
                                              file.string(), ec ? "missing, not longer" : "shorter", size));
    fs::resize_file(file, size);  // drop the rows written after the checkpoint
  }
  return std::make_unique<CsvWriter>(file.string(), cols, resume != nullptr, exact);
}

}  // namespace

std::unique_ptr<CsvWriter> openRunCsv(const fs::path& file, const std::vector<std::string>& cols,
                                      const CheckpointFile* resume, const std::string& key, bool exact) {
  return openCsv(file, cols, resume, key, exact);
}

namespace {

// events.csv: a value with %.10g, empty when it does not apply (NaN).
std::string eventCell(double v) { return std::isnan(v) ? std::string() : fmt::format("{:.10g}", v); }

std::string nameAt(const std::vector<std::string>& names, int i) {
  return i >= 0 && i < static_cast<int>(names.size()) ? names[i] : (i >= 0 ? std::to_string(i) : std::string());
}

constexpr int kEventFields = 11;  // a checkpoint's record rec.events: 11 doubles an event

std::vector<double> flatten(const bem::EventList& events) {
  std::vector<double> v;
  for (const bem::Event& e : events)
    v.insert(v.end(), {static_cast<double>(e.kind), e.t, e.x, static_cast<double>(e.body), static_cast<double>(e.side),
                       static_cast<double>(e.beam), e.energy, e.volume, e.runup, e.velocity, e.span});
  return v;
}

bem::EventList unflatten(const std::vector<double>& v) {
  if (v.size() % kEventFields != 0)
    throw InputError("restart", fmt::format("checkpoint record rec.events holds {} values, not a multiple of {}",
                                            v.size(), kEventFields));
  bem::EventList events;
  for (size_t i = 0; i < v.size(); i += kEventFields) {
    const int kind = static_cast<int>(v[i]);
    if (kind < 0 || kind >= bem::kNumEventKinds)
      throw InputError("restart", fmt::format("checkpoint record rec.events: event kind {}", v[i]));
    events.push_back({static_cast<bem::EventKind>(kind), v[i + 1], v[i + 2], static_cast<int>(v[i + 3]),
                      static_cast<int>(v[i + 4]), static_cast<int>(v[i + 5]), v[i + 6], v[i + 7], v[i + 8], v[i + 9],
                      v[i + 10]});
  }
  return events;
}

}  // namespace

std::vector<std::string> beamLinkNames(const std::string& beam, int links) {
  std::vector<std::string> v;
  for (int l = 1; l <= links; ++l) v.push_back(fmt::format("{}.link{}", beam, l));
  return v;
}

std::vector<std::string> beamJointNames(const std::string& beam, int links) {
  std::vector<std::string> v{beam + ".root"};
  for (int i = 1; i < links; ++i) v.push_back(fmt::format("{}.j{}", beam, i));
  v.push_back(beam + ".end");
  return v;
}

RunRecorder::RunRecorder(const bem::Tank& tank, const fs::path& out, RecorderOptions options,
                         const CheckpointFile* resume)
    : tank_(tank), out_(out), opt_(std::move(options)) {
  const bem::TankOptions& o = tank.getOptions();
  const double dt = o.time.dt;
  outEvery_ = std::max(1L, std::lround(opt_.output_every / dt));
  snapEvery_ = opt_.snapshot_every > 0 ? std::max(1L, std::lround(opt_.snapshot_every / dt)) : 0;
  if (opt_.output_every > 0 && !isWholeSteps(opt_.output_every, dt))
    rows_ = std::make_unique<RowSampler>(opt_.output_every, dt);
  if (opt_.snapshot_every > 0 && !isWholeSteps(opt_.snapshot_every, dt))
    snaps_ = std::make_unique<SnapshotSchedule>(opt_.snapshot_every, dt);
  const bool moving = bem::wavemakerMoves(o.wavemaker);
  tQuiet_ = moving ? o.wavemaker.stop + o.wavemaker.ramp : 0.0;
  if (opt_.gauges.size() != o.gauges.size())
    throw InputError("gauges", fmt::format("gauges: {} names (RecorderOptions::gauges) for the tank's {} gauges: "
                                           "give one gauges.csv column name per gauge",
                                           opt_.gauges.size(), o.gauges.size()));
  etaRec_.resize(o.gauges.size());
  fs::create_directories(out_ / "snapshots");

  std::vector<std::string> gcols{"t"};
  gcols.insert(gcols.end(), opt_.gauges.begin(), opt_.gauges.end());
  gauges_ = openCsv(out_ / "gauges.csv", gcols, resume, "gauges");
  tankCsv_ = openCsv(out_ / "tank.csv",
                     {"t", "volume", "volume_error", "kinetic", "potential", "energy", "wavemaker_work",
                      "wavemaker_x", "wavemaker_fx", "wavemaker_fy", "wavemaker_moment"},
                     resume, "tank");
  if (o.wavemaker.type == bem::WavemakerType::Flap)
    paddleCsv_ = openCsv(out_ / "paddle.csv", {"t", "stroke", "angle"}, resume, "paddle", true);
  else if (o.wavemaker.type == bem::WavemakerType::Piston)
    paddleCsv_ = openCsv(out_ / "paddle.csv", {"t", "stroke"}, resume, "paddle", true);
  if (!opt_.bodies.empty())
    bodiesCsv_ = openCsv(out_ / "bodies.csv", withSuffixes(opt_.bodies, {".x", ".y", ".roll", ".fx", ".fy", ".mz"}),
                         resume, "bodies");
  if (!opt_.joints.empty())
    jointsCsv_ = openCsv(out_ / "joints.csv",
                         withSuffixes(opt_.joints, {".angle", ".moment", ".rx", ".ry", ".rmz"}), resume, "joints");
  if (tank.getNumBodies() > 0) {  // runup.csv: the hulls' names are the first groups of bodies.csv
    std::vector<std::string> names;
    for (int k = 0; k < tank.getNumBodies(); ++k)
      names.push_back(k < static_cast<int>(opt_.bodies.size()) ? opt_.bodies[k] : fmt::format("body{}", k));
    runup_ = std::make_unique<RunupRecorder>(tank, out_ / "runup.csv", std::move(names), resume);
  }
  // A checkpoint of a build before events.csv has no record of it: the file starts anew.
  const bool eventsKnown = resume && resume->has("rec.size.events");
  eventsCsv_ = openCsv(out_ / "events.csv",
                       {"t", "kind", "x", "body", "side", "beam", "energy", "volume", "runup", "velocity", "span"},
                       eventsKnown ? resume : nullptr, "events");
  if (eventsKnown) events_ = unflatten(resume->getDoubles("rec.events"));
  if (!resume) {
    pvd_ = std::make_unique<PvdIndex>((out_ / "tank.pvd").string());
    return;
  }
  const CheckpointFile& c = *resume;
  const std::vector<double>& pt = c.getDoubles("rec.pvd_times");
  std::string names = c.getString("rec.pvd_files");
  std::vector<std::pair<double, std::string>> entries;
  for (double t : pt) {
    const auto nl = names.find('\n');
    entries.emplace_back(t, names.substr(0, nl));
    names = nl == std::string::npos ? "" : names.substr(nl + 1);
  }
  pvd_ = std::make_unique<PvdIndex>((out_ / "tank.pvd").string(), std::move(entries));
  tRec_ = c.getDoubles("rec.t");
  for (size_t g = 0; g < etaRec_.size(); ++g) etaRec_[g] = c.getDoubles(fmt::format("rec.eta.{}", g));
  const std::vector<double>& b = c.getDoubles("rec.book");
  NWT_ASSERT(b.size() == 11, "11 bookkeeping values");
  V0_ = b[0], maxVolErr_ = b[1], lastVolErr_ = b[2], work_ = b[3], lastPower_ = b[4], maxE_ = b[5];
  maxBalanceErr_ = b[6], E0_ = b[7], Estop_ = b[8], maxStopDrift_ = b[9];
  snapCount_ = static_cast<long>(b[10]);
  if (c.has("rec.first_body_x")) firstBodyX_ = c.getDouble("rec.first_body_x");
  if (rows_ && c.has("rec.rows")) rows_->restore(c.getDoubles("rec.rows"));
  if (snaps_ && c.has("rec.next_snapshot")) snaps_->setNext(static_cast<long>(c.getInt("rec.next_snapshot")));
}

void RunRecorder::save(CheckpointFile& c) const {
  auto size = [&](const std::unique_ptr<CsvWriter>& w, const std::string& key) {
    if (w) c.putInt("rec.size." + key, static_cast<long long>(fs::file_size(w->path())));  // rows are flushed
  };
  size(gauges_, "gauges");
  size(tankCsv_, "tank");
  size(paddleCsv_, "paddle");
  size(bodiesCsv_, "bodies");
  size(jointsCsv_, "joints");
  size(eventsCsv_, "events");
  c.putDoubles("rec.events", flatten(events_));
  if (runup_) runup_->save(c);
  std::vector<double> pt;
  std::string names;
  for (const auto& [t, f] : pvd_->entries()) {
    pt.push_back(t);
    names += (names.empty() && pt.size() == 1 ? "" : "\n") + f;
  }
  c.putDoubles("rec.pvd_times", pt);
  c.putString("rec.pvd_files", names);
  c.putDoubles("rec.t", tRec_);
  for (size_t g = 0; g < etaRec_.size(); ++g) c.putDoubles(fmt::format("rec.eta.{}", g), etaRec_[g]);
  c.putDoubles("rec.book", {V0_, maxVolErr_, lastVolErr_, work_, lastPower_, maxE_, maxBalanceErr_, E0_, Estop_,
                            maxStopDrift_, static_cast<double>(snapCount_)});
  if (std::isfinite(firstBodyX_)) c.putDouble("rec.first_body_x", firstBodyX_);
  if (rows_) c.putDoubles("rec.rows", rows_->save());
  if (snaps_) c.putInt("rec.next_snapshot", snaps_->next());
}

void RunRecorder::record(long step, RecordedSystem& sys) {
  const bem::TankOptions& o = tank_.getOptions();
  const double dt = o.time.dt;
  const bem::TankEvaluation& ev = sys.evaluation();
  const bem::TankMeasurements m = tank_.calcMeasurements(ev);
  const bem::FreeSurfaceState s = sys.surface();
  const double t = sys.time();
  writeEvents(sys);
  if (runup_) runup_->record(ev, step % outEvery_ == 0);
  if (step == 0) {
    V0_ = m.volume;
    for (int k = 0; k < ev.mesh.numPieces(); ++k)  // the wave report's first reflector
      if (ev.mesh.piece(k).kind == bem::PieceKind::Body)
        for (int i = 0; i < ev.mesh.pieceSize(k); ++i)
          firstBodyX_ = std::min(firstBodyX_, ev.mesh.position(ev.mesh.node(k, i)).x());
  }
  else work_ += 0.5 * dt * (lastPower_ + m.wavemakerPower);  // trapezoid, every step
  lastPower_ = m.wavemakerPower;
  const double volErr = (m.volume - V0_) / V0_, E = m.kinetic + m.potential + sys.bodyEnergy();
  if (step == 0) E0_ = E;
  lastVolErr_ = volErr;
  maxVolErr_ = std::max(maxVolErr_, std::abs(volErr));
  maxE_ = std::max(maxE_, std::abs(E));
  maxBalanceErr_ = std::max(maxBalanceErr_, std::abs(E - E0_ - work_));
  if (t >= tQuiet_ - 1e-9) {
    if (std::isnan(Estop_)) Estop_ = E;
    maxStopDrift_ = std::max(maxStopDrift_, std::abs(E - Estop_));
  }
  if (rows_) {  // dense output: every step's row to the sampler, the rows at k output_every out
    rows_->offer(t, makeRow(sys, m, s, t, volErr, E), ready_);
    writeReadyRows();
  } else if (step % outEvery_ == 0) {
    writeRows(t, makeRow(sys, m, s, t, volErr, E));
  }
  if (paddleCsv_) {  // every step, whatever output_every: a replayable signal/file
    double X, th;  // the prescribed stroke, and an active absorber's correction
    tank_.calcPaddle(t, s, X, th);
    if (o.wavemaker.type == bem::WavemakerType::Flap) paddleCsv_->writeRow({t, X, th});
    else paddleCsv_->writeRow({t, X});
  }
  if (snaps_ ? snaps_->due(t) : snapEvery_ > 0 && step % snapEvery_ == 0)
    writeSnapshot(sys, fmt::format("snapshots/tank_{:06d}.vtp", snapCount_++));
}

std::vector<double> RunRecorder::makeRow(RecordedSystem& sys, const bem::TankMeasurements& m,
                                         const bem::FreeSurfaceState& s, double t, double volErr, double E) {
  const bem::TankOptions& o = tank_.getOptions();
  std::vector<double> row;
  for (size_t g = 0; g < o.gauges.size(); ++g) row.push_back(tank_.calcGauge(s, static_cast<int>(g), t));
  if (bodiesCsv_) {
    const std::vector<double> b = sys.bodyRow();
    row.insert(row.end(), b.begin(), b.end());
  }
  if (jointsCsv_) {
    const std::vector<double> j = sys.jointRow();
    row.insert(row.end(), j.begin(), j.end());
  }
  row.insert(row.end(), {m.volume, volErr, m.kinetic, m.potential, E, work_, s.x(0), m.wavemakerForce.x(),
                         m.wavemakerForce.y(), m.wavemakerMoment});
  return row;
}

void RunRecorder::writeRows(double t, const std::vector<double>& row) {
  const size_t ng = tank_.getOptions().gauges.size(), nb = bodiesCsv_ ? 6 * opt_.bodies.size() : 0;
  const size_t nj = jointsCsv_ ? 5 * opt_.joints.size() : 0;
  NWT_ASSERT(row.size() == ng + nb + nj + 10, "a row of the CSV records");
  auto part = [&](size_t from, size_t n) {
    std::vector<double> v{t};
    v.insert(v.end(), row.begin() + static_cast<long>(from), row.begin() + static_cast<long>(from + n));
    return v;
  };
  for (size_t g = 0; g < ng; ++g) etaRec_[g].push_back(row[g]);
  tRec_.push_back(t);
  gauges_->writeRow(part(0, ng));
  if (bodiesCsv_) bodiesCsv_->writeRow(part(ng, nb));
  if (jointsCsv_) jointsCsv_->writeRow(part(ng + nb, nj));
  tankCsv_->writeRow(part(ng + nb + nj, 10));
}

void RunRecorder::writeReadyRows() {
  for (const auto& [T, row] : ready_) writeRows(T, row);
  ready_.clear();
}

void RunRecorder::writeEvents(RecordedSystem& sys) {
  bem::EventList now = sys.takeEvents();
  now.insert(now.end(), pending_.begin(), pending_.end());
  pending_.clear();
  writeEventRows(now);
}

void RunRecorder::writeEventRows(const bem::EventList& now) {
  for (const bem::Event& e : now) {
    eventsCsv_->writeCells({eventCell(e.t), bem::eventKindName(e.kind), eventCell(e.x), nameAt(opt_.bodies, e.body),
                            e.side < 0 ? "left" : e.side > 0 ? "right" : "", nameAt(opt_.beams, e.beam),
                            eventCell(e.energy), eventCell(e.volume), eventCell(e.runup), eventCell(e.velocity),
                            eventCell(e.span)});
    events_.push_back(e);
  }
}

void RunRecorder::writeSnapshot(RecordedSystem& sys, const std::string& file) {
  const bem::TankEvaluation& ev = sys.evaluation();
  writeVtp((out_ / file).string(), makeSnapshot(tank_, ev, sys.structureLines()));
  pvd_->add(sys.time(), file);
}

void RunRecorder::recordLastGood(RecordedSystem& sys) {
  writeSnapshot(sys, fmt::format("snapshots/tank_{:06d}_last_good.vtp", snapCount_++));
}

void RunRecorder::close() {
  if (rows_ && !closed_) {
    rows_->flush(ready_);
    writeReadyRows();
  }
  closed_ = true;
  for (auto* w : {&gauges_, &tankCsv_, &paddleCsv_, &bodiesCsv_, &jointsCsv_, &eventsCsv_})
    if (*w) (*w)->close();
  if (runup_) runup_->close();
}

std::vector<std::string> RunRecorder::files() const {
  std::vector<std::string> f{"gauges.csv", "tank.csv"};
  if (paddleCsv_) f.push_back("paddle.csv");
  if (bodiesCsv_) f.push_back("bodies.csv");
  if (jointsCsv_) f.push_back("joints.csv");
  f.push_back("events.csv");
  if (runup_) f.push_back("runup.csv");
  f.push_back("tank.pvd");
  return f;
}

nlohmann::json RunRecorder::summary() const {
  const bem::TankOptions& o = tank_.getOptions();
  nlohmann::json j;
  j["scenario"] = opt_.scenario_name;
  j["scenario_file"] = opt_.scenario_file;
  j["volume_error_rel"] = maxVolErr_;
  j["energy_balance_error_rel"] = maxE_ > 0 ? maxBalanceErr_ / maxE_ : 0.0;
  j["energy_drift_after_stop_rel"] = std::isnan(Estop_) || Estop_ == 0
                                         ? nlohmann::json(nullptr)
                                         : nlohmann::json(maxStopDrift_ / std::abs(Estop_));
  j["wavemaker_amplitude_m"] = o.wavemaker.amplitude;
  nlohmann::json gj = nlohmann::json::object();
  for (size_t g = 0; g < o.gauges.size(); ++g) {
    nlohmann::json e = gaugeHeight(o, static_cast<int>(g), firstBodyX_, tRec_, etaRec_[g]);
    if (e.is_null()) e = nlohmann::json::object();
    e["x_m"] = o.gauges[g].x;
    gj[opt_.gauges[g]] = e;
  }
  j["gauges"] = gj;
  j["incident_wave"] = incidentWave(o, opt_.gauges, firstBodyX_, tRec_, etaRec_);
  if (const nlohmann::json f = measuredFocus(o, opt_.gauges, tRec_, etaRec_); !f.is_null()) j["focus"] = f;
  j["events"] = eventsJson();
  if (runup_) j["runup"] = runup_->summary();
  double removed = 0.0;  // the fluid the events took out (jet cuts, overtopping, repairs)
  for (const bem::Event& e : events_)
    if (!std::isnan(e.volume)) removed += e.volume;
  if (removed != 0.0) j["volume_error_accounted_rel"] = lastVolErr_ + removed / V0_;
  return j;
}

nlohmann::json RunRecorder::eventsJson() const {
  nlohmann::json counts = nlohmann::json::object();
  for (int k = 0; k < bem::kNumEventKinds; ++k) counts[bem::eventKindName(static_cast<bem::EventKind>(k))] = 0;
  double volume = 0.0, energy = 0.0;
  nlohmann::json list = nlohmann::json::array();
  auto value = [](double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); };
  for (const bem::Event& e : events_) {
    counts[bem::eventKindName(e.kind)] = counts[bem::eventKindName(e.kind)].get<int>() + 1;
    if (!std::isnan(e.volume)) volume += e.volume;
    if (!std::isnan(e.energy)) energy += e.energy;
    if (list.size() >= kMaxListedEvents) continue;
    nlohmann::json j = {{"t_s", e.t}, {"kind", bem::eventKindName(e.kind)}, {"x_m", value(e.x)}};
    if (e.body >= 0) j["body"] = nameAt(opt_.bodies, e.body);
    if (e.side != 0) j["side"] = e.side < 0 ? "left" : "right";
    if (e.beam >= 0) j["beam"] = nameAt(opt_.beams, e.beam);
    if (!std::isnan(e.energy)) j["energy_J_per_m"] = e.energy;
    if (!std::isnan(e.volume)) j["volume_m2"] = e.volume;
    if (!std::isnan(e.runup)) j["runup_m"] = e.runup;
    if (!std::isnan(e.velocity)) j["velocity_m_s"] = e.velocity;
    if (!std::isnan(e.span)) j["span_m"] = e.span;
    list.push_back(j);
  }
  return {{"total", events_.size()}, {"counts", counts}, {"volume_removed_m2", volume},
          {"energy_removed_J_per_m", energy}, {"listed", list.size()}, {"list", list}};
}

nlohmann::json RunRecorder::finish(const std::string& status, int exitCode, long steps, long evaluations,
                                   double time, const nlohmann::json& extra) {
  if (eventsCsv_) writeEventRows(std::exchange(pending_, {}));  // those added since the last record()
  close();
  nlohmann::json j = summary();
  j["status"] = status;
  j["exit_code"] = exitCode;
  j["steps"] = steps;
  j["evaluations"] = evaluations;
  j["simulated_time_s"] = time;
  for (const auto& [k, v] : extra.items()) j[k] = v;
  writeJsonAtomic((out_ / "summary.json").string(), j);
  return j;
}

}  // namespace nwt::app

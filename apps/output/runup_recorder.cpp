#include "nwt/output/runup_recorder.h"

#include <cmath>
#include <fmt/format.h>

#include "nwt/bem/error.h"
#include "nwt/bem/tank/waterline.h"

namespace fs = std::filesystem;

namespace nwt::app {
namespace {
constexpr int kPerFace = 4;  // max run-up, its time, min freeboard, its time
}

RunupRecorder::RunupRecorder(const bem::Tank& tank, const fs::path& file, std::vector<std::string> names,
                             const CheckpointFile* resume)
    : tank_(tank), names_(std::move(names)) {
  NWT_ASSERT(static_cast<int>(names_.size()) == tank.getNumBodies(), "one run-up name per hull");
  std::vector<std::string> cols{"t"};
  for (const auto& n : names_)
    for (const char* c : {".runup_left", ".runup_right", ".freeboard_left", ".freeboard_right"}) cols.push_back(n + c);
  const bool known = resume && resume->has("rec.runup");
  if (known) {
    const auto size = static_cast<std::uintmax_t>(resume->getInt("rec.size.runup"));
    std::error_code ec;
    const std::uintmax_t now = fs::file_size(file, ec);
    if (ec || now < size)
      throw InputError("restart", fmt::format("`{}` is {} than at the checkpoint ({} bytes): cannot continue it",
                                              file.string(), ec ? "missing, not longer" : "shorter", size));
    fs::resize_file(file, size);
    ext_ = resume->getDoubles("rec.runup");
    if (ext_.size() != names_.size() * 2 * kPerFace)
      throw InputError("restart", fmt::format("checkpoint record rec.runup holds {} values, not {}", ext_.size(),
                                              names_.size() * 2 * kPerFace));
  } else {
    ext_.assign(names_.size() * 2 * kPerFace, NAN);
  }
  csv_ = std::make_unique<CsvWriter>(file.string(), cols, known);
}

void RunupRecorder::record(const bem::TankEvaluation& ev, bool row) {
  const int nb = tank_.getNumBodies();
  NWT_ASSERT(static_cast<int>(ev.fsPieces.size()) == nb + 1 && static_cast<int>(ev.bodies.size()) == nb,
             "an evaluation of this tank");
  const bem::BoundaryMesh& m = ev.mesh;
  std::vector<double> values{ev.t}, freeboard;
  for (int k = 0; k < nb; ++k) {
    const bem::HullOutline O(tank_.getHulls()[k]);
    // A segment's piece runs right to left: body k's left contact is the first node of
    // segment k's piece, its right contact the last node of segment k + 1's.
    const int pl = ev.fsPieces[k], pr = ev.fsPieces[k + 1];
    const double yc[2] = {m.position(m.node(pl, 0)).y(), m.position(m.node(pr, m.pieceSize(pr) - 1)).y()};
    for (int f = 0; f < 2; ++f) {
      const double deck = ev.bodies[k].toWorld(O.at(O.deckEdge(f == 0 ? -1 : 1))).y();
      const double fb = deck - yc[f];
      double* e = &ext_[(2 * k + f) * kPerFace];
      if (!(yc[f] <= e[0])) e[0] = yc[f], e[1] = ev.t;  // NaN at the start: taken
      if (!(fb >= e[2])) e[2] = fb, e[3] = ev.t;
      values.push_back(yc[f]);
      freeboard.push_back(fb);
    }
  }
  if (!row) return;
  // the columns: per hull runup_left, runup_right, then freeboard_left, freeboard_right
  std::vector<double> out{ev.t};
  for (int k = 0; k < nb; ++k)
    out.insert(out.end(), {values[1 + 2 * k], values[2 + 2 * k], freeboard[2 * k], freeboard[2 * k + 1]});
  csv_->writeRow(out);
}

void RunupRecorder::save(CheckpointFile& c) const {
  c.putInt("rec.size.runup", static_cast<long long>(fs::file_size(csv_->path())));
  c.putDoubles("rec.runup", ext_);
}

nlohmann::json RunupRecorder::summary() const {
  auto value = [](double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); };
  nlohmann::json j = nlohmann::json::object();
  for (size_t k = 0; k < names_.size(); ++k)
    for (int f = 0; f < 2; ++f) {
      const double* e = &ext_[(2 * k + f) * kPerFace];
      j[names_[k]][f == 0 ? "left" : "right"] = {{"max_m", value(e[0])}, {"t_max_s", value(e[1])},
                                                 {"min_freeboard_m", value(e[2])}, {"t_min_freeboard_s", value(e[3])}};
    }
  return j;
}

}  // namespace nwt::app

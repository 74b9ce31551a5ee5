// ParaView output: one VTK XML PolyData (.vtp) file per snapshot, plus a .pvd
// collection that maps time to file so ParaView plays the run as an animation.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace nwt::app {

/// One time instant of the tank boundary (and later bodies).
struct Snapshot {
  double time = 0;                            ///< simulated time [s]
  std::vector<std::array<double, 2>> points;  ///< node positions, tank frame [m]; z = 0
  std::vector<std::vector<int>> lines;        ///< polylines: indices into points
  /// Per-point scalar arrays, e.g. {"phi" [m^2/s]}, {"pressure" [Pa]}; one value per point.
  std::vector<std::pair<std::string, std::vector<double>>> point_data;
  /// Per-point integer arrays, e.g. {"piece", kind id}; one value per point.
  std::vector<std::pair<std::string, std::vector<int>>> point_ints;
};

/// Writes `s` as an ASCII VTK XML PolyData file (points as Float64 x,y,0; lines as
/// Int64 connectivity/offsets; point arrays; FieldData "TimeValue" = s.time [s]),
/// atomically (see writeFileAtomic). Doubles are written in shortest round-trip form.
/// Throws std::invalid_argument for an empty polyline, a line index outside
/// [0, points.size()), a point array whose length differs from points.size(), or an
/// empty array name; std::runtime_error on I/O failure.
void writeVtp(const std::string& path, const Snapshot& s);

/// A ParaView collection (.pvd) listing (time, file) pairs in the order added.
/// The file is rewritten atomically on construction (empty collection) and after
/// every add(), so it is always a complete, valid XML file.
class PvdIndex {
 public:
  /// Writes an empty collection to `pvd_path`. Throws std::runtime_error on I/O failure.
  explicit PvdIndex(std::string pvd_path);
  /// Writes a collection of `entries` (a restart continuing an index). Throws
  /// std::runtime_error on I/O failure.
  PvdIndex(std::string pvd_path, std::vector<std::pair<double, std::string>> entries);
  /// Adds `relative_file` (relative to the .pvd's folder) at `time` [s] and rewrites
  /// the index. Throws std::runtime_error on I/O failure (the entry is kept in memory).
  void add(double time, const std::string& relative_file);
  const std::string& path() const { return path_; }
  std::size_t size() const { return entries_.size(); }
  const std::vector<std::pair<double, std::string>>& entries() const { return entries_; }

 private:
  void write() const;
  std::string path_;
  std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace nwt::app

#include "nwt/output/vtk_writer.h"

#include <fmt/format.h>

#include <stdexcept>

#include "nwt/output/atomic_file.h"

namespace nwt::app {
namespace {

/// Escapes the five XML special characters for use in an attribute value.
std::string xmlEscape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out.push_back(c);
    }
  }
  return out;
}

template <class T>
void checkArray(const std::string& path, const std::string& name, const std::vector<T>& v,
                std::size_t n) {
  if (name.empty()) throw std::invalid_argument("VTP '" + path + "': unnamed point array");
  if (v.size() != n)
    throw std::invalid_argument(fmt::format("VTP '{}': point array '{}' has {} values, {} points",
                                            path, name, v.size(), n));
}

/// Appends a DataArray element whose values are written `per_line` to a line.
template <class T>
void dataArray(std::string& out, const char* type, const std::string& name, int components,
               const std::vector<T>& v, std::size_t per_line = 6) {
  out += fmt::format("        <DataArray type=\"{}\"{} NumberOfComponents=\"{}\" format=\"ascii\">\n",
                     type, name.empty() ? "" : " Name=\"" + xmlEscape(name) + "\"", components);
  for (std::size_t i = 0; i < v.size(); ++i) {
    out += i % per_line == 0 ? "          " : " ";
    out += fmt::format("{}", v[i]);
    if (i % per_line == per_line - 1 || i + 1 == v.size()) out += '\n';
  }
  out += "        </DataArray>\n";
}

}  // namespace

void writeVtp(const std::string& path, const Snapshot& s) {
  const std::size_t np = s.points.size();
  std::vector<long long> connectivity, offsets;
  for (const auto& line : s.lines) {
    if (line.empty()) throw std::invalid_argument("VTP '" + path + "': empty polyline");
    for (const int i : line) {
      if (i < 0 || static_cast<std::size_t>(i) >= np)
        throw std::invalid_argument(
            fmt::format("VTP '{}': line index {} outside [0, {})", path, i, np));
      connectivity.push_back(i);
    }
    offsets.push_back(static_cast<long long>(connectivity.size()));
  }
  for (const auto& [name, v] : s.point_data) checkArray(path, name, v, np);
  for (const auto& [name, v] : s.point_ints) checkArray(path, name, v, np);

  std::vector<double> xyz;
  xyz.reserve(3 * np);
  for (const auto& p : s.points) xyz.insert(xyz.end(), {p[0], p[1], 0.0});

  std::string out =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <PolyData>\n"
      "    <FieldData>\n";
  out += fmt::format(
      "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
      "format=\"ascii\">{}</DataArray>\n",
      s.time);
  out += "    </FieldData>\n";
  out += fmt::format(
      "    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"0\" NumberOfLines=\"{}\" "
      "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
      np, s.lines.size());
  out += "      <PointData>\n";
  for (const auto& [name, v] : s.point_data) dataArray(out, "Float64", name, 1, v);
  for (const auto& [name, v] : s.point_ints) dataArray(out, "Int32", name, 1, v, 20);
  out += "      </PointData>\n      <Points>\n";
  dataArray(out, "Float64", "Points", 3, xyz);
  out += "      </Points>\n      <Lines>\n";
  dataArray(out, "Int64", "connectivity", 1, connectivity, 20);
  dataArray(out, "Int64", "offsets", 1, offsets, 20);
  out += "      </Lines>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  writeFileAtomic(path, out, Durability::RenameOnly);
}

PvdIndex::PvdIndex(std::string pvd_path) : path_(std::move(pvd_path)) { write(); }

PvdIndex::PvdIndex(std::string pvd_path, std::vector<std::pair<double, std::string>> entries)
    : path_(std::move(pvd_path)), entries_(std::move(entries)) {
  write();
}

void PvdIndex::add(double time, const std::string& relative_file) {
  entries_.emplace_back(time, relative_file);
  write();
}

void PvdIndex::write() const {
  std::string out =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const auto& [t, file] : entries_)
    out += fmt::format("    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n", t,
                       xmlEscape(file));
  out += "  </Collection>\n</VTKFile>\n";
  writeFileAtomic(path_, out, Durability::RenameOnly);
}

}  // namespace nwt::app

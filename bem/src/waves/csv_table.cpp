// Numeric CSV tables for the wavemaker's input (see csv_table.h).
#include "nwt/bem/waves/csv_table.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "nwt/bem/detail/str.h"
#include "nwt/bem/error.h"

namespace nwt::bem {
namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string f;
  while (std::getline(ss, f, ',')) out.push_back(trim(f));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

int CsvTable::column(const std::string& name) const {
  for (size_t j = 0; j < names.size(); ++j)
    if (names[j] == name) return static_cast<int>(j);
  return -1;
}

CsvTable readCsvTable(const std::string& path, const std::string& key) {
  std::ifstream in(path);
  if (!in) throw InputError(key, detail::cat("cannot open `", path, "`: ", std::strerror(errno)));
  CsvTable t;
  t.path = path;
  std::string line;
  for (int no = 1; std::getline(in, line); ++no) {
    const std::string s = trim(line);
    if (s.empty() || s[0] == '#') continue;
    const auto f = fields(s);
    if (t.names.empty()) {
      t.names = f;
      t.header_line = no;
      t.columns.resize(f.size());
      continue;
    }
    if (f.size() != t.names.size())
      throw InputError(key, detail::cat(path, ":", no, ": ", f.size(), " fields, the header has ", t.names.size()));
    for (size_t j = 0; j < f.size(); ++j) {
      char* end = nullptr;
      const double v = std::strtod(f[j].c_str(), &end);
      if (f[j].empty() || *end != '\0' || !std::isfinite(v))
        throw InputError(key, detail::cat(path, ":", no, ": column `", t.names[j], "` = `", f[j],
                                          "`: expected a finite number"));
      t.columns[j].push_back(v);
    }
    t.lines.push_back(no);
  }
  if (t.names.empty()) throw InputError(key, detail::cat(path, ": empty file (expected a header line)"));
  return t;
}

PaddleTable readPaddleCsv(const std::string& path) {
  const CsvTable c = readCsvTable(path, "wavemaker.file");
  const int it = c.column("t"), is = c.column("stroke"), ia = c.column("angle");
  if (it < 0 || (is < 0 && ia < 0))
    throw InputError("wavemaker.file", detail::cat(path, ":", c.header_line,
                                                   ": expected columns `t` [s] and `stroke` [m] or `angle` [rad]"));
  PaddleTable p;
  p.kind = is >= 0 ? PaddleTable::Kind::Stroke : PaddleTable::Kind::Angle;
  p.t = c.columns[it];
  p.value = c.columns[is >= 0 ? is : ia];
  p.source = path;
  p.lines = c.lines;
  return p;
}

void readSpectrumCsv(const std::string& path, SpectrumOptions& o) {
  const CsvTable c = readCsvTable(path, "wavemaker.spectrum_file");
  const int jf = c.column("f"), js = c.column("S");
  if (jf < 0 || js < 0)
    throw InputError("wavemaker.spectrum_file",
                     detail::cat(path, ": expected columns `f` [Hz] and `S` [m^2/Hz]"));
  o.table_f = c.columns[jf];
  o.table_S = c.columns[js];
  o.source = path;
}

}  // namespace nwt::bem

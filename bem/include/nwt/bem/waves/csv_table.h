// The wavemaker's input tables: numeric CSV files with a header line (the paddle
// signal of `wavemaker.signal: file`, the spectrum of `wavemaker.spectrum: file`).
// Lines that are empty or start with '#' are skipped; fields are comma-separated,
// blanks around them ignored. Every error throws InputError(key, "FILE:LINE: ...").
#pragma once

#include <string>
#include <vector>

#include "nwt/bem/tank/tank_options.h"

namespace nwt::bem {

struct CsvTable {
  std::string path;
  std::vector<std::string> names;           ///< header fields
  std::vector<std::vector<double>> columns; ///< columns[j][row]
  std::vector<int> lines;                   ///< file line (1-based) of each row
  int header_line = 0;                      ///< file line of the header
  /// Index of column `name`, -1 if absent.
  int column(const std::string& name) const;
};

/// Reads `path`. Throws InputError(key, ...) when the file cannot be read, has no
/// header, a row has another number of fields than the header, or a field is not a
/// number (NaN and inf are rejected too: "FILE:LINE: column `c` = nan: ...").
CsvTable readCsvTable(const std::string& path, const std::string& key);

/// The paddle signal of `wavemaker.signal: file`: columns `t` [s] and `stroke` [m]
/// (used when present) or `angle` [rad]. Key "wavemaker.file". The table is checked
/// by checkPaddleTable when the Wavemaker is built.
PaddleTable readPaddleCsv(const std::string& path);

/// A spectrum table: columns `f` [Hz] and `S` [m^2/Hz] into o.table_f, o.table_S.
/// Key "wavemaker.spectrum_file".
void readSpectrumCsv(const std::string& path, SpectrumOptions& o);

}  // namespace nwt::bem

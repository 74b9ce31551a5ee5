// nwt sweep: a grid of scenario runs, in parallel on the local cores or one case at a
// time from a Slurm job array (docs/sweep.md). Implemented in sweep.cpp.
#pragma once

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace nwt::app {

/// One run of a sweep: the scenario with `sets` (`KEY=VALUE`, as for --set) applied.
struct SweepCase {
  int index = 0;
  std::vector<std::string> sets;  ///< every override of the case: `set`, then `cases`, then `grid`
  /// The varying overrides (`cases` and `grid` entries) as (KEY, VALUE text), in file order.
  std::vector<std::pair<std::string, std::string>> values;
  std::string folder;  ///< folder name under the sweep's output folder, e.g. "002_frequency-1.0"
};

/// A validated sweep file. Every case's scenario has been loaded (loadScenario with its
/// overrides) without error.
struct Sweep {
  std::string path;      ///< the sweep file
  std::string name;      ///< key `name`; default the file stem; names runs/<name>
  std::string scenario;  ///< the scenario file, absolute
  std::vector<std::string> keys;  ///< the varying keys (`cases` keys, then `grid` keys)
  std::vector<SweepCase> cases;
  std::vector<std::string> warnings;  ///< scenario warnings, "case FOLDER: ..." (each text once)
  bool plots = true;   ///< output.plots of the first case
  bool bodies = false; ///< the scenario has bodies (bodies.csv): the comparison plot applies
};

/// Reads and validates the sweep file at `path` (docs/sweep.md). Throws nwt::InputError
/// "file:line:col: key = value: what was expected" for a bad sweep file, and for a case
/// whose scenario does not load: "file:line:col: case K (FOLDER): <the scenario's
/// message>", located at the override that is to blame (else at `scenario:`). `sets`
/// (`KEY=VALUE`, the command line's --set) override every case: a key of the file's `set`
/// takes the new value, another is added after them; a key that varies throws InputError.
Sweep loadSweep(const std::string& path, const std::vector<std::string>& sets = {});

struct SweepOptions {
  std::string file;        ///< the sweep file
  std::string out_dir;     ///< "" = runs/<name>
  std::vector<std::string> sets;  ///< --set KEY=VALUE: overrides of every case, over the file's `set`
  int jobs = 0;            ///< cases at once; 0 = the cores this process may use
  int case_index = -1;     ///< >= 0: run this case only (a Slurm array task)
  bool force = false;      ///< rerun completed cases too
  bool quiet = false;      ///< no progress lines (failures still print)
  bool list = false;       ///< print the cases and run nothing
  /// The command that runs one case as the `nwt` command line does (its arguments
  /// `run SCENARIO --out DIR ...` follow); empty: this binary (/proc/self/exe). The
  /// Python module's sweep gives {python3, -m, multihull_nwt}.
  std::vector<std::string> runner;
};

/// Adds `nwt sweep SWEEP.yaml [--jobs N] [--out DIR] [--set KEY=VALUE]... [--case-index K]
/// [--list] [--force] [--quiet]` to `app`, filling `options`. Returns the subcommand.
CLI::App* addSweepCommand(CLI::App& app, SweepOptions& options);

/// Runs the sweep: each case as a child process `nwt run` (the running binary,
/// /proc/self/exe, or options.runner) writing OUT/<folder>/, at most `jobs` at once; OUT/manifest.json and
/// OUT/manifest.csv list every case. Returns the exit code: 0 every case completed (or was
/// complete already), 3 one case or more failed; with case_index, that case's own exit
/// code. Throws nwt::InputError (exit 2, nothing written) for a bad sweep file, a bad
/// option or an output folder that is not a sweep's.
int runSweep(const SweepOptions& options);

}  // namespace nwt::app

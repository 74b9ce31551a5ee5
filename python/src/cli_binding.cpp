// _core.cli_main (the `nwt` command line, nwt::app::runCli, for `python3 -m
// multihull_nwt`) and _core.run_sweep (nwt::app::runSweep, for multihull_nwt.sweep),
// both with the GIL released.
#include <pybind11/stl.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "bindings.h"
#include "nwt/cli.h"
#include "nwt/sweep.h"

namespace nwt::py_module {

void bindCli(py::module_& m) {
  m.def(
      "cli_main",
      [](const std::vector<std::string>& args) {
        std::vector<std::string> a = args;
        std::vector<char*> argv;
        for (auto& s : a) argv.push_back(s.data());
        argv.push_back(nullptr);
        const py::gil_scoped_release nogil;
        return app::runCli(static_cast<int>(a.size()), argv.data());
      },
      py::arg("argv"), "Runs the nwt command line on argv (argv[0] the program's name); returns its exit code.");
  m.def(
      "run_sweep",
      [](const std::string& file, const std::string& out, int jobs, bool force, bool quiet,
         const std::vector<std::string>& runner) {
        app::SweepOptions o;
        o.file = file;
        o.out_dir = out;
        o.jobs = jobs;
        o.force = force;
        o.quiet = quiet;
        o.runner = runner;
        // The folder as runSweep names it: --out, else runs/<the sweep's name>.
        const std::string folder = out.empty() ? (std::filesystem::path("runs") / app::loadSweep(file).name).string() : out;
        const py::gil_scoped_release nogil;
        const int code = app::runSweep(o);
        return std::make_pair(code, folder);
      },
      py::arg("file"), py::arg("out"), py::arg("jobs"), py::arg("force"), py::arg("quiet"), py::arg("runner"),
      "nwt sweep FILE with each case run by `runner run ...`; returns (exit code (0, 3), the sweep's folder).");
}

}  // namespace nwt::py_module

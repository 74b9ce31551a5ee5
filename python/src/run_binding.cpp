// _core.run_scenario (nwt::app::runScenario with the GIL released, the progress
// reported to a Python callable) and _core.read_checkpoint.
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <exception>

#include "bindings.h"
#include "nwt/run.h"
#include "nwt/runner.h"
#include "nwt/output/checkpoint_file.h"

namespace nwt::py_module {

namespace {

/// Runs `h` as `nwt run` does; returns its exit code (0, 3, 130, 143). `progress`
/// (None or a callable (t [s], end [s])) is called after every step with the GIL
/// held; an exception it raises stops the calls and is raised after the run.
int runScenario(const ScenarioHandle& h, app::RunOptions ro, int threads, const py::object& progress) {
  std::exception_ptr callbackError;
  if (!progress.is_none())
    ro.progress = [&](double t, double end) {
      if (callbackError) return;
      const py::gil_scoped_acquire gil;
      try {
        progress(t, end);
      } catch (...) {
        callbackError = std::current_exception();
      }
    };
  int code = 0;
  {
    const py::gil_scoped_release nogil;
    ro.threads = threads;
    code = app::runScenario(h.scenario, ro);
  }
  if (callbackError) std::rethrow_exception(callbackError);
  return code;
}

}  // namespace

void bindRun(py::module_& m) {
  m.def(
      "run_scenario",
      [](const ScenarioHandle& h, const std::string& out, bool force, bool quiet, double checkpointEvery,
         bool checkpointEverySet, const std::string& restart, const std::string& initialState, int threads,
         const py::object& progress) {
        app::RunOptions ro;
        ro.out_dir = out;
        ro.force = force;
        ro.quiet = quiet;
        ro.checkpoint_every = checkpointEvery;
        ro.checkpoint_every_set = checkpointEverySet;
        ro.restart = restart;
        ro.initial_state = initialState;
        return runScenario(h, ro, threads, progress);
      },
      py::arg("scenario"), py::arg("out"), py::arg("force"), py::arg("quiet"), py::arg("checkpoint_every"),
      py::arg("checkpoint_every_set"), py::arg("restart"), py::arg("initial_state"), py::arg("threads"),
      py::arg("progress"));
  m.def(
      "read_checkpoint",
      [](const std::string& file) {
        bem::SteppingState s = app::loadSteppingState(app::CheckpointFile::read(file));
        py::dict d;
        d["kind"] = s.kind;
        d["t"] = s.t;
        d["steps"] = s.steps;
        d["evaluations"] = s.evaluations;
        d["y"] = adopt(std::move(s.y));
        d["segments"] = s.segments;
        return d;
      },
      py::arg("file"));
}

}  // namespace nwt::py_module

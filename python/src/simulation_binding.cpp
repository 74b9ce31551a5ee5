// _core.Simulation: the stepping form of a run (the runners of `nwt run`,
// nwt/runner.h), for control loops: step(), time, the bodies' and joints' rows
// and the free surface as numpy arrays.
#include <pybind11/stl.h>

#include <cmath>
#include <memory>

#include "bindings.h"
#include "nwt/bem/run_settings.h"
#include "nwt/bem/tank.h"
#include "nwt/runner.h"

namespace nwt::py_module {

namespace {

class Simulation {
 public:
  explicit Simulation(const ScenarioHandle& h)
      : sc_(h.scenario),
        tank_(std::make_unique<bem::Tank>(sc_.tank, sc_.hullSections())),
        runner_(app::makeRunner(*tank_, sc_)),
        bodies_(app::recordedBodies(sc_)),
        joints_(app::recordedJoints(sc_)) {}

  /// `n` time steps of time.dt, the GIL released.
  void step(long n) {
    const py::gil_scoped_release nogil;
    for (long i = 0; i < n; ++i) runner_->driver().step();
  }
  /// Steps until the step count reaches bem::calcNumSteps(t, dt) (as `nwt run` to time.end = t).
  void advanceTo(double t) {
    const long target = bem::calcNumSteps(t, sc_.tank.time.dt);
    if (target > steps()) step(target - steps());
  }
  double time() { return runner_->view().time(); }
  long steps() const { return runner_->driver().getNumSteps(); }
  double dt() const { return sc_.tank.time.dt; }
  const std::vector<std::string>& bodyNames() const { return bodies_; }
  const std::vector<std::string>& jointNames() const { return joints_; }
  /// (bodies, 6): x, y [m], roll [rad], fx, fy [N/m], mz [N m/m], the rows of bodies.csv.
  py::array_t<double> bodies() {
    std::vector<double> row = runner_->view().bodyRow();
    const auto n = static_cast<py::ssize_t>(row.size() / 6);
    return adopt(std::move(row), {n, 6});
  }
  /// (joints, 5): angle [rad], moment [N m], rx, ry [N], rmz [N m], the rows of joints.csv.
  py::array_t<double> joints() {
    std::vector<double> row = runner_->view().jointRow();
    const auto n = static_cast<py::ssize_t>(row.size() / 5);
    return adopt(std::move(row), {n, 5});
  }
  py::dict surface() {
    bem::FreeSurfaceState s = runner_->view().surface();
    py::dict d;
    d["x"] = adopt(std::move(s.x));
    d["y"] = adopt(std::move(s.y));
    d["phi"] = adopt(std::move(s.phi));
    d["segments"] = s.segments;
    return d;
  }
  py::array_t<double> state() const { return adopt(runner_->driver().getSteppingState().y); }

 private:
  app::Scenario sc_;
  std::unique_ptr<bem::Tank> tank_;
  std::unique_ptr<app::Runner> runner_;
  std::vector<std::string> bodies_, joints_;
};

}  // namespace

void bindSimulation(py::module_& m) {
  py::class_<Simulation>(m, "Simulation")
      .def(py::init<const ScenarioHandle&>(), py::arg("scenario"))
      .def("step", &Simulation::step, py::arg("n") = 1)
      .def("advance_to", &Simulation::advanceTo, py::arg("t"))
      .def_property_readonly("time", &Simulation::time)
      .def_property_readonly("steps", &Simulation::steps)
      .def_property_readonly("dt", &Simulation::dt)
      .def_property_readonly("body_names", &Simulation::bodyNames)
      .def_property_readonly("joint_names", &Simulation::jointNames)
      .def_property_readonly("bodies", &Simulation::bodies)
      .def_property_readonly("joints", &Simulation::joints)
      .def_property_readonly("state", &Simulation::state)
      .def("surface", &Simulation::surface);
}

}  // namespace nwt::py_module

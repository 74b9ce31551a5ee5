// The native part `multihull_nwt._core` of the Python module (pybind11): shared
// declarations of the binding files. Includes Simbody through nwt/runner.h where
// needed: compiled with -UNDEBUG (nwt_coupling's usage requirements).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "nwt/scenario/scenario.h"

namespace nwt::py_module {

namespace py = pybind11;

/// A loaded scenario and how it was made: the file (or the YAML text and its
/// origin) and the `KEY=VALUE` overrides in order, so that a change reloads it
/// through the same loader and validation as `nwt run --set`.
struct ScenarioHandle {
  std::string path;  ///< the file, or the origin named in messages when `from_text`
  std::string text;  ///< the YAML text when `from_text`
  bool from_text = false;
  std::vector<std::pair<std::string, std::string>> sets;  ///< key, YAML value text
  app::Scenario scenario;

  /// Loads path/text with `sets`. Throws nwt::InputError.
  void load();
  /// A copy with `changes` applied (a key already set is replaced in place, a new
  /// one appended), loaded and validated. Throws nwt::InputError, leaving *this as it was.
  ScenarioHandle withSets(const std::vector<std::pair<std::string, std::string>>& changes) const;
};

/// A numpy array of `shape` that takes over `v` (no copy; a capsule frees it).
py::array_t<double> adopt(std::vector<double>&& v, std::vector<py::ssize_t> shape);
py::array_t<double> adopt(Eigen::VectorXd&& v);

/// The node of `root` at the dotted `key` (list indices as integers) as Python
/// values (dict, list, bool, int, float, None, str). Throws py::key_error.
py::object resolvedValue(const YAML::Node& root, const std::string& key);
py::object toPython(const YAML::Node& n);

void bindErrors(py::module_& m);
void bindScenario(py::module_& m);
void bindRun(py::module_& m);
void bindSimulation(py::module_& m);
void bindCli(py::module_& m);

}  // namespace nwt::py_module

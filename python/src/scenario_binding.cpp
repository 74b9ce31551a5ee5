// _core.Scenario: a scenario loaded by nwt::app::loadScenario, its resolved tree
// as Python values, and changes re-validated through the loader; _core.dry_modes and
// _core.statics (the JSON record of summary.json's `statics`).
#include <pybind11/stl.h>

#include <charconv>
#include <cstdlib>

#include "bindings.h"
#include "nwt/scenario/statics.h"
#include "nwt/scenario/structure.h"

namespace nwt::py_module {

void ScenarioHandle::load() {
  std::vector<std::string> args;
  for (const auto& [k, v] : sets) args.push_back(k + "=" + v);
  scenario = from_text ? app::loadScenarioFromString(text, path, args) : app::loadScenario(path, args);
}

ScenarioHandle ScenarioHandle::withSets(const std::vector<std::pair<std::string, std::string>>& changes) const {
  // Not a copy of *this: a copied Scenario shares its YAML::Node `resolved`, and the
  // assignment in load() would write the new tree into this one's too.
  ScenarioHandle h;
  h.path = path;
  h.text = text;
  h.from_text = from_text;
  h.sets = sets;
  for (const auto& change : changes) {
    bool replaced = false;
    for (auto& s : h.sets)
      if (s.first == change.first) {
        s.second = change.second;
        replaced = true;
      }
    if (!replaced) h.sets.push_back(change);
  }
  h.load();
  return h;
}

namespace {

/// A plain YAML scalar as bool, int, float or None where it reads as one, else str.
py::object scalarToPython(const YAML::Node& n) {
  const std::string& s = n.Scalar();
  if (n.Tag() == "!") return py::str(s);  // quoted: a string
  if (s == "true" || s == "True") return py::bool_(true);
  if (s == "false" || s == "False") return py::bool_(false);
  if (s == "~" || s == "null" || s.empty()) return py::none();
  long long i = 0;
  const char* end = s.data() + s.size();
  if (auto r = std::from_chars(s.data(), end, i); r.ec == std::errc() && r.ptr == end) return py::int_(i);
  if (s == ".inf" || s == "+.inf") return py::float_(HUGE_VAL);
  if (s == "-.inf") return py::float_(-HUGE_VAL);
  char* stop = nullptr;
  const double d = std::strtod(s.c_str(), &stop);
  if (stop == s.c_str() + s.size() && s.find_first_not_of("0123456789+-.eE") == std::string::npos)
    return py::float_(d);
  return py::str(s);
}

}  // namespace

py::object toPython(const YAML::Node& n) {
  if (n.IsMap()) {
    py::dict d;
    for (const auto& kv : n) d[py::str(kv.first.Scalar())] = toPython(kv.second);
    return std::move(d);
  }
  if (n.IsSequence()) {
    py::list l;
    for (const auto& e : n) l.append(toPython(e));
    return std::move(l);
  }
  if (n.IsScalar()) return scalarToPython(n);
  return py::none();
}

py::object resolvedValue(const YAML::Node& root, const std::string& key) {
  YAML::Node n = YAML::Clone(root);
  size_t start = 0;
  while (start <= key.size()) {
    const size_t dot = std::min(key.find('.', start), key.size());
    const std::string part = key.substr(start, dot - start);
    YAML::Node next;
    if (n.IsMap() && n[part]) {
      next = n[part];
    } else if (n.IsSequence()) {
      size_t i = 0;
      const auto r = std::from_chars(part.data(), part.data() + part.size(), i);
      if (r.ec != std::errc() || r.ptr != part.data() + part.size() || i >= n.size()) throw py::key_error(key);
      next = n[i];
    } else {
      throw py::key_error(key);
    }
    n.reset(next);
    start = dot + 1;
  }
  return toPython(n);
}

void bindScenario(py::module_& m) {
  py::class_<ScenarioHandle>(m, "Scenario")
      .def_property_readonly("name", [](const ScenarioHandle& h) { return h.scenario.name; })
      .def_property_readonly("path", [](const ScenarioHandle& h) { return h.scenario.path; })
      .def_property_readonly("sets", [](const ScenarioHandle& h) { return h.sets; })
      .def_property_readonly("warnings", [](const ScenarioHandle& h) { return h.scenario.warnings; })
      .def_property_readonly("dt", [](const ScenarioHandle& h) { return h.scenario.tank.time.dt; })
      .def_property_readonly("end", [](const ScenarioHandle& h) { return h.scenario.run.end; })
      .def("yaml", [](const ScenarioHandle& h) { return app::resolvedYaml(h.scenario); })
      .def("resolved", [](const ScenarioHandle& h) { return toPython(h.scenario.resolved); })
      .def("get", [](const ScenarioHandle& h, const std::string& key) {
        return resolvedValue(h.scenario.resolved, key);
      })
      .def("with_sets", &ScenarioHandle::withSets, py::arg("changes"));
  m.def(
      "load_scenario",
      [](const std::string& path, const std::vector<std::pair<std::string, std::string>>& sets) {
        ScenarioHandle h;
        h.path = path;
        h.sets = sets;
        h.load();
        return h;
      },
      py::arg("path"), py::arg("sets"));
  m.def(
      "load_scenario_text",
      [](const std::string& text, const std::string& origin,
         const std::vector<std::pair<std::string, std::string>>& sets) {
        ScenarioHandle h;
        h.path = origin;
        h.text = text;
        h.from_text = true;
        h.sets = sets;
        h.load();
        return h;
      },
      py::arg("text"), py::arg("origin"), py::arg("sets"));
  m.def(
      "dry_modes",
      [](const ScenarioHandle& h) {
        std::vector<double> f;
        {
          const py::gil_scoped_release nogil;
          f = app::dryModes(h.scenario);
        }
        const auto n = static_cast<py::ssize_t>(f.size());
        return adopt(std::move(f), {n});
      },
      py::arg("scenario"));
  m.def(
      "statics",
      [](const ScenarioHandle& h) {
        std::string record;
        {
          const py::gil_scoped_release nogil;
          record = app::staticsJson(app::solveScenarioStatics(h.scenario)).dump();
        }
        return record;
      },
      py::arg("scenario"));
}

}  // namespace nwt::py_module

// multihull_nwt._core: the C++ library as a Python extension module (pybind11).
// The pure-Python package multihull_nwt (python/multihull_nwt/) wraps it; see
// docs/python.md. Errors: nwt::InputError -> multihull_nwt.InputError (key, file,
// line), nwt::RunError -> multihull_nwt.RunError (time [s]).
#include "bindings.h"

#include "nwt/bem/error.h"

namespace nwt::py_module {

void bindErrors(py::module_& m) {
  (void)m;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      const py::object cls = py::module_::import("multihull_nwt._errors").attr("InputError");
      const py::object err = cls(e.what(), e.key());
      PyErr_SetObject(cls.ptr(), err.ptr());
    } catch (const RunError& e) {
      const py::object cls = py::module_::import("multihull_nwt._errors").attr("RunError");
      const py::object err = cls(e.what(), e.time());
      PyErr_SetObject(cls.ptr(), err.ptr());
    }
  });
}

py::array_t<double> adopt(std::vector<double>&& v, std::vector<py::ssize_t> shape) {
  auto* owned = new std::vector<double>(std::move(v));
  const py::capsule base(owned, [](void* q) { delete static_cast<std::vector<double>*>(q); });
  return py::array_t<double>(std::move(shape), owned->data(), base);
}

py::array_t<double> adopt(Eigen::VectorXd&& v) {
  auto* owned = new Eigen::VectorXd(std::move(v));
  const py::capsule base(owned, [](void* q) { delete static_cast<Eigen::VectorXd*>(q); });
  return py::array_t<double>({static_cast<py::ssize_t>(owned->size())}, owned->data(), base);
}

}  // namespace nwt::py_module

PYBIND11_MODULE(_core, m) {
  m.doc() = "multihull_nwt._core: the native part of multihull_nwt (use the package, not this module)";
  using namespace nwt::py_module;
  bindErrors(m);
  bindScenario(m);
  bindRun(m);
  bindSimulation(m);
  bindCli(m);
}

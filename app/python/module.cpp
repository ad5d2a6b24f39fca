/// @file module.cpp
/// indentlab._core: the parts of bindings.hpp put together.

#include "bindings.hpp"
#include "gil.hpp"

#include <stdexcept>
#include <string>

namespace indentlab::python {

py::array_t<double> to_array(const std::vector<double>& v) {
  return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

py::array_t<double> to_array(const std::vector<double>& v, std::size_t rows, std::size_t cols) {
  // The copy reads rows * cols values from v.data(): fewer would read past
  // the vector's end (a library bug: every caller's shapes come from its data).
  if (v.size() != rows * cols)
    throw std::logic_error("to_array: " + std::to_string(v.size()) + " values for a " + std::to_string(rows) +
                           " x " + std::to_string(cols) + " array");
  return py::array_t<double>({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(cols)}, v.data());
}

} // namespace indentlab::python

PYBIND11_MODULE(_core, m) {
  namespace ip = indentlab::python;
  namespace py = pybind11;
  m.doc() = "IndentLab's solver library (the package indentlab wraps it; see help(indentlab)).";
  ip::bind_scene(m);
  ip::bind_run(m);
  ip::bind_simulation(m);
  ip::bind_sweep(m);
  ip::bind_analytic(m);
  m.def(
      "gil_free_threads",
      [] {
        const auto n = ip::gil_free_threads();
        return py::make_tuple(n.now, n.peak);
      },
      "(now, peak): threads running solver work without the GIL now, and the most at once since "
      "reset_gil_free_peak().");
  m.def("reset_gil_free_peak", &ip::reset_gil_free_peak, "Starts the peak of gil_free_threads() anew.");
}

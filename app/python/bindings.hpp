#pragma once
/// @file bindings.hpp
/// The extension module indentlab._core (pybind11) over the solver library:
/// the entry points the package indentlab (app/python/indentlab/) wraps.
/// Each part binds its own functions; module.cpp puts them together.
/// Arrays go to Python as NumPy copies: they stay valid whatever the solver
/// does next. A run kept in memory hands its snapshots over as read-only
/// views of its RunFile, which they keep alive (run.cpp).

#include <cstddef>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

namespace indentlab::python {

namespace py = pybind11;

/// scene.cpp: the presets, a scene from a preset, a file or JSON text with
/// dotted changes, validation; the solver's errors as the package's exceptions.
void bind_scene(py::module_& m);
/// run.cpp: a whole run (run_scene) into a file or kept in memory, and run
/// files read back (read_run_file).
void bind_run(py::module_& m);
/// simulation.cpp: a Simulation stepped by hand.
void bind_simulation(py::module_& m);
/// sweep.cpp: a parameter sweep (run_sweep).
void bind_sweep(py::module_& m);
/// analytic.cpp: the analytic references (analytic.hpp) as the submodule analytic.
void bind_analytic(py::module_& m);

/// A copy of v as a 1-D float64 array.
py::array_t<double> to_array(const std::vector<double>& v);
/// A copy of v (rows x cols, row-major) as a 2-D float64 array; std::logic_error
/// unless v holds rows * cols values.
py::array_t<double> to_array(const std::vector<double>& v, std::size_t rows, std::size_t cols);

} // namespace indentlab::python

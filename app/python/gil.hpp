#pragma once
/// @file gil.hpp
/// The solver's calls from Python run without the GIL, so that other Python
/// threads (another run among them) go on meanwhile; Python is reached from
/// there only in short sections with the GIL taken again: to see a pending
/// signal (Ctrl-C: KeyboardInterrupt) and to call a progress callback. A
/// Python exception raised in such a section stops the solver's work at the
/// next point it looks at its cancel flag, and is raised once the GIL is back.

#include <atomic>
#include <chrono>
#include <functional>
#include <optional>

#include <pybind11/pybind11.h>

namespace indentlab::python {

namespace py = pybind11;

/// Threads running solver work without the GIL: now, and the most seen at
/// once since reset_gil_free_peak() (the module's own evidence that two runs
/// in two threads overlap).
struct GilFreeThreads {
  int now = 0;
  int peak = 0;
};
GilFreeThreads gil_free_threads();
void reset_gil_free_peak();

/// Why solver work stopped early: the cancel flag handed to the solver and
/// the Python exception that set it.
struct PythonStop {
  std::atomic<bool> flag{false};
  std::optional<py::error_already_set> error;
  /// With the GIL held: raises the kept exception, if any.
  void rethrow_if_any();
};

/// For its lifetime (constructed with the GIL held) the GIL is released and
/// the thread counts as running solver work.
class SolverSection {
public:
  explicit SolverSection(PythonStop& stop);
  ~SolverSection();
  SolverSection(const SolverSection&) = delete;
  SolverSection& operator=(const SolverSection&) = delete;

  /// Runs f with the GIL held, unless the work is already stopping. A
  /// Python exception from f is kept in the PythonStop and sets its flag.
  void with_python(const std::function<void()>& f);
  /// Pending signals, handled as Python handles them (KeyboardInterrupt for
  /// SIGINT); looked at when `interval` has passed since the last look, or
  /// always with force. Only the main thread handles signals in Python:
  /// elsewhere this does nothing.
  void check_signals(bool force = false);

private:
  PythonStop& stop_;
  bool main_thread_;
  std::chrono::steady_clock::time_point last_check_;
  std::optional<py::gil_scoped_release> release_;
  static constexpr std::chrono::milliseconds interval{5};
};

/// Raises the Python exception PyErr_CheckSignals() reports (inside with_python).
void raise_pending_signals();

} // namespace indentlab::python

/// @file gil.cpp
/// The GIL released around solver work, Python reached in short sections (gil.hpp).

#include "gil.hpp"

#include <algorithm>

namespace indentlab::python {

namespace {

std::atomic<int> g_now{0};
std::atomic<int> g_peak{0};

void enter_gil_free() {
  const int now = g_now.fetch_add(1) + 1;
  int peak = g_peak.load();
  while (now > peak && !g_peak.compare_exchange_weak(peak, now)) {
  }
}

void leave_gil_free() {
  g_now.fetch_sub(1);
}

/// True on the interpreter's main thread (the one Python delivers signals to).
bool on_main_thread() {
  const py::module_ threading = py::module_::import("threading");
  return threading.attr("current_thread")().is(threading.attr("main_thread")());
}

} // namespace

GilFreeThreads gil_free_threads() {
  return {g_now.load(), g_peak.load()};
}

void reset_gil_free_peak() {
  g_peak.store(g_now.load());
}

void PythonStop::rethrow_if_any() {
  if (error) {
    py::error_already_set e = std::move(*error);
    error.reset();
    throw e;
  }
}

SolverSection::SolverSection(PythonStop& stop)
    : stop_(stop), main_thread_(on_main_thread()), last_check_(std::chrono::steady_clock::now()) {
  release_.emplace();
  enter_gil_free();
}

SolverSection::~SolverSection() {
  leave_gil_free();
  release_.reset();
}

void SolverSection::with_python(const std::function<void()>& f) {
  if (stop_.flag.load()) return;
  leave_gil_free();
  {
    py::gil_scoped_acquire gil;
    try {
      f();
    } catch (py::error_already_set& e) {
      stop_.error = std::move(e);
      stop_.flag.store(true);
    }
  }
  enter_gil_free();
}

void SolverSection::check_signals(bool force) {
  if (!main_thread_) return;
  const auto now = std::chrono::steady_clock::now();
  if (!force && now - last_check_ < interval) return;
  last_check_ = now;
  with_python(raise_pending_signals);
}

void raise_pending_signals() {
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

} // namespace indentlab::python

/// @file sweep.cpp
/// A parameter sweep from Python (bindings.hpp): run_sweep on a thread of its
/// own while the calling thread, without the GIL, waits for it and every
/// 50 ms looks at pending signals (Ctrl-C cancels the sweep as SIGINT
/// cancels indentlab-sweep: finished rows kept, resumable) and hands the
/// progress lines to Python.

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "bindings.hpp"
#include "gil.hpp"
#include "indentlab/sweep.hpp"

namespace indentlab::python {

namespace {

/// What the sweep's thread hands to the waiting one.
struct SweepMailbox {
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<std::string> lines;
  bool done = false;
};

/// Waits for the sweep's thread to end, looking at signals and handing its
/// progress lines to `progress` (None: dropped) in the meantime.
void wait_for_sweep(SolverSection& section, SweepMailbox& box, const py::object& progress) {
  std::unique_lock lock(box.mutex);
  for (;;) {
    box.changed.wait_for(lock, std::chrono::milliseconds(50), [&] { return box.done || !box.lines.empty(); });
    const bool done = box.done;
    std::vector<std::string> lines;
    lines.swap(box.lines);
    lock.unlock();
    section.with_python([&] {
      raise_pending_signals();
      if (!progress.is_none())
        for (const auto& line : lines)
          progress(line);
    });
    lock.lock();
    if (done) return;
  }
}

/// run_sweep of the SPEC (kind "file": a path; "json": JSON text) into out_dir.
py::dict sweep(const std::string& kind, const std::string& source, const std::string& out_dir, int jobs,
               bool resume, const py::object& progress) {
  const SweepSpec spec =
      kind == "file" ? sweep_spec_from_file(source) : sweep_spec_from_json_text(source, "SPEC");
  PythonStop stop;
  SweepOutcome outcome;
  std::exception_ptr failure;
  {
    SolverSection section(stop);
    SweepMailbox box;
    SweepOptions options;
    options.out_dir = out_dir;
    options.jobs = jobs;
    options.resume = resume;
    options.cancel = &stop.flag;
    options.progress = [&](const std::string& line) {
      const std::lock_guard lock(box.mutex);
      box.lines.push_back(line);
      box.changed.notify_all();
    };
    std::thread worker([&] {
      try {
        outcome = run_sweep(spec, options);
      } catch (...) {
        failure = std::current_exception();
      }
      const std::lock_guard lock(box.mutex);
      box.done = true;
      box.changed.notify_all();
    });
    wait_for_sweep(section, box, progress);
    worker.join();
  }
  if (failure) std::rethrow_exception(failure);
  stop.rethrow_if_any();
  py::dict d;
  d["total"] = outcome.total;
  d["reused"] = outcome.reused;
  d["ran"] = outcome.ran;
  d["not_ok"] = outcome.not_ok;
  d["cancelled"] = outcome.cancelled;
  d["complete"] = outcome.complete;
  return d;
}

} // namespace

void bind_sweep(py::module_& m) {
  m.def("sweep", &sweep, py::arg("kind"), py::arg("source"), py::arg("out_dir"), py::arg("jobs"),
        py::arg("resume"), py::arg("progress"),
        "Runs a sweep (SPEC file or JSON text) into out_dir; returns its outcome "
        "(total, reused, ran, not_ok, cancelled, complete).");
}

} // namespace indentlab::python

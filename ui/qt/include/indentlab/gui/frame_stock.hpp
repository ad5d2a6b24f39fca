#pragma once
/// @file frame_stock.hpp
/// Frame buffers written ahead of need on a thread of idle priority
/// (docs/engineering/gui.md, "Frames in fresh memory"). While the time
/// slider's history grows, every frame the worker fills is new memory, and
/// on a virtual machine the first write of each 4 KiB page costs far more
/// than the write itself (about 3.5 ms for the 2.5 MB of a fig2 d/400 frame
/// on the development machine, even with the pages mapped first). The stock
/// pays that on a thread the scheduler runs only where a core would
/// otherwise idle (SCHED_IDLE), so that the worker takes a buffer whose
/// pages are already written. Where the stock has none ready (every core
/// busy), the worker allocates as before (reserve_prefaulted). A stock may
/// also write a larger number ahead once, at its start (the frames of a
/// run's first second, written while the window waits for Run: on two
/// cores at d/400 no core is free once the run goes). No Qt.

#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <thread>
#include <vector>

namespace indentlab::gui {

class FrameStock {
public:
  /// Keeps up to `depth` buffers of `floats` floats ready (every float
  /// written: zero), refilling as they are taken. Where `ahead` > `depth`,
  /// it first writes `ahead` buffers and keeps up to `ahead` minus the
  /// buffers taken so far ready, until that falls to `depth`: `ahead`
  /// buffers in all are written before any is refilled. The thread starts
  /// here.
  explicit FrameStock(std::size_t floats, std::size_t depth = 2, std::size_t ahead = 0);
  /// Stops the thread (within one buffer) and frees what is left.
  ~FrameStock();
  FrameStock(const FrameStock&) = delete;
  FrameStock& operator=(const FrameStock&) = delete;

  /// If `values` has room for fewer than floats() floats and a buffer is
  /// ready, moves that buffer into it (its size floats(), its contents zero:
  /// the caller overwrites them) and returns true; else leaves `values` as
  /// it is and returns false.
  bool refill(std::vector<float>& values);

  std::size_t floats() const { return floats_; }
  /// Buffers ready now (tests).
  std::size_t ready() const;
  /// Waits until `n` buffers are ready or `seconds` have passed; true if they
  /// are (tests: the idle thread runs only where a core is free).
  bool wait_ready(std::size_t n, double seconds) const;
  /// Whether the thread runs at idle priority (SCHED_IDLE was granted).
  bool idle_priority() const;
  /// CPU seconds every stock's thread in the process has used so far (each
  /// adds its own after every buffer): time a core would have idled, which
  /// the redraw budget does not count as the solver's (redraw_budget.hpp).
  static double cpu_seconds_all();

private:
  void run();
  /// Buffers to keep ready now: the start's lot less those taken, at least depth_ (under mutex_).
  std::size_t wanted() const { return taken_ < ahead_ ? std::max(depth_, ahead_ - taken_) : depth_; }

  const std::size_t floats_, depth_, ahead_;
  std::size_t taken_ = 0; ///< buffers handed over so far (under mutex_)
  mutable std::mutex mutex_;
  mutable std::condition_variable cv_;
  std::vector<std::vector<float>> ready_;
  bool stop_ = false;
  bool idle_priority_ = false;
  std::thread thread_; ///< last: starts once the members above exist
};

} // namespace indentlab::gui

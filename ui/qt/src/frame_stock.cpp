// Frame buffers written ahead on a thread of idle priority (see frame_stock.hpp).

#include "indentlab/gui/frame_stock.hpp"

#include <atomic>
#include <chrono>
#include <ctime>
#include <utility>

#include "indentlab/gui/frame_buffer.hpp"
#include "indentlab/idle_priority.hpp"

namespace indentlab::gui {

namespace {

std::atomic<long long> g_stock_cpu_ns{0}; // every stock thread's CPU so far

long long thread_cpu_ns() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<long long>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

} // namespace

double FrameStock::cpu_seconds_all() {
  return 1e-9 * static_cast<double>(g_stock_cpu_ns.load(std::memory_order_relaxed));
}

FrameStock::FrameStock(std::size_t floats, std::size_t depth, std::size_t ahead)
    : floats_(floats), depth_(depth), ahead_(ahead), thread_([this] { run(); }) {}

FrameStock::~FrameStock() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

bool FrameStock::refill(std::vector<float>& values) {
  if (values.capacity() >= floats_) return false;
  {
    std::lock_guard lock(mutex_);
    if (ready_.empty()) return false;
    values.swap(ready_.back());
    ready_.pop_back();
    ++taken_;
  }
  cv_.notify_all();
  return true;
}

std::size_t FrameStock::ready() const {
  std::lock_guard lock(mutex_);
  return ready_.size();
}

bool FrameStock::wait_ready(std::size_t n, double seconds) const {
  std::unique_lock lock(mutex_);
  return cv_.wait_for(lock, std::chrono::duration<double>(seconds), [&] { return ready_.size() >= n; });
}

bool FrameStock::idle_priority() const {
  std::lock_guard lock(mutex_);
  return idle_priority_;
}

void FrameStock::run() {
  const bool idle = enter_idle_priority();
  std::unique_lock lock(mutex_);
  idle_priority_ = idle;
  for (;;) {
    cv_.wait(lock, [&] { return stop_ || ready_.size() < wanted(); });
    if (stop_) return;
    lock.unlock();
    // Mapped in one call where the kernel offers it, then written from
    // this thread: on a VM the first user write of each page is the cost.
    const long long cpu0 = thread_cpu_ns();
    std::vector<float> buffer;
    reserve_prefaulted(buffer, floats_);
    buffer.resize(floats_);
    g_stock_cpu_ns.fetch_add(thread_cpu_ns() - cpu0, std::memory_order_relaxed);
    lock.lock();
    ready_.push_back(std::move(buffer));
    cv_.notify_all();
  }
}

} // namespace indentlab::gui

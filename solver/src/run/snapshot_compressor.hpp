#pragma once
/// @file snapshot_compressor.hpp
/// The threads that compress a run's field snapshots (internal to
/// solver/src/run/: RunRecorder's).

#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

#include <pthread.h>

#include "indentlab/idle_priority.hpp"
#include "indentlab/snapshot_codec.hpp"

namespace indentlab {

/// Compresses one snapshot at a time on threads of their own (RunRecorder),
/// so that the solver's thread steps on while they deflate: the fields of the
/// snapshot are compressed side by side, each a deflate stream of its own
/// on whichever worker takes it first (each worker with its own
/// FieldCompressor), so the chunks are the bytes one thread would make.
/// The writing stays on the solver's thread (RunWriter is not thread-safe,
/// and its checks of disk and memory come before every HDF5 call:
/// docs/engineering/reliability.md).
class SnapshotCompressor {
public:
  /// What a worker does with one field: FieldCompressor::compress unless
  /// a test puts something else in between.
  using FieldCodec = std::function<std::vector<unsigned char>(FieldCompressor&, const std::vector<float>&)>;

  /// How the workers are scheduled.
  enum class Priority {
    Normal, ///< as the thread that makes the compressor
    Idle,   ///< idle priority (idle_priority.hpp): where no other thread wants the core
  };

  /// What a worker does with a field by default: FieldCompressor::compress.
  static std::vector<unsigned char> plain_codec(FieldCompressor& c, const std::vector<float>& field) {
    return c.compress(field);
  }

  /// Starts up to `threads` workers (at least one), each named
  /// kThreadName (as ps -L and top -H show it); throws std::system_error
  /// only when not even one can be started.
  explicit SnapshotCompressor(std::size_t threads, FieldCodec codec = plain_codec,
                              Priority priority = Priority::Normal)
      : codec_(std::move(codec)), priority_(priority) {
    threads = std::max<std::size_t>(threads, 1);
    threads_.reserve(threads);
    for (std::size_t k = 0; k < threads; ++k) {
      try {
        threads_.emplace_back([this] { work(); });
      } catch (const std::system_error&) {
        if (threads_.empty()) throw;
        break; // fewer workers, as many as the system gave
      }
    }
  }
  ~SnapshotCompressor() {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    work_cv_.notify_all();
    for (std::thread& t : threads_)
      t.join();
  }
  SnapshotCompressor(const SnapshotCompressor&) = delete;
  SnapshotCompressor& operator=(const SnapshotCompressor&) = delete;

  /// The workers started.
  std::size_t threads() const { return threads_.size(); }

  /// Hands one snapshot over; the one before must have been taken.
  void submit(double t, std::vector<std::string> names, std::vector<std::vector<float>> values) {
    {
      std::lock_guard lock(mutex_);
      job_.t = t;
      job_.names = std::move(names);
      job_.values = std::move(values);
      job_.chunks.assign(job_.values.size(), {});
      next_ = 0;
      left_ = job_.values.size();
      pending_ = true;
    }
    work_cv_.notify_all();
  }
  /// The compressed snapshot, once every field is done (waits for it);
  /// nothing if none is pending. Rethrows what a field's compression threw
  /// (the first, if several threw: std::bad_alloc), once; that snapshot is
  /// then dropped.
  std::optional<CompressedSnapshot> take() {
    std::unique_lock lock(mutex_);
    if (!pending_) return std::nullopt;
    done_cv_.wait(lock, [&] { return left_ == 0; });
    pending_ = false;
    CompressedSnapshot done = std::exchange(job_, CompressedSnapshot{});
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
    return done;
  }

  /// The workers' thread name.
  static constexpr const char* kThreadName = "il-compress";

private:
  // One worker: takes the next field not started, compresses it unlocked
  // (job_.values is not touched by anyone until every field is done), and
  // puts the chunk in its place.
  void work() {
    pthread_setname_np(pthread_self(), kThreadName);
    if (priority_ == Priority::Idle) enter_idle_priority();
    FieldCompressor compressor;
    std::unique_lock lock(mutex_);
    for (;;) {
      work_cv_.wait(lock, [&] { return stop_ || (pending_ && next_ < job_.values.size()); });
      if (stop_) return;
      const std::size_t k = next_++;
      const std::vector<float>& field = job_.values[k];
      lock.unlock();
      std::vector<unsigned char> chunk;
      std::exception_ptr error;
      try {
        chunk = codec_(compressor, field);
      } catch (...) {
        error = std::current_exception();
      }
      lock.lock();
      job_.chunks[k] = std::move(chunk);
      if (error && !error_) error_ = error;
      if (--left_ == 0) done_cv_.notify_all();
    }
  }

  FieldCodec codec_;
  Priority priority_;
  std::mutex mutex_;
  std::condition_variable work_cv_, done_cv_;
  bool stop_ = false, pending_ = false;
  std::size_t next_ = 0, left_ = 0; ///< the next field to start; the fields not done
  CompressedSnapshot job_;
  std::exception_ptr error_;
  std::vector<std::thread> threads_; ///< last: started once the members above exist
};

} // namespace indentlab

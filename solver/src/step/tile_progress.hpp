#pragma once
/// @file tile_progress.hpp
/// How far one column tile of a blocked pass (step/blocked.hpp) has got: the
/// waves it has finished, published by the thread sweeping it and waited for
/// by the thread sweeping the tile to its left. Internal header.

#include <atomic>
#include <thread>

namespace indentlab {

/// The waves finished by one tile, on a cache line of its own (the threads
/// poll it while the owner writes its rows).
struct alignas(64) TileProgress {
  std::atomic<int> waves{0};

  /// Waves [0, w) are done: the rows written before are visible to whoever
  /// sees w (release; wait_for acquires).
  void publish(int w) { waves.store(w, std::memory_order_release); }

  /// Until waves [0, w) are done. Spins for a few tens of microseconds (a
  /// wave is a few microseconds of work), then yields the core: on a busy
  /// machine the thread waited for may not be running.
  void wait_for(int w) const {
    for (int spins = 0; waves.load(std::memory_order_acquire) < w; ++spins) {
      if (spins < kSpins) {
#if defined(__x86_64__) || defined(__i386__)
        __builtin_ia32_pause();
#endif
      } else {
        std::this_thread::yield();
      }
    }
  }

private:
  static constexpr int kSpins = 4000;
};

} // namespace indentlab

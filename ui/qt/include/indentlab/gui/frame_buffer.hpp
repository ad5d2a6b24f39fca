#pragma once
/// @file frame_buffer.hpp
/// Room for a frame's field whose pages are mapped before the solver writes
/// them (docs/engineering/gui.md, "Frames in fresh memory"). While the time
/// slider's history grows, every frame the worker fills is new memory
/// (2.5 MB at fig2 d/400), and the first write of each 4 KiB page faults:
/// on the development machine's VM about 6 ms a frame, on the worker's
/// thread while the solver's other threads wait. One madvise call maps the
/// pages instead (about 3.7 ms there), and 2 MiB-aligned parts of the buffer
/// are offered transparent huge pages (one fault each where the kernel has
/// them). No Qt.

#include <cstddef>
#include <vector>

namespace indentlab::gui {

/// Gives `values` a capacity of at least `n` floats. A buffer that has it is
/// left as it is (a frame the history retired, refilled in place); else the
/// contents are dropped (the caller overwrites them: fill_frame) and a new
/// buffer is allocated whose pages are mapped writable at once
/// (MADV_POPULATE_WRITE) and, where 2 MiB-aligned, advised for huge pages
/// (MADV_HUGEPAGE). Returns true if a new buffer was allocated and the kernel
/// mapped its pages (false: none was needed, or the kernel does not offer
/// it, before Linux 5.14; the pages then fault on first write, as before).
bool reserve_prefaulted(std::vector<float>& values, std::size_t n);

} // namespace indentlab::gui

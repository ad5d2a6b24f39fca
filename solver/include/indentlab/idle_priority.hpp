#pragma once
/// @file idle_priority.hpp
/// Background threads at idle priority: Linux's SCHED_IDLE policy, under
/// which the scheduler runs a thread only on a core no other thread of
/// normal priority wants. The window's background work (its frame stock and
/// its recording's snapshot compressors, docs/engineering/output.md, "Who
/// compresses") runs so, and the solver and the GUI thread come first.

namespace indentlab {

/// Puts the calling thread at idle priority; true if the system granted it.
/// Needs no privilege (Linux 2.6.39 or later); elsewhere, or where the call
/// fails, the thread keeps its priority and false is returned. A thread of
/// idle priority cannot return to normal without privilege: call it only on
/// a thread that stays in the background for its whole life.
bool enter_idle_priority() noexcept;

} // namespace indentlab

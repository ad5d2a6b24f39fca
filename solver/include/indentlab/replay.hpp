#pragma once
/// @file replay.hpp
/// Replay of a run file: the stored steps of a RunFile (output.hpp) turned
/// into Frames (frame.hpp), the same plain arrays a live run hands to the
/// drawing. The GUI's "Open run" and anything else that shows a finished or
/// partial run go through these functions, so a run file becomes frames in
/// one place.

#include <cstddef>
#include <string>
#include <vector>

#include "indentlab/frame.hpp"
#include "indentlab/output.hpp"
#include "indentlab/scene.hpp"

namespace indentlab {

/// The stored steps to replay: at most `count` row indices into RunFile::t
/// (0 .. stored_steps - 1), in increasing order and evenly spaced from the
/// first stored step to the last (rounded to the nearest row). Returns all
/// rows when stored_steps <= count, only the last row when count is 1, and
/// nothing when either is 0.
std::vector<std::size_t> replay_rows(std::size_t stored_steps, std::size_t count);

/// The field a replay shows: `wanted` if the file stores snapshots of it or
/// stores no snapshots at all; else the first field the file stores.
FieldKind replay_field(const RunFile& file, FieldKind wanted);

/// The frame of stored step `row` (row < file.t.size()): time, step index
/// (t / scene.dt(), rounded), grid size and spacing, kappa and geometry from
/// `scene` (the file's own scene), the surface arrays (nx each, copied from
/// the file), the punch face f(x_i, t) of Punch(scene), contact edge, load
/// and penetration; a sliding run's punch axis and contact ends from its
/// /sliding group, a friction run's node states, surface shear and stick
/// edge from its /friction group (as fill_frame gives them live). frame.field
/// is `field`; frame.values is empty (fill it with replay_fill_field). Active
/// region counts stay 0 (not stored).
Frame replay_frame(const RunFile& file, const Scene& scene, std::size_t row, FieldKind field);

/// Sets frame.field = field and frame.values to that field (ny*nx, x fastest)
/// from the last snapshot stored at or before the time of stored step `row`;
/// all zeros if the file holds no snapshot of that field at or before it.
/// `path` is the file's path (snapshots are read on demand). Throws IoError
/// if the snapshot cannot be read; frame.values is then all zeros.
void replay_fill_field(const RunFile& file, const std::string& path, std::size_t row, FieldKind field,
                       Frame& frame);

} // namespace indentlab

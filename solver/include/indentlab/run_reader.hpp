#pragma once
/// @file run_reader.hpp
/// RunFile and read_run_file: a run file read back (layout in output.hpp).

#include <string>
#include <utility>
#include <vector>

namespace indentlab {

/// Contents of a run file read back (for the GUI's replay and for tests).
struct RunFile {
  std::string scene_json;
  std::string summary_json; ///< text given to finish(); empty if none (partial file)
  bool complete = false;
  long steps_done = 0;
  std::vector<double> x, y;
  std::vector<double> t, X, X_subgrid, P, p;
  std::vector<double> p_dot, t_P; ///< empty in files written before they existed
  int nx = 0;
  std::vector<double> sigma_yy, v, u; ///< t.size() x nx, row-major
  /// Friction runs (empty otherwise, docs/friction.md): the stick zone's edge
  /// per stored step (d, -1: the centre does not stick), and t.size() x nx
  /// rows of the surface shear sigma_xy and each node's state (0 free, 1 stick, 2 slip).
  std::vector<double> stick_edge, sigma_xy, state;
  /// Sliding runs (empty otherwise, docs/sliding.md): per stored step the
  /// punch's axis x_p and the contact's two ends X_left, X_right (d), the
  /// file's /sliding group.
  std::vector<double> slide_x_p, slide_left, slide_right;
  /// Sliding friction runs (empty otherwise, docs/friction.md): per stored
  /// step the stick zone's end nodes in x (d; NaN where no node sticks), the
  /// file's /sliding/stick_left, stick_right.
  std::vector<double> slide_stick_left, slide_stick_right;
  std::vector<double> snapshot_t;
  /// Receivers (empty without): positions, predicted arrivals, sample times,
  /// and per field (receiver_fields) receiver_t.size() x r values, row-major.
  std::vector<std::pair<double, double>> receiver_positions;
  std::vector<double> receiver_arrival_p, receiver_arrival_s, receiver_arrival_r;
  std::vector<double> receiver_t;
  std::vector<std::string> receiver_fields;
  std::vector<std::vector<double>> receiver_values;
  std::vector<std::string> snapshot_fields;
  /// A run kept in memory (RunOptions::results) only: per snapshot field (in
  /// snapshot_fields' order) its snapshots, snapshot_t.size() x ny x nx
  /// floats, row-major (x fastest). Empty for a file read back: read_snapshot
  /// reads those from the file.
  std::vector<std::vector<float>> snapshot_values;
  /// What could not be read from a file with complete = 0, one line each:
  /// "surface/v: <the HDF5 error>; its values are NaN". A kill that tears
  /// a metadata write between two pages (a block whose checksum then
  /// fails: docs/engineering/reliability.md) loses the object that block describes;
  /// the rest of the file is read. A lost snapshot field or receiver field
  /// is left out of snapshot_fields / receiver_fields, a lost row series
  /// (but t) or surface dataset is NaN, a lost summary is empty. Empty for a
  /// complete file: any error there refuses the file.
  std::vector<std::string> lost;
  /// Read one snapshot of one field (ny*nx values).
  std::vector<float> read_snapshot(const std::string& path, const std::string& field, int index) const;
};

/// Open a run file. Throws IoError with a clear message if the file is
/// missing, not HDF5, or not an IndentLab run ("foreign file"), or if its
/// root, grid or series/t cannot be read; other objects of a file with
/// complete = 0 that cannot be read are listed in RunFile::lost.
RunFile read_run_file(const std::string& path);

} // namespace indentlab

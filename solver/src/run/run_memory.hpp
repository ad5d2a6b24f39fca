#pragma once
/// @file run_memory.hpp
/// RunMemory (internal to solver/src/run/: RunRecorder's): what a run file
/// holds, kept in a RunFile as the run goes instead of (or beside) the file.

#include <string>
#include <vector>

#include "indentlab/receivers.hpp"
#include "indentlab/run_reader.hpp"

namespace indentlab {

class Simulation;
struct RunSummary;

/// Fills a RunFile with the values RunWriter stores, at the same rows
/// (RunRecorder::record calls both at the same points): what read_run_file
/// would give for the run's file, with the snapshots' values in
/// RunFile::snapshot_values. The RunFile is the caller's (RunOptions::results)
/// and outlives the recorder.
class RunMemory {
public:
  /// The scene, grid, receivers' positions and arrivals and the snapshot
  /// fields' names (empty: no snapshots), taken every snapshot_every steps
  /// (0: none); the arrays' room for the whole run is reserved here, so
  /// that none is copied as it grows.
  RunMemory(RunFile& out, const Simulation& sim, const ReceiverTraces& receivers,
            const std::vector<std::string>& snapshot_names, int snapshot_every);
  /// One stored step: the series, the surface rows, the sliding punch's
  /// axis and contact ends, and with friction (state_row: each node's
  /// state, nx values; null without friction) the stick edge, surface shear
  /// and states, and a sliding punch's stick zone ends.
  void stored_step(const Simulation& sim, const std::vector<double>* state_row);
  /// One snapshot at time t: fields[k] holds ny*nx values of snapshot field k.
  void snapshot(double t, const std::vector<std::vector<float>>& fields);
  /// The receivers' traces (kept every step by the recorder), the summary,
  /// complete and steps_done, as RunWriter::finish writes them.
  void finish(const ReceiverTraces& receivers, const RunSummary& summary);

private:
  /// Room for the series, surface rows and snapshots of sim.steps() steps.
  void reserve(const Simulation& sim, int snapshot_every);
  RunFile& out_;
};

} // namespace indentlab

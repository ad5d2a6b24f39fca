#pragma once
/// @file output.hpp
/// HDF5 run file (one per run) with an XDMF sidecar for ParaView.
///
/// Layout (documented in README.md):
///   /                      attributes: format = "indentlab-run", version = 1,
///                          complete (0/1), steps_done, scene_json (string),
///                          and scene keys flattened ("material.kappa", ...)
///   /scene_json            string dataset, the validated scene
///   /grid/x  [nx]          node abscissae (d), /grid/y [ny] depths (d)
///   /series/t        [n]   time of each stored step (d/c1)
///   /series/X        [n]   contact edge, grid point (d)
///   /series/X_subgrid[n]   contact edge, sub-grid estimate (d)
///   /series/P        [n]   load on the punch (lam+2mu) d
///   /series/p        [n]   punch penetration p(t) (d)
///   /series/p_dot    [n]   punch velocity over the last step (c1)
///   /series/t_P      [n]   time the load P refers to (t - dt for the SBP closure)
///   /surface/sigma_yy [n x nx]  surface histories (time x points), row-major
///   /surface/v        [n x nx]
///   /surface/u        [n x nx]
///   /snapshots/t      [m]
///   /snapshots/<field> [m x ny x nx]  field snapshots, y slowest... x fastest
///   /friction/stick_edge [n], /friction/sigma_xy, state [n x nx]  friction runs only:
///                          the stick zone's edge, the surface shear, 0 free / 1 stick / 2 slip
///   /receivers/positions [r x 2]  receiver (x, y) (d), when the scene has receivers
///   /receivers/arrival_P, arrival_S, arrival_R [r]  predicted arrivals (d/c1)
///   /receivers/t      [m]   time of each sample (every step)
///   /receivers/<field> [m x r]  u, v and output.receiver_fields at the receivers
///   /summary               attributes of the final summary (when complete)
/// All extendible datasets are chunked and grow as the run goes; the file is
/// written to "<path>.partial" and renamed to <path> by finish(). flush()
/// is called periodically so that a killed run leaves a readable partial
/// file whose root attribute complete = 0 and steps_done tell how far it got.
///
/// The run file's parts, each in its own header, all included here:
/// snapshot_codec.hpp (snapshots compressed off the writer's thread),
/// run_writer.hpp (RunWriter), run_reader.hpp (RunFile, read_run_file).

#include "indentlab/run_reader.hpp"
#include "indentlab/run_writer.hpp"
#include "indentlab/snapshot_codec.hpp"

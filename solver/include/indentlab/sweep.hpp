#pragma once
/// @file sweep.hpp
/// Parameter sweeps (docs/sweeps.md): the SPEC, its cases (the
/// product of the axes), the results table (CSV written row by row, and
/// HDF5), and the executor (a thread pool; or one chunk of a Slurm job array).
///
/// SPEC (JSON):
///   {"name": "wedge-V",                          optional, informational
///    "base": {"preset": "fig2"} | {scene object}, optional, default fig2
///    "set":  {"material.kappa": 0.27, ...},       optional fixed dotted overrides
///    "axes": {"motion.V": [0.01, 0.02],            dotted key -> list of values, or
///             "material.kappa": {"from": 0.2, "to": 0.4, "steps": 5, "scale": "linear"}},
///    "accuracy": 0.001}                           optional relative target on alpha
/// Axes form their product in document order, the first axis slowest.
///
/// Table columns: case, every swept key by its dotted name, contact_speed,
/// contact_speed_reference, contact_speed_error, regime, load, dx, steps,
/// wall_seconds, status (ok|failed|refused), message.
///
/// Durability: results.csv is created with its header by write-new-file +
/// fsync + rename; each finished case is appended with one write() of the
/// whole line followed by fsync(). A torn last line (no final newline; power
/// loss) is dropped on --resume. The final table (sorted by case) replaces
/// the file by write-new-file + fsync + rename.

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "indentlab/scene.hpp"

namespace indentlab {

/// One swept key and its values (JSON numbers, strings or booleans).
struct SweepAxis {
  std::string key;
  std::vector<nlohmann::json> values;
  bool numeric() const; ///< every value is a number
};

/// A parsed, checked SPEC.
struct SweepSpec {
  std::string name;
  nlohmann::ordered_json document; ///< the SPEC as given (normalised on save)
  Scene base;                      ///< base scene with `set` applied (not range-checked)
  std::vector<SweepAxis> axes;
  std::optional<double> accuracy;
  /// Number of cases (product of the axis lengths).
  long case_count() const;
};

/// Parse and check a SPEC. Throws InputError naming the key ("axes.motion.V.steps",
/// "set.grid.dx", "base.material.kappa", "accuracy"). Range checks of the
/// cases' scenes are not done here: a case outside the ranges becomes a
/// `refused` row.
SweepSpec sweep_spec_from_json_text(const std::string& text, const std::string& source = "SPEC");
/// Read a SPEC file; InputError("SPEC", ...) when unreadable.
SweepSpec sweep_spec_from_file(const std::string& path);
/// The text of DIR/sweep.json for this spec (its document, indented, with a
/// final newline). --resume accepts a directory only when its sweep.json is
/// exactly this text.
std::string sweep_spec_text(const SweepSpec& spec);

/// One case: its index (0-based, row order), its axis values, its scene
/// (accuracy rule applied when the spec has one). `refusal` is set when the
/// scene does not pass validate() or the accuracy rule (the row's message).
struct SweepCase {
  long index = 0;
  std::vector<nlohmann::json> values;
  Scene scene;
  std::string refusal;
  /// The accuracy rule's caveat and its choice of precision (and why),
  /// written as the message of an ok row.
  std::string note;
};

/// The spec fixes the precision ("set" or an axis has scheme.precision): an
/// accuracy target then keeps it; otherwise each case's precision is chosen
/// with its grid (precision_choice.hpp).
bool sweep_sets_precision(const SweepSpec& spec);

/// Case `index` of the product (first axis slowest).
SweepCase sweep_case(const SweepSpec& spec, long index);

/// One row of the results table.
struct SweepRow {
  long case_index = 0;
  std::vector<std::string> values; ///< axis values as written in the CSV
  std::optional<double> contact_speed, contact_speed_reference, contact_speed_error, load, dx;
  std::optional<long> steps;
  double wall_seconds = 0;
  std::string regime, status, message;
  /// A sweep of sliding punches (sweep_slides): the regime of U against cR,
  /// c2, c1 (docs/sliding.md), "" for a case that did not run; unset otherwise.
  std::optional<std::string> sliding_regime;
};

/// The sweep's punches slide (its base scene has motion.U, or an axis sets it):
/// its table gains the column sliding_regime after regime.
bool sweep_slides(const SweepSpec& spec);

/// The header line fields for a spec.
std::vector<std::string> sweep_columns(const SweepSpec& spec);
/// One CSV line (with the final newline), fields quoted where needed.
std::string sweep_csv_line(const SweepRow& row);
/// Parse a table file. Returns its complete rows; a torn last line (no final
/// newline) is not returned and `torn` is set. Throws IoError when the header
/// does not match `columns` or a complete line is malformed (naming the line).
std::vector<SweepRow> read_sweep_csv(const std::string& path, const std::vector<std::string>& columns,
                                     bool* torn = nullptr);
/// Replace `path` by a table of `rows` (sorted by case) through
/// write-new-file + fsync + rename + fsync of the directory.
void write_sweep_csv(const std::string& path, const std::vector<std::string>& columns,
                     std::vector<SweepRow> rows);
/// The same table in HDF5: root attributes format = "indentlab-sweep",
/// version = 1, spec_json, columns (comma-separated); one 1-D dataset per
/// column under /results, named by column, in case order (numbers as
/// float64 with NaN for empty, case and steps as int64 with -1 for empty,
/// text as variable-length UTF-8 strings). Written to a new file and renamed.
void write_sweep_h5(const std::string& path, const SweepSpec& spec, const std::vector<SweepRow>& rows);

/// Run one case (single-threaded unless scene.scheme.threads says otherwise).
/// Never throws for a case's own failure: the row says failed/refused.
/// Returns nullopt when cancelled before the end (no row).
std::optional<SweepRow> run_sweep_case(const SweepSpec& spec, const SweepCase& c,
                                       const std::atomic<bool>* cancel);

struct SweepOptions {
  std::string out_dir;
  int jobs = 0;        ///< parallel cases; 0: hardware threads
  bool resume = false; ///< continue the table in out_dir
  const std::atomic<bool>* cancel = nullptr;
  /// Progress text (one line per finished case: done/total, failures, ETA).
  std::function<void(const std::string&)> progress;
  /// Called (under the table lock) for every row written.
  std::function<void(const SweepRow&)> on_row;
  /// Slurm array task: run chunk `task` of `tasks` (contiguous), into
  /// out_dir/parts/task_<task>.csv; the task that finds every chunk done
  /// merges the parts into out_dir/results.csv. -1: a local sweep.
  int task = -1;
  int tasks = 0;
};

struct SweepOutcome {
  long total = 0;  ///< cases in the sweep (or the chunk)
  long reused = 0; ///< ok rows kept from before (--resume)
  long ran = 0;    ///< cases run now
  long not_ok = 0; ///< rows in the final table that are failed or refused
  bool cancelled = false;
  bool complete = false; ///< results.csv holds a row for every case (sorted), results.h5 written
};

/// Run a sweep. Throws InputError for a bad out_dir or --resume on a
/// different sweep, IoError when the table cannot be written.
SweepOutcome run_sweep(const SweepSpec& spec, const SweepOptions& options);

/// Merge out_dir/results.csv and out_dir/parts/*.csv into the final table
/// (one row per case, ok rows first) and write results.h5. Returns true when
/// every case has a row.
bool finish_sweep(const SweepSpec& spec, const std::string& out_dir, std::vector<SweepRow>* rows = nullptr);

/// Write out_dir/sweep.json and out_dir/sweep.sbatch: a job array of `tasks`
/// tasks, each running its chunk with `program` (absolute path of
/// indentlab-sweep); the last task to finish merges the table. Returns the
/// path of the sbatch file.
std::string emit_slurm(const SweepSpec& spec, const std::string& out_dir, int tasks,
                       const std::string& program);

} // namespace indentlab

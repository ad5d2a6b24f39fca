/// @file run.cpp
/// The sweep executor (a pool of threads, one case each, single-threaded when
/// cases outnumber cores), --resume, the merge of Slurm array parts, and the
/// sbatch file (sweep.hpp).

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include "indentlab/error.hpp"
#include "indentlab/files.hpp"
#include "indentlab/runner.hpp"
#include "indentlab/sweep.hpp"

namespace indentlab {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string value_text(const nlohmann::json& v) {
  return v.is_string() ? v.get<std::string>() : v.dump();
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Write-new-file + fsync + rename (files.hpp; several array tasks may write at once).
void write_file_atomic(const fs::path& path, const std::string& text) {
  write_file_atomically(path.string(), text, PartialName::PerProcess);
}

std::string fmt_seconds(double s) {
  char buf[32];
  if (s < 100)
    std::snprintf(buf, sizeof buf, "%.0f s", s);
  else if (s < 6000)
    std::snprintf(buf, sizeof buf, "%.1f min", s / 60);
  else
    std::snprintf(buf, sizeof buf, "%.1f h", s / 3600);
  return buf;
}

/// Rows of a table file, or none when it does not exist. A torn last line is
/// dropped (and reported through `torn`).
std::vector<SweepRow> rows_of(const fs::path& p, const std::vector<std::string>& columns,
                              bool* torn = nullptr) {
  if (torn) *torn = false;
  std::error_code ec;
  if (!fs::exists(p, ec)) return {};
  return read_sweep_csv(p.string(), columns, torn);
}

std::vector<fs::path> part_files(const fs::path& dir) {
  std::vector<fs::path> parts;
  std::error_code ec;
  const fs::path pd = dir / "parts";
  if (!fs::is_directory(pd, ec)) return parts;
  for (const auto& e : fs::directory_iterator(pd, ec))
    if (e.path().extension() == ".csv") parts.push_back(e.path());
  std::sort(parts.begin(), parts.end());
  return parts;
}

/// One row per case: an ok row wins over a failed/refused one; else the later.
std::map<long, SweepRow> merge_rows(const std::vector<std::vector<SweepRow>>& sources, long case_count) {
  std::map<long, SweepRow> best;
  for (const auto& rows : sources)
    for (const auto& r : rows) {
      if (r.case_index < 0 || r.case_index >= case_count) continue;
      auto it = best.find(r.case_index);
      if (it == best.end() || r.status == "ok" || it->second.status != "ok") best[r.case_index] = r;
    }
  return best;
}

std::string spec_text(const SweepSpec& spec) {
  return sweep_spec_text(spec);
}

/// out_dir exists (created) and holds this sweep's sweep.json.
void prepare_dir(const SweepSpec& spec, const fs::path& dir, bool continuing) {
  std::error_code ec;
  try {
    make_directories(dir.string());
  } catch (const IoError& e) {
    throw InputError("--out", e.what());
  }
  if (::access(dir.c_str(), W_OK) != 0)
    throw InputError("--out", "directory '" + dir.string() + "' is not writable: " + std::strerror(errno));
  const fs::path sj = dir / "sweep.json";
  if (fs::exists(sj, ec)) {
    if (read_text(sj) == spec_text(spec)) return; // already this sweep's (array tasks start together)
    if (continuing)
      throw InputError("--resume",
                       "'" + dir.string() +
                           "' holds a different sweep (its sweep.json differs from this SPEC); use "
                           "another --out");
  }
  write_file_atomic(sj, spec_text(spec));
}

/// True for the temporary names this program writes through: "NAME.partial"
/// (files.hpp) and "NAME.new.PID" (write_file_atomic, the table writers).
bool is_temporary_name(const std::string& name) {
  const std::string partial = ".partial";
  if (name.size() > partial.size() &&
      name.compare(name.size() - partial.size(), partial.size(), partial) == 0)
    return true;
  const auto pos = name.rfind(".new.");
  if (pos == std::string::npos || pos == 0 || pos + 5 == name.size()) return false;
  return std::all_of(name.begin() + static_cast<std::ptrdiff_t>(pos + 5), name.end(),
                     [](char c) { return c >= '0' && c <= '9'; });
}

/// --resume: removes what a killed run left half-written in the sweep's own
/// folder (regime_map.png.partial, results.h5.partial, results.csv.new.PID,
/// ...). Only regular files directly in `dir` (not parts/, where Slurm tasks
/// may still be writing); a symbolic link or anything else of that name is
/// left alone. Returns the names removed.
std::vector<std::string> remove_stray_partials(const fs::path& dir) {
  std::vector<std::string> removed;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (!is_temporary_name(name)) continue;
    std::error_code sec;
    if (!it->is_regular_file(sec) || it->is_symlink(sec)) continue;
    if (::unlink(it->path().c_str()) == 0) removed.push_back(name);
  }
  return removed;
}

} // namespace

std::string sweep_spec_text(const SweepSpec& spec) {
  return spec.document.dump(2) + "\n";
}

std::optional<SweepRow> run_sweep_case(const SweepSpec& spec, const SweepCase& c,
                                       const std::atomic<bool>* cancel) {
  SweepRow r;
  r.case_index = c.index;
  for (const auto& v : c.values)
    r.values.push_back(value_text(v));
  if (sweep_slides(spec)) r.sliding_regime = "";
  if (!c.refusal.empty()) {
    r.status = "refused";
    r.message = c.refusal;
    return r;
  }
  const auto start = Clock::now();
  try {
    // A case reads nothing but the summary (edge, load and their fits from
    // every step's surface): no fields between steps, so the run advances
    // blocked (temporal blocking, docs/engineering/performance.md) with the same result
    // as step by step (TimeBlocking.SweepCaseBlockedEqualsStepByStep).
    RunOptions o;
    o.cancel = cancel;
    o.fields_every = 0;
    const RunSummary s = run_scene(c.scene, o);
    r.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
    if (!s.complete) return std::nullopt;
    r.dx = s.dx;
    r.steps = s.steps;
    r.regime = s.regime;
    if (r.sliding_regime) r.sliding_regime = s.sliding_regime;
    if (std::isfinite(s.load)) r.load = s.load;
    if (std::isfinite(s.contact_speed)) r.contact_speed = s.contact_speed;
    r.contact_speed_reference = s.contact_speed_reference;
    if (r.contact_speed && r.contact_speed_reference)
      r.contact_speed_error = (*r.contact_speed - *r.contact_speed_reference) / *r.contact_speed_reference;
    if (!r.contact_speed || !r.load) {
      r.status = "failed";
      r.message = "the run gave no finite contact-edge speed or load";
    } else {
      r.status = "ok";
      r.message = c.note;
    }
  } catch (const InputError& e) {
    r.status = "refused";
    r.message = e.what();
  } catch (const std::exception& e) {
    r.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
    r.status = "failed";
    r.message = e.what();
  }
  return r;
}

bool finish_sweep(const SweepSpec& spec, const std::string& out_dir, std::vector<SweepRow>* out_rows) {
  const fs::path dir(out_dir);
  const auto columns = sweep_columns(spec);
  std::vector<std::vector<SweepRow>> sources{rows_of(dir / "results.csv", columns)};
  for (const auto& p : part_files(dir))
    sources.push_back(rows_of(p, columns));
  const auto best = merge_rows(sources, spec.case_count());
  std::vector<SweepRow> rows;
  for (const auto& [k, r] : best)
    rows.push_back(r);
  write_sweep_csv((dir / "results.csv").string(), columns, rows);
  write_sweep_h5((dir / "results.h5").string(), spec, rows);
  const bool complete = static_cast<long>(rows.size()) == spec.case_count();
  if (out_rows) *out_rows = std::move(rows);
  return complete;
}

namespace {

/// The part of a sweep this process runs: cases [first, last) into `table`
/// (DIR/results.csv, or a Slurm task's DIR/parts/task_K.csv).
struct SweepPart {
  fs::path dir, table;
  bool task_mode = false;
  long first = 0, last = 0;
};

/// Refuses what --task, --out and --resume cannot do, prepares DIR, and
/// chooses the cases this process runs.
SweepPart prepare_part(const SweepSpec& spec, const SweepOptions& options) {
  SweepPart part;
  part.dir = options.out_dir;
  part.task_mode = options.task >= 0;
  const fs::path& dir = part.dir;
  const bool task_mode = part.task_mode;
  if (task_mode && !(options.tasks >= 1 && options.task < options.tasks))
    throw InputError("--task", "--task " + std::to_string(options.task) +
                                   ": allowed range [0, --tasks - 1 = " + std::to_string(options.tasks - 1) +
                                   "]");
  std::error_code ec;
  if (!task_mode && !options.resume && fs::exists(dir / "results.csv", ec))
    throw InputError("--out", "'" + (dir / "results.csv").string() +
                                  "' exists; add --resume to continue that sweep, or choose another --out");
  if (!task_mode && !options.resume && !part_files(dir).empty())
    throw InputError("--out",
                     "'" + (dir / "parts").string() +
                         "' holds rows of a Slurm run; add --resume to complete it, or choose another --out");
  prepare_dir(spec, dir, options.resume || task_mode);
  if (options.resume && !task_mode) remove_stray_partials(dir);
  const long n = spec.case_count();
  part.last = n;
  if (task_mode) {
    part.first = n * options.task / options.tasks;
    part.last = n * (options.task + 1) / options.tasks;
    make_directories((dir / "parts").string());
  }
  part.table =
      task_mode ? dir / "parts" / ("task_" + std::to_string(options.task) + ".csv") : dir / "results.csv";
  return part;
}

/// What is done already: ok rows are kept; failed, refused and torn ones are
/// dropped from the table (rewritten atomically) and run again. Returns the
/// cases still to run.
std::vector<long> pending_cases(const SweepSpec& spec, const SweepOptions& options, const SweepPart& part,
                                long& reused) {
  const auto columns = sweep_columns(spec);
  std::set<long> done;
  std::vector<std::vector<SweepRow>> sources{rows_of(part.table, columns)};
  if (!part.task_mode && options.resume)
    for (const auto& p : part_files(part.dir))
      sources.push_back(rows_of(p, columns));
  std::vector<SweepRow> keep;
  for (const auto& [k, r] : merge_rows(sources, spec.case_count()))
    if (r.status == "ok" && k >= part.first && k < part.last) {
      keep.push_back(r);
      done.insert(k);
    }
  write_sweep_csv(part.table.string(), columns, keep);
  std::vector<long> pending;
  for (long k = part.first; k < part.last; ++k)
    if (!done.count(k)) pending.push_back(k);
  reused = static_cast<long>(done.size());
  return pending;
}

/// "sweep: 3/10 cases done (2 from before), 0 failed, elapsed 4 s, eta 9 s[; case 5 failed: why]".
std::string progress_line(const SweepOutcome& out, long finished, long failures, long left, double elapsed,
                          const SweepRow& row) {
  std::ostringstream os;
  os << "sweep: " << (out.reused + finished) << "/" << out.total << " cases done";
  if (out.reused) os << " (" << out.reused << " from before)";
  os << ", " << failures << " failed, elapsed " << fmt_seconds(elapsed) << ", eta "
     << fmt_seconds(elapsed / static_cast<double>(finished) * static_cast<double>(left));
  if (row.status != "ok") os << "; case " << row.case_index << " " << row.status << ": " << row.message;
  return os.str();
}

/// Runs the pending cases on a pool of `workers` threads, each row appended
/// to the part's table as it finishes; returns the number of rows written.
/// Rethrows the first error of a worker (an IoError of the table).
long run_pool(const SweepSpec& spec, const SweepOptions& options, const SweepPart& part,
              const std::vector<long>& pending, long workers, int case_threads, const SweepOutcome& out) {
  AppendFile rows_file(part.table, true);
  AppendFile started_log(
      part.dir / (part.task_mode ? "parts/task_" + std::to_string(options.task) + ".started" : "started.log"),
      false);
  std::mutex mutex;
  std::atomic<long> next{0};
  long finished = 0, failures = 0;
  std::exception_ptr error;
  const auto start = Clock::now();
  auto worker = [&] {
    for (;;) {
      if (options.cancel && options.cancel->load()) return;
      const long i = next.fetch_add(1);
      if (i >= static_cast<long>(pending.size())) return;
      try {
        SweepCase c = sweep_case(spec, pending[static_cast<std::size_t>(i)]);
        if (c.scene.scheme.threads == 0) c.scene.scheme.threads = case_threads;
        {
          std::lock_guard<std::mutex> lock(mutex);
          started_log.append("case " + std::to_string(c.index) + "\n");
        }
        const auto row = run_sweep_case(spec, c, options.cancel);
        if (!row) return; // cancelled: no row
        std::lock_guard<std::mutex> lock(mutex);
        rows_file.append(sweep_csv_line(*row));
        ++finished;
        if (row->status != "ok") ++failures;
        if (options.on_row) options.on_row(*row);
        if (options.progress) {
          const double el = std::chrono::duration<double>(Clock::now() - start).count();
          const long left = static_cast<long>(pending.size()) - finished;
          options.progress(progress_line(out, finished, failures, left, el, *row));
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  for (long w = 0; w < workers; ++w)
    pool.emplace_back(worker);
  for (auto& t : pool)
    t.join();
  if (error) std::rethrow_exception(error);
  return finished;
}

/// After the cases: the merged table of a local sweep; a Slurm task marks
/// itself done, and the last one to finish merges (under a lock). Returns
/// the rows of the table (or of the task's part when others still run).
std::vector<SweepRow> finish_part(const SweepSpec& spec, const SweepOptions& options, const SweepPart& part,
                                  SweepOutcome& out) {
  std::vector<SweepRow> rows;
  const fs::path& dir = part.dir;
  if (!part.task_mode) {
    out.complete = finish_sweep(spec, dir.string(), &rows);
    return rows;
  }
  write_file_atomic(dir / "parts" / ("task_" + std::to_string(options.task) + ".done"), "done\n");
  std::error_code ec;
  bool all = true;
  for (int k = 0; k < options.tasks; ++k)
    all = all && fs::exists(dir / "parts" / ("task_" + std::to_string(k) + ".done"), ec);
  if (!all) return rows_of(part.table, sweep_columns(spec));
  // The last task(s) to finish: merge under a lock (idempotent).
  const int lock_fd = ::open((dir / "merge.lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd >= 0) ::flock(lock_fd, LOCK_EX);
  try {
    out.complete = finish_sweep(spec, dir.string(), &rows);
  } catch (...) {
    if (lock_fd >= 0) ::close(lock_fd);
    throw;
  }
  if (lock_fd >= 0) ::close(lock_fd);
  return rows;
}

} // namespace

SweepOutcome run_sweep(const SweepSpec& spec, const SweepOptions& options) {
  const SweepPart part = prepare_part(spec, options);
  SweepOutcome out;
  const std::vector<long> pending = pending_cases(spec, options, part, out.reused);
  out.total = part.last - part.first;
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const long jobs = std::max<long>(1, options.jobs > 0 ? options.jobs : static_cast<long>(hw));
  const long workers = std::min<long>(jobs, static_cast<long>(pending.size()));
  // Cases run single-threaded when they outnumber the cores; else the cores
  // are shared among them. A Slurm task has one CPU.
  const int case_threads =
      part.task_mode || static_cast<long>(pending.size()) >= static_cast<long>(hw)
          ? 1
          : std::max(1, static_cast<int>(hw / static_cast<unsigned>(std::max<long>(1, workers))));
  out.ran = run_pool(spec, options, part, pending, workers, case_threads, out);
  out.cancelled = options.cancel && options.cancel->load();
  if (out.cancelled) return out;
  for (const auto& r : finish_part(spec, options, part, out))
    if (r.status != "ok" && (!part.task_mode || (r.case_index >= part.first && r.case_index < part.last)))
      ++out.not_ok;
  return out;
}

std::string emit_slurm(const SweepSpec& spec, const std::string& out_dir, int tasks,
                       const std::string& program) {
  const long n = spec.case_count();
  if (tasks < 1) throw InputError("--tasks", "--tasks " + std::to_string(tasks) + ": allowed range >= 1");
  tasks = static_cast<int>(std::min<long>(tasks, n));
  std::error_code ec;
  const fs::path dir = fs::absolute(out_dir, ec);
  if (dir.string().find_first_of(" \t\n'\"\\$`") != std::string::npos)
    throw InputError("--out", "'" + dir.string() +
                                  "' holds a blank or a shell character, which #SBATCH lines cannot carry");
  prepare_dir(spec, dir, true);
  make_directories((dir / "slurm").string());
  auto q = [](const std::string& s) {
    std::string r = "'";
    for (char c : s)
      r += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return r + "'";
  };
  std::ostringstream sb;
  sb << "#!/bin/bash\n"
     << "#SBATCH --job-name=indentlab-sweep\n"
     << "#SBATCH --array=0-" << tasks - 1 << "\n"
     << "#SBATCH --ntasks=1\n"
     << "#SBATCH --cpus-per-task=1\n"
     << "#SBATCH --chdir=" << dir.string() << "\n"
     << "#SBATCH --output=" << (dir / "slurm" / "task_%a.out").string() << "\n"
     << "# IndentLab sweep" << (spec.name.empty() ? "" : " '" + spec.name + "'") << ": " << n << " cases in "
     << tasks << " array tasks (contiguous chunks), each run single-threaded into\n"
     << "# parts/task_<k>.csv; the last task to finish merges results.csv and results.h5\n"
     << "# (and draws regime_map.png when the program has a renderer). Submit: sbatch "
     << (dir / "sweep.sbatch").string() << "\n"
     << "# If a task failed or was killed, complete the table on any machine with\n"
     << "#   indentlab-sweep " << (dir / "sweep.json").string() << " --out " << dir.string() << " --resume\n"
     << "exec " << q(program) << " " << q((dir / "sweep.json").string()) << " --out " << q(dir.string())
     << " --task \"${SLURM_ARRAY_TASK_ID}\" --tasks " << tasks << " --jobs 1\n";
  const fs::path path = dir / "sweep.sbatch";
  write_file_atomic(path, sb.str());
  fs::permissions(path, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add, ec);
  return path.string();
}

} // namespace indentlab

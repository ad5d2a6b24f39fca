#include "indentlab/gui/run_controller.hpp"

#include "indentlab/files.hpp"
#include "indentlab/gui/frame_buffer.hpp"
#include "indentlab/gui/frame_history.hpp"
#include "indentlab/gui/frame_stock.hpp"
#include "indentlab/gui/redraw_budget.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <utility>

#include <QCoreApplication>
#include <QDir>
#include <QMetaObject>

#include "indentlab/error.hpp"
#include "indentlab/runner.hpp"
#include "indentlab/simulation.hpp"

namespace indentlab::gui {

namespace {

using Clock = std::chrono::steady_clock;

// New frame buffers written ahead while the window waits for Run: the
// frames of the run's first second (the window takes at most
// RedrawBudget::kMaxRunningRate a second), within half the slider's
// history, and no more than the run has steps. On two cores at d/400 no
// core is free once the run goes, and every new buffer the worker filled
// was new memory (docs/engineering/gui.md, "Frames in fresh memory").
std::size_t frames_written_ahead(std::size_t nodes, int steps) {
  const double frame_bytes = static_cast<double>(sizeof(float) * nodes);
  const double n =
      std::min({RedrawBudget::kMaxRunningRate, 0.5 * FrameHistory::kBytes / frame_bytes, steps + 1.0});
  return static_cast<std::size_t>(std::max(0.0, n));
}

std::size_t nodes_of(const Simulation& sim) {
  return static_cast<std::size_t>(sim.nx()) * static_cast<std::size_t>(sim.ny());
}

void remove_quietly(const std::string& path) {
  std::error_code ec;
  std::filesystem::remove(path, ec);
}

} // namespace

const char* to_string(RunState state) {
  switch (state) {
  case RunState::Idle: return "idle";
  case RunState::Running: return "running";
  case RunState::Paused: return "paused";
  case RunState::Finished: return "finished";
  case RunState::Failed: return "failed";
  }
  return "?";
}

RunController::RunController(QObject* parent) : QObject(parent) {
  qRegisterMetaType<indentlab::gui::RunState>();
}

RunController::~RunController() {
  stop();
  remove_recording();
}

void RunController::remove_recording() {
  if (recording_.empty()) return;
  remove_quietly(recording_);
  remove_quietly(recording_ + ".partial");
  std::filesystem::path xdmf(recording_);
  xdmf.replace_extension(".xdmf");
  remove_quietly(xdmf.string());
  recording_.clear();
}

void RunController::start(const Scene& scene, bool paused) {
  stop();
  remove_recording();
  scene_ = scene;
  results_.reset();
  error_.clear();
  const std::uint64_t generation = hand_off_.restart();
  {
    std::lock_guard lock(control_mutex_);
    paused_ = paused;
    step_budget_ = 0;
    republish_ = false;
    committed_ = 0;
  }
  frames_published_.store(0);
  frames_taken_.store(0);
  frames_stocked_.store(0);
  passes_.store(0);
  longest_pass_.store(0);
  recording_ = QDir(QDir::tempPath())
                   .filePath(QStringLiteral("indentlab-gui-%1-%2-%3.h5")
                                 .arg(QCoreApplication::applicationPid())
                                 .arg(reinterpret_cast<quintptr>(this), 0, 16)
                                 .arg(generation))
                   .toStdString();
  state_ = paused ? RunState::Paused : RunState::Running;
  emit stateChanged(state_);
  worker_ = std::thread(&RunController::worker_main, this, scene, recording_, generation);
}

void RunController::pause() {
  if (state_ != RunState::Running) return;
  {
    std::lock_guard lock(control_mutex_);
    paused_ = true;
    step_budget_ = 0;
  }
  control_cv_.notify_all();
  state_ = RunState::Paused;
  emit stateChanged(state_);
}

void RunController::resume() {
  if (state_ != RunState::Paused) return;
  {
    std::lock_guard lock(control_mutex_);
    paused_ = false;
  }
  control_cv_.notify_all();
  state_ = RunState::Running;
  emit stateChanged(state_);
}

int RunController::step(int steps) {
  if (state_ != RunState::Paused || steps <= 0) return -1;
  int target;
  {
    std::lock_guard lock(control_mutex_);
    step_budget_ += steps;
    target = committed_ + step_budget_;
  }
  control_cv_.notify_all();
  return target;
}

void RunController::stop() {
  if (!worker_.joinable()) return;
  {
    std::lock_guard lock(control_mutex_);
    hand_off_.request_cancel();
    steps_at_cancel_ = committed_;
  }
  control_cv_.notify_all();
  worker_.join();
  steps_at_join_ = committed_;
  // A worker that ended on its own has posted Finished/Failed; keep that.
  if (state_ == RunState::Running || state_ == RunState::Paused) {
    state_ = RunState::Idle;
    emit stateChanged(state_);
  }
}

void RunController::setStepsPerFrame(int n) {
  steps_per_frame_.store(n < 1 ? 1 : n);
}

void RunController::setPaced(bool paced) {
  paced_.store(paced);
  control_cv_.notify_all();
}

void RunController::setField(FieldKind field) {
  if (field_.exchange(static_cast<int>(field)) == static_cast<int>(field)) return;
  {
    std::lock_guard lock(control_mutex_);
    republish_ = true;
  }
  control_cv_.notify_all();
}

bool RunController::takeFrame(FramePacket& out) {
  out.t.clear();
  out.X.clear();
  out.X_grid.clear();
  out.p.clear();
  out.P.clear();
  out.t_P.clear();
  out.receiver_t.clear();
  out.receiver_u.clear();
  out.receiver_v.clear();
  const bool taken = hand_off_.take([&out](FramePacket& slot, bool full) {
    if (!full) return;
    std::swap(out.frame, slot.frame);
    std::swap(out.t, slot.t);
    std::swap(out.X, slot.X);
    std::swap(out.X_grid, slot.X_grid);
    std::swap(out.p, slot.p);
    std::swap(out.P, slot.P);
    std::swap(out.t_P, slot.t_P);
    std::swap(out.receiver_t, slot.receiver_t);
    std::swap(out.receiver_u, slot.receiver_u);
    std::swap(out.receiver_v, slot.receiver_v);
    out.steps_per_second = slot.steps_per_second;
    out.cell_updates_per_second = slot.cell_updates_per_second;
    out.total_steps = slot.total_steps;
  });
  if (taken) frames_taken_.fetch_add(1);
  return taken;
}

std::string RunController::recordingPath() const {
  std::error_code ec;
  return !recording_.empty() && std::filesystem::exists(recording_, ec) ? recording_ : std::string();
}

void RunController::saveRun(const std::string& path) {
  if (active()) stop();
  const std::string source = recordingPath();
  if (source.empty()) throw IoError("save run: there is no recorded run to save");
  // Through "<path>.partial" and a rename: a full or read-only place leaves
  // the old file (if any) as it was, and the recording stays for a retry.
  copy_file_atomically(source, path);
}

void RunController::post_state(std::uint64_t generation, RunState state, const QString& message) {
  QMetaObject::invokeMethod(
      this,
      [this, generation, state, message] {
        if (generation != hand_off_.generation()) return; // a run that has been replaced
        if (state == RunState::Idle && state_ != RunState::Running && state_ != RunState::Paused) return;
        const bool changed = state != state_;
        state_ = state;
        if (state == RunState::Failed) {
          error_ = message;
          emit failed(message);
        }
        if (changed) emit stateChanged(state_);
      },
      Qt::QueuedConnection);
}

/// What the worker keeps between its steps (worker_main's run).
struct RunController::WorkerRun {
  WorkerRun(const Scene& scene, const std::string& path)
      : sim(scene),
        // The recording's compressors at idle priority: the solver and the
        // GUI thread come first (docs/engineering/output.md, "Who compresses").
        recorder(sim, path, SnapshotCompression::ApartAtIdlePriority),
        stock(nodes_of(sim), 2, frames_written_ahead(nodes_of(sim), sim.steps())) {
    // Receivers read the field at their nodes every step: a blocked pass
    // samples those nodes at each level (Simulation::set_probes).
    sim.set_probes(recorder.receivers().probes(sim));
    // The GUI thread and the renderer draw on the solver's cores.
    sim.set_cores_shared(true);
  }
  Simulation sim;
  RunRecorder recorder;
  FrameStock stock;                             // new frame buffers, written ahead at idle priority
  Frame frame;                                  // filled, then swapped into the slot
  std::vector<double> t, X, Xg, pen, load, t_P; // per step since the last frame
  double stepping = 0;                          // seconds spent stepping and recording
  double paused = 0;                            // seconds spent paused (waiting for the user)
  int done = 0;                                 // steps done
  std::size_t receivers_sent = 0;               // receiver samples handed over so far
  int since_frame = 0;                          // steps since the last frame
  Clock::time_point last_publish = Clock::now(), next_frame = Clock::now();
};

void RunController::publish(WorkerRun& w) {
  // A frame the history retired comes back with its buffer; while the
  // history grows the buffer is new: one the stock wrote ahead where a core
  // was idle, else one whose pages are mapped in one call rather than a
  // fault a page while the solver's other threads wait.
  if (w.stock.refill(w.frame.values))
    frames_stocked_.fetch_add(1, std::memory_order_relaxed);
  else
    reserve_prefaulted(w.frame.values, w.stock.floats());
  fill_frame(w.sim, field(), w.frame);
  const bool notify = hand_off_.publish([&w](FramePacket& slot) {
    const ReceiverTraces& rec = w.recorder.receivers();
    const std::size_t nr = rec.count();
    if (nr > 0 && rec.t().size() > w.receivers_sent) {
      const auto from = static_cast<long>(w.receivers_sent), to = static_cast<long>(rec.t().size());
      slot.receiver_t.insert(slot.receiver_t.end(), rec.t().begin() + from, rec.t().begin() + to);
      const auto a = from * static_cast<long>(nr), b = to * static_cast<long>(nr);
      slot.receiver_u.insert(slot.receiver_u.end(), rec.values(0).begin() + a, rec.values(0).begin() + b);
      slot.receiver_v.insert(slot.receiver_v.end(), rec.values(1).begin() + a, rec.values(1).begin() + b);
      w.receivers_sent = rec.t().size();
    }
    std::swap(slot.frame, w.frame);
    slot.t.insert(slot.t.end(), w.t.begin(), w.t.end());
    slot.X.insert(slot.X.end(), w.X.begin(), w.X.end());
    slot.X_grid.insert(slot.X_grid.end(), w.Xg.begin(), w.Xg.end());
    slot.p.insert(slot.p.end(), w.pen.begin(), w.pen.end());
    slot.P.insert(slot.P.end(), w.load.begin(), w.load.end());
    slot.t_P.insert(slot.t_P.end(), w.t_P.begin(), w.t_P.end());
    slot.steps_per_second = w.stepping > 0 ? w.done / w.stepping : 0.0;
    slot.cell_updates_per_second = w.stepping > 0 ? w.sim.cell_updates() / w.stepping : 0.0;
    slot.total_steps = w.sim.steps();
  });
  for (auto* v : {&w.t, &w.X, &w.Xg, &w.pen, &w.load, &w.t_P})
    v->clear();
  frames_published_.fetch_add(1);
  if (notify) emit frameReady();
}

int RunController::begin_pass(WorkerRun& w, bool& end_of_budget) {
  std::unique_lock lock(control_mutex_);
  if (paused_ && step_budget_ == 0) {
    if (w.since_frame > 0) { // show where the pause caught the run
      lock.unlock();
      publish(w);
      w.since_frame = 0;
      lock.lock();
    }
    for (;;) {
      const auto wait_from = Clock::now();
      control_cv_.wait(
          lock, [&] { return hand_off_.cancel_requested() || !paused_ || step_budget_ > 0 || republish_; });
      w.paused += std::chrono::duration<double>(Clock::now() - wait_from).count();
      if (!republish_ || hand_off_.cancel_requested()) break;
      republish_ = false;
      lock.unlock();
      publish(w);
      lock.lock();
    }
    w.next_frame = Clock::now();
  }
  if (hand_off_.cancel_requested()) return 0;
  const int n = pass_length(w, paused_ ? step_budget_ : 0);
  if (paused_ && step_budget_ > 0) end_of_budget = (step_budget_ -= n) == 0;
  republish_ = false; // the next frame has the new field anyway
  committed_ = w.sim.step_index() + n;
  return n;
}

int RunController::pass_length(const WorkerRun& w, int budget) const {
  // The engine's one choice of path (Simulation::time_block), then cut so
  // that the pass ends where something reads the fields: a snapshot step of
  // the recording, the step a paced frame is due, the end of a step budget
  // (run_scene cuts its passes the same way). Unpaced frames are taken where
  // a pass ends.
  const int step = w.sim.step_index();
  int n = std::min(w.sim.time_block(), w.sim.steps() - step);
  if (const int every = w.recorder.snapshot_every(); every > 0) n = std::min(n, every - step % every);
  if (paced_.load()) n = std::min(n, steps_per_frame_.load(std::memory_order_relaxed) - w.since_frame);
  if (budget > 0) n = std::min(n, budget);
  return std::max(1, n);
}

void RunController::advance_and_record(WorkerRun& w, int n) {
  auto on_step = [&w] {
    w.recorder.record(w.sim);
    ++w.done;
    w.t.push_back(w.sim.time());
    w.X.push_back(w.sim.edge_subgrid());
    w.Xg.push_back(w.sim.edge_grid());
    w.pen.push_back(w.sim.penetration());
    w.load.push_back(w.sim.load());
    w.t_P.push_back(w.sim.stress_time());
  };
  const auto t0 = Clock::now();
  if (n <= 1) {
    w.sim.step();
    on_step();
  } else {
    w.sim.advance(n, on_step);
  }
  w.stepping += std::chrono::duration<double>(Clock::now() - t0).count();
  passes_.fetch_add(1, std::memory_order_relaxed);
  if (n > longest_pass_.load(std::memory_order_relaxed)) longest_pass_.store(n, std::memory_order_relaxed);
}

void RunController::frame_after_pass(WorkerRun& w, int n, bool end_of_budget) {
  // Unpaced, a frame (fill_frame: the whole field) at most max_unpaced_fps
  // times a second and only once the GUI has taken the last one: the GUI
  // cannot show more, and filling one every step of a small grid cost the
  // solver a good part of its speed (at a fine grid a frame the GUI drops
  // unseen still costs the solver a pass over the whole field).
  static const auto min_unpaced_interval =
      std::chrono::microseconds(static_cast<long>(1e6 / max_unpaced_fps));
  const bool forced = w.sim.finished() || end_of_budget;
  w.since_frame += n;
  const bool due = w.since_frame >= steps_per_frame_.load(std::memory_order_relaxed);
  if (!(forced || (due && (paced_.load() ||
                           (Clock::now() - w.last_publish >= min_unpaced_interval && !hand_off_.full())))))
    return;
  w.last_publish = Clock::now();
  publish(w);
  w.since_frame = 0;
  if (paced_.load() && !end_of_budget && !w.sim.finished()) {
    w.next_frame += std::chrono::microseconds(static_cast<long>(1e6 / max_fps));
    const auto now = Clock::now();
    if (w.next_frame < now) w.next_frame = now;
    std::unique_lock lock(control_mutex_);
    control_cv_.wait_until(lock, w.next_frame,
                           [&] { return hand_off_.cancel_requested() || paused_ || !paced_.load(); });
  }
}

void RunController::worker_main(Scene scene, std::string path, std::uint64_t generation) {
  try {
    WorkerRun w(scene, path);
    const auto start = Clock::now();
    publish(w); // step 0: the half-space at rest
    w.last_publish = Clock::now();
    w.next_frame = Clock::now();
    // The cancel flag is checked once per pass, under the control lock
    // before the pass begins (stop() sets it under the same lock).
    while (!w.sim.finished()) {
      if (hand_off_.cancel_requested()) break;
      bool end_of_budget = false;
      const int n = begin_pass(w, end_of_budget);
      if (n == 0) break;
      advance_and_record(w, n);
      frame_after_pass(w, n, end_of_budget);
    }
    // The run's wall time, as batch's summary has it: from before the first
    // step to after the last, without the time it sat paused (a window
    // starts its runs paused until the user presses Run), so that the
    // summary's rates are the run's.
    const double wall = std::chrono::duration<double>(Clock::now() - start).count() - w.paused;
    RunSummary summary = w.recorder.summary(w.sim, wall);
    w.recorder.finish(summary);
    if (w.sim.finished()) {
      Results results{summary, w.recorder.t(), w.recorder.edge()};
      QMetaObject::invokeMethod(
          this,
          [this, generation, results = std::move(results)]() mutable {
            if (generation != hand_off_.generation()) return; // a run that has been replaced
            results_ = std::move(results);
            emit resultsReady();
          },
          Qt::QueuedConnection);
    }
    post_state(generation, w.sim.finished() ? RunState::Finished : RunState::Idle);
    // Finished: stay, so that a new field can be shown from the final state.
    std::unique_lock lock(control_mutex_);
    while (!hand_off_.cancel_requested()) {
      control_cv_.wait(lock, [&] { return hand_off_.cancel_requested() || republish_; });
      if (hand_off_.cancel_requested()) break;
      republish_ = false;
      lock.unlock();
      publish(w);
      lock.lock();
    }
  } catch (const std::exception& e) {
    post_state(generation, RunState::Failed, QString::fromStdString(e.what()));
  }
}

} // namespace indentlab::gui

#include "indentlab/gui/run_controller.hpp"

#include "indentlab/files.hpp"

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
  error_.clear();
  ++generation_;
  cancel_.store(false);
  {
    std::lock_guard lock(control_mutex_);
    paused_ = paused;
    step_budget_ = 0;
    republish_ = false;
    committed_ = 0;
  }
  {
    std::lock_guard lock(slot_mutex_);
    slot_ = FramePacket{};
    slot_full_ = false;
  }
  notify_pending_.store(false);
  frames_published_.store(0);
  recording_ = QDir(QDir::tempPath())
                   .filePath(QStringLiteral("indentlab-gui-%1-%2-%3.h5")
                                 .arg(QCoreApplication::applicationPid())
                                 .arg(reinterpret_cast<quintptr>(this), 0, 16)
                                 .arg(generation_))
                   .toStdString();
  state_ = paused ? RunState::Paused : RunState::Running;
  emit stateChanged(state_);
  worker_ = std::thread(&RunController::worker_main, this, scene, recording_, generation_);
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
    cancel_.store(true);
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
  notify_pending_.store(false);
  out.t.clear();
  out.X.clear();
  out.X_grid.clear();
  out.p.clear();
  out.P.clear();
  out.t_P.clear();
  out.receiver_t.clear();
  out.receiver_u.clear();
  out.receiver_v.clear();
  std::lock_guard lock(slot_mutex_);
  if (!slot_full_) return false;
  std::swap(out.frame, slot_.frame);
  std::swap(out.t, slot_.t);
  std::swap(out.X, slot_.X);
  std::swap(out.X_grid, slot_.X_grid);
  std::swap(out.p, slot_.p);
  std::swap(out.P, slot_.P);
  std::swap(out.t_P, slot_.t_P);
  std::swap(out.receiver_t, slot_.receiver_t);
  std::swap(out.receiver_u, slot_.receiver_u);
  std::swap(out.receiver_v, slot_.receiver_v);
  out.steps_per_second = slot_.steps_per_second;
  out.cell_updates_per_second = slot_.cell_updates_per_second;
  out.total_steps = slot_.total_steps;
  slot_full_ = false;
  return true;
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
        if (generation != generation_) return; // a run that has been replaced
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

void RunController::worker_main(Scene scene, std::string path, std::uint64_t generation) {
  try {
    Simulation sim(scene);
    RunRecorder recorder(sim, path);
    Frame frame;
    std::vector<double> t, X, Xg, pen, load, t_load;
    double stepping = 0; // seconds spent stepping and recording
    int done = 0;
    const auto start = Clock::now();

    std::size_t receivers_sent = 0; // receiver samples handed over so far
    auto publish = [&] {
      fill_frame(sim, field(), frame);
      {
        std::lock_guard lock(slot_mutex_);
        const ReceiverTraces& rec = recorder.receivers();
        const std::size_t nr = rec.count();
        if (nr > 0 && rec.t().size() > receivers_sent) {
          const auto from = static_cast<long>(receivers_sent), to = static_cast<long>(rec.t().size());
          slot_.receiver_t.insert(slot_.receiver_t.end(), rec.t().begin() + from, rec.t().begin() + to);
          const auto a = from * static_cast<long>(nr), b = to * static_cast<long>(nr);
          slot_.receiver_u.insert(slot_.receiver_u.end(), rec.values(0).begin() + a,
                                  rec.values(0).begin() + b);
          slot_.receiver_v.insert(slot_.receiver_v.end(), rec.values(1).begin() + a,
                                  rec.values(1).begin() + b);
          receivers_sent = rec.t().size();
        }
        std::swap(slot_.frame, frame);
        slot_.t.insert(slot_.t.end(), t.begin(), t.end());
        slot_.X.insert(slot_.X.end(), X.begin(), X.end());
        slot_.X_grid.insert(slot_.X_grid.end(), Xg.begin(), Xg.end());
        slot_.p.insert(slot_.p.end(), pen.begin(), pen.end());
        slot_.P.insert(slot_.P.end(), load.begin(), load.end());
        slot_.t_P.insert(slot_.t_P.end(), t_load.begin(), t_load.end());
        slot_.steps_per_second = stepping > 0 ? done / stepping : 0.0;
        slot_.cell_updates_per_second = stepping > 0 ? sim.cell_updates() / stepping : 0.0;
        slot_.total_steps = sim.steps();
        slot_full_ = true;
      }
      for (auto* v : {&t, &X, &Xg, &pen, &load, &t_load})
        v->clear();
      frames_published_.fetch_add(1);
      if (!notify_pending_.exchange(true)) emit frameReady();
    };

    publish(); // step 0: the half-space at rest
    const auto min_unpaced_interval = std::chrono::microseconds(static_cast<long>(1e6 / max_unpaced_fps));
    auto last_publish = Clock::now();
    auto next_frame = Clock::now();
    int since_frame = 0;
    while (!sim.finished()) {
      if (cancel_.load(std::memory_order_relaxed)) break;
      bool end_of_budget = false;
      {
        std::unique_lock lock(control_mutex_);
        if (paused_ && step_budget_ == 0) {
          if (since_frame > 0) { // show where the pause caught the run
            lock.unlock();
            publish();
            since_frame = 0;
            lock.lock();
          }
          for (;;) {
            control_cv_.wait(lock,
                             [&] { return cancel_.load() || !paused_ || step_budget_ > 0 || republish_; });
            if (!republish_ || cancel_.load()) break;
            republish_ = false;
            lock.unlock();
            publish();
            lock.lock();
          }
          next_frame = Clock::now();
        }
        if (cancel_.load()) break;
        if (paused_ && step_budget_ > 0) end_of_budget = --step_budget_ == 0;
        republish_ = false; // the next frame has the new field anyway
        committed_ = sim.step_index() + 1;
      }
      const auto t0 = Clock::now();
      sim.step();
      recorder.record(sim);
      stepping += std::chrono::duration<double>(Clock::now() - t0).count();
      ++done;
      t.push_back(sim.time());
      X.push_back(sim.edge_subgrid());
      Xg.push_back(sim.edge_grid());
      pen.push_back(sim.penetration());
      load.push_back(sim.load());
      t_load.push_back(sim.stress_time());
      // Unpaced, a frame (fill_frame: the whole field) at most max_unpaced_fps
      // times a second and only once the GUI has taken the last one: the GUI
      // cannot show more, and filling one every step of a small grid cost the
      // solver a good part of its speed (at a fine grid a frame the GUI drops
      // unseen still costs the solver a pass over the whole field).
      const bool forced = sim.finished() || end_of_budget;
      const bool due = ++since_frame >= steps_per_frame_.load(std::memory_order_relaxed);
      if (forced || (due && (paced_.load() || (Clock::now() - last_publish >= min_unpaced_interval &&
                                               !slot_full_.load(std::memory_order_relaxed))))) {
        last_publish = Clock::now();
        publish();
        since_frame = 0;
        if (paced_.load() && !end_of_budget && !sim.finished()) {
          next_frame += std::chrono::microseconds(static_cast<long>(1e6 / max_fps));
          const auto now = Clock::now();
          if (next_frame < now) next_frame = now;
          std::unique_lock lock(control_mutex_);
          control_cv_.wait_until(lock, next_frame,
                                 [&] { return cancel_.load() || paused_ || !paced_.load(); });
        }
      }
    }
    const double wall = std::chrono::duration<double>(Clock::now() - start).count();
    RunSummary summary = recorder.summary(sim, wall);
    recorder.finish(summary);
    post_state(generation, sim.finished() ? RunState::Finished : RunState::Idle);
    // Finished: stay, so that a new field can be shown from the final state.
    std::unique_lock lock(control_mutex_);
    while (!cancel_.load()) {
      control_cv_.wait(lock, [&] { return cancel_.load() || republish_; });
      if (cancel_.load()) break;
      republish_ = false;
      lock.unlock();
      publish();
      lock.lock();
    }
  } catch (const std::exception& e) {
    post_state(generation, RunState::Failed, QString::fromStdString(e.what()));
  }
}

} // namespace indentlab::gui

#pragma once
/// @file run_controller.hpp
/// The run controller (docs/method.md section 5): owns the worker
/// thread that steps an indentlab::Simulation and records the run with an
/// indentlab::RunRecorder (HDF5, the batch runner's format). It steps in
/// passes of the engine's choice (Simulation::time_block: one step, or
/// several in one blocked pass), as indentlab-batch does, each pass cut where
/// a snapshot or a paced frame is due. After every N steps (unpaced: at the
/// end of a pass, once the GUI has taken the last frame) the worker fills a
/// mutex-guarded latest-frame slot and signals; the
/// GUI swaps the slot out under a short lock (takeFrame) and draws outside it.
/// The worker never waits for the GUI: an untaken frame is overwritten, and
/// at most one frameReady notification is pending at any time (the hand-off
/// is WorkerHandOff, worker_hand_off.hpp, shared with the sweep controller).

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <QObject>
#include <QString>

#include "indentlab/frame.hpp"
#include "indentlab/gui/worker_hand_off.hpp"
#include "indentlab/runner.hpp"
#include "indentlab/scene.hpp"

namespace indentlab::gui {

enum class RunState { Idle, Running, Paused, Finished, Failed };
const char* to_string(RunState state);

/// What the worker hands over: the latest frame, plus the contact-edge
/// samples of every step since the previous packet was taken (so that X(t)
/// is complete even when frames are dropped).
struct FramePacket {
  Frame frame;
  std::vector<double> t, X, X_grid; ///< per step: time, sub-grid edge, grid edge
  /// Per step, as the run file's series (output.hpp): penetration p (d), load
  /// P ((lam+2mu) d) and the time the load refers to, t_P (d/c1).
  std::vector<double> p, P, t_P;
  double steps_per_second = 0; ///< solver throughput (stepping time only)
  double cell_updates_per_second = 0;
  int total_steps = 0; ///< steps of the whole run
  /// Receiver samples since the previous packet (docs/receivers.md): times,
  /// and per time one u and one v per receiver (k * receivers + r).
  std::vector<double> receiver_t, receiver_u, receiver_v;
};

class RunController : public QObject {
  Q_OBJECT
public:
  explicit RunController(QObject* parent = nullptr);
  /// Cancels the run and joins the worker.
  ~RunController() override;
  RunController(const RunController&) = delete;
  RunController& operator=(const RunController&) = delete;

  /// Stop the current run (if any) and start a new one on `scene` (validated
  /// by the caller; an invalid scene ends in Failed with the message).
  /// paused: stop after the initial frame (step 0) and wait for resume/step.
  /// A finished run keeps its worker (idle) until the next start or stop, so
  /// that a change of field can still be computed from the final state.
  void start(const Scene& scene, bool paused = false);
  void pause();
  void resume();
  /// Advance `steps` steps while paused, then publish a frame and pause.
  /// Returns the step index the run will then have reached (before clamping
  /// to the run's length), or -1 if not paused.
  int step(int steps = 1);
  /// Cancel the run and join the worker (state Idle unless it had finished
  /// or failed). Returns within one solver pass (Simulation::time_block() steps).
  void stop();

  RunState state() const { return state_; }
  bool active() const { return state_ == RunState::Running || state_ == RunState::Paused; }
  const Scene& scene() const { return scene_; }
  QString errorMessage() const { return error_; }

  void setStepsPerFrame(int n);
  int stepsPerFrame() const { return steps_per_frame_.load(); }
  /// Paced: at most `max_fps` frames a second (the worker sleeps between
  /// frames); not paced: the solver runs flat out and frames are dropped.
  void setPaced(bool paced);
  bool paced() const { return paced_.load(); }
  static constexpr double max_fps = 30.0;
  /// Not paced: frames are still filled at most this often, and only once the
  /// GUI has taken the last one (the rest of the steps only add their X(t)
  /// samples): a frame the GUI would drop unseen costs the solver a
  /// fill_frame of the whole field.
  static constexpr double max_unpaced_fps = 60.0;
  /// Field the worker computes for the next frames. A paused or finished run
  /// publishes a frame of the new field at once.
  void setField(FieldKind field);
  FieldKind field() const { return static_cast<FieldKind>(field_.load()); }

  /// Swap the latest frame out (short lock). False if nothing new.
  bool takeFrame(FramePacket& out);
  /// Frames published (a field computed and handed over) and frames taken
  /// by the GUI so far in this run (tests, benchmark). Unpaced, a frame is
  /// published only once the GUI has taken the last one (or at the run's end,
  /// a pause or the end of a step budget).
  long framesPublished() const { return frames_published_.load(); }
  long framesTaken() const { return frames_taken_.load(); }
  /// Frames published into a buffer the frame stock had written ahead
  /// (frame_stock.hpp) rather than into new memory (benchmark).
  long framesStocked() const { return frames_stocked_.load(); }
  /// Passes the worker has stepped in this run (each one Simulation::advance
  /// of the engine's steps per pass, or one step), and the longest of them.
  long passes() const { return passes_.load(); }
  int longestPass() const { return longest_pass_.load(); }
  /// Steps the last stop() found begun when it set the cancel flag, and the
  /// steps begun when its worker ended (-1 before any stop() of a running
  /// worker). The worker checks the flag under the same lock before it
  /// begins each pass (and commits the pass's steps then), so the two are
  /// equal: stop() waits for one pass at most.
  int stepsBegunAtCancel() const { return steps_at_cancel_; }
  int stepsBegunAtJoin() const { return steps_at_join_; }

  /// The HDF5 file of the current run (a temporary file, removed with the
  /// run): its path once the recorder has finished it, "" while it is still
  /// being written (as "<path>.partial").
  std::string recordingPath() const;
  /// Write the run to `path` (HDF5). Stops a run still in progress (the
  /// file is then marked incomplete). Throws indentlab::IoError.
  void saveRun(const std::string& path);

  /// A finished run's results: its summary and its edge history (time and
  /// sub-grid X of every step, RunRecorder::t and edge), what a lesson's
  /// claims are checked against (lesson.hpp). Null before the current run
  /// has finished.
  struct Results {
    RunSummary summary;
    std::vector<double> t, X;
  };
  const Results* results() const { return results_ ? &*results_ : nullptr; }

signals:
  void frameReady();
  /// The current run finished and results() holds its results (emitted
  /// before stateChanged(Finished)).
  void resultsReady();
  void stateChanged(indentlab::gui::RunState state);
  void failed(const QString& message);

private:
  // The worker thread: steps the run, records it and publishes frames.
  struct WorkerRun;
  void worker_main(Scene scene, std::string path, std::uint64_t generation);
  /// Fills a frame of the run and hands it over (with the X(t) samples since the last).
  void publish(WorkerRun& w);
  /// Waits while paused (publishing where the pause caught the run or on a
  /// new field); 0 if cancelled, else the steps of the pass about to begin,
  /// which it commits.
  int begin_pass(WorkerRun& w, bool& end_of_budget);
  /// Steps of the next pass: the engine's choice (Simulation::time_block),
  /// ending at the next snapshot step, paced frame or end of `budget` (> 0).
  int pass_length(const WorkerRun& w, int budget) const;
  /// n steps in one pass (Simulation::advance), each recorded.
  void advance_and_record(WorkerRun& w, int n);
  /// After a pass of n steps: publishes a frame when one is due (paced: then
  /// waits for the next frame time).
  void frame_after_pass(WorkerRun& w, int n, bool end_of_budget);
  void post_state(std::uint64_t generation, RunState state, const QString& message = {});
  void remove_recording();

  Scene scene_;
  std::optional<Results> results_;
  RunState state_ = RunState::Idle;
  QString error_;
  std::thread worker_;
  std::string recording_; // final path of the current run's file
  bool recording_complete_ = false;

  std::atomic<int> steps_per_frame_{1};
  std::atomic<bool> paced_{true};
  std::atomic<int> field_{static_cast<int>(FieldKind::SigmaYY)};
  std::atomic<long> frames_published_{0}, frames_taken_{0}, frames_stocked_{0}, passes_{0};
  std::atomic<int> longest_pass_{0};

  // Pause / single step: guarded by control_mutex_.
  std::mutex control_mutex_;
  std::condition_variable control_cv_;
  bool paused_ = false;
  int step_budget_ = 0;
  bool republish_ = false;                        // publish a frame now (new field while waiting)
  int committed_ = 0;                             // steps the worker has done or begun
  int steps_at_cancel_ = -1, steps_at_join_ = -1; // committed_ at the last stop()'s cancel and join

  // The latest-frame slot, its notice, the cancel flag and the run's generation.
  WorkerHandOff<FramePacket> hand_off_;
};

} // namespace indentlab::gui

Q_DECLARE_METATYPE(indentlab::gui::RunState)

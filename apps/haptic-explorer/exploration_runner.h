// SPDX-License-Identifier: MIT
/// @file Runs an exploration in the window: a simulated scenario (recorded as it runs) or a
/// recorded session played back, paced against the wall clock, with pause, stop and speed.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>

#include <filesystem>
#include <memory>
#include <optional>

#include "explore/cloud_editor.h"
#include "explore/live_exploration.h"
#include "record/session_file.h"
#include "sim/simulated_exploration.h"

class QTimer;

namespace hx::gui {

class ExplorationRunner : public QObject {
  Q_OBJECT

 public:
  enum class State { kIdle, kRunning, kPaused, kFinished, kFailed };

  explicit ExplorationRunner(QObject* parent = nullptr);
  ~ExplorationRunner() override;

  /// A simulated exploration of a scenario (a name or a file), recorded into
  /// `session_file` unless it is empty. @throws what the scenario reader and the session
  /// writer throw (naming the file), before anything starts.
  void startScenario(const std::string& scenario, Method method, const std::filesystem::path& session_file);
  /// Live devices (explore::LiveSetup), recorded into `session_file` unless it is empty.
  /// @throws naming the device or file that cannot be opened, before anything starts.
  void startLive(const explore::LiveSetup& setup, const std::filesystem::path& session_file);
  /// A recorded session (simulated or live) through the same pipeline, with the recorded
  /// method unless one is given. @throws FileError naming the file when it is not a readable session.
  void startReplay(const std::filesystem::path& session_file, std::optional<Method> method);
  void pause();
  void resume();
  /// Ends the session here: what was acquired stays, a recording is marked complete.
  void stop();
  /// A live touch routine's prompted touch, skipped (explore::LiveExploration::skipTouch()).
  void skipTouch();

  /// Session seconds per wall-clock second; 0 runs as fast as the machine can.
  void setSpeed(double factor);
  double speed() const { return speed_; }

  State state() const { return state_; }
  bool replaying() const { return playback_ != nullptr; }
  const explore::Exploration* exploration() const { return exploration_.get(); }
  /// The session file being written, or played back; empty for neither.
  const std::filesystem::path& sessionFile() const { return session_file_; }
  /// True when the session is being recorded (not a replay) and can still take edits.
  bool recording() const { return writer_ && !replaying() && state_ != State::kFailed; }
  /// Records an edit of the session's cloud: cloud index i is contact i + 1. Nothing when
  /// not recording(). @throws what the writer throws (a full disk, naming the file).
  void recordEdit(const std::vector<std::size_t>& indices, explore::CloudEdit edit);
  /// What the session played back was recorded with. Only while replaying.
  const record::SessionConfig& playbackConfig() const { return playback_->info().config; }
  /// The session's length when known (the scenario's duration, or the recording's).
  double duration_s() const;

 signals:
  /// After each batch of frames.
  void advanced();
  void finished();
  /// Paused or resumed.
  void stateChanged();
  /// Recording failed (a full disk ...): acquisition stopped, acknowledged contacts intact.
  void failed(const QString& message);

 private:
  void tick();
  void finish(State state);
  /// The session's end: closes it (Exploration::close()), and finishes once any closing touches
  /// it prompts are made.
  void end();
  void begin(std::unique_ptr<explore::Exploration> exploration, std::unique_ptr<record::SessionWriter> writer,
             std::unique_ptr<record::SessionPlayback> playback, const std::filesystem::path& session_file);

  std::unique_ptr<record::SessionWriter> writer_;
  std::unique_ptr<record::SessionPlayback> playback_;
  std::unique_ptr<explore::Exploration> exploration_;
  std::filesystem::path session_file_;
  QTimer* timer_ = nullptr;
  QElapsedTimer wall_;
  double session_at_resume_s_ = 0.0;
  double speed_ = 1.0;
  State state_ = State::kIdle;
  bool closing_started_ = false;  // Exploration::close() called: its closing touches, if any, run
};

}  // namespace hx::gui

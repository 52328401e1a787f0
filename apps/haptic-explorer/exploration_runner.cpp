// SPDX-License-Identifier: MIT
#include "exploration_runner.h"

#include <QTimer>

#include "core/atomic_file.h"
#include "core/version.h"
#include "session/sessions.h"
#include "sim/scenario.h"

namespace hx::gui {

namespace {
// A tick draws once; within it the session steps for at most this long, so the window
// stays responsive even when running as fast as it can.
constexpr int kTickInterval_ms = 15;
constexpr qint64 kStepBudget_ms = 30;
}  // namespace

ExplorationRunner::ExplorationRunner(QObject* parent) : QObject(parent), timer_(new QTimer(this)) {
  connect(timer_, &QTimer::timeout, this, &ExplorationRunner::tick);
}

ExplorationRunner::~ExplorationRunner() {
  // A window closed mid-session leaves a complete recording of what it acquired.
  if (writer_ && state_ != State::kFailed) {
    try {
      writer_->finish();
    } catch (const std::exception&) {
      // Nothing more can be done while closing; the file opens as incomplete, contacts intact.
    }
  }
}

void ExplorationRunner::startScenario(const std::string& scenario_name, Method method,
                                      const std::filesystem::path& session_file) {
  const std::filesystem::path scenario_file = sim::scenarioPath(scenario_name);
  sim::Scenario scenario = sim::readScenario(scenario_file);
  std::unique_ptr<record::SessionWriter> writer;
  if (!session_file.empty()) {
    const record::SessionConfig config =
        session::scenarioSessionConfig(scenario_file, scenario, method, scenario.seed, scenario.duration_s);
    std::filesystem::create_directories(session_file.parent_path());
    writer = std::make_unique<record::SessionWriter>(session_file, config);
  }
  auto exploration =
      std::make_unique<sim::SimulatedExploration>(std::move(scenario), method, std::nullopt, writer.get());
  begin(std::move(exploration), std::move(writer), nullptr, session_file);
}

void ExplorationRunner::startLive(const explore::LiveSetup& setup,
                                  const std::filesystem::path& session_file) {
  std::unique_ptr<record::SessionWriter> writer;
  if (!session_file.empty()) {
    const record::SessionConfig config = session::liveSessionConfig(setup);
    std::filesystem::create_directories(session_file.parent_path());
    writer = std::make_unique<record::SessionWriter>(session_file, config);
  }
  std::unique_ptr<explore::Exploration> exploration;
  try {
    exploration = std::make_unique<explore::LiveExploration>(setup, writer.get());
  } catch (...) {
    // Nothing was recorded: the file of a session that never started is not kept.
    writer.reset();
    std::error_code ignored;
    if (!session_file.empty()) std::filesystem::remove(session_file, ignored);
    throw;
  }
  begin(std::move(exploration), std::move(writer), nullptr, session_file);
}

void ExplorationRunner::startReplay(const std::filesystem::path& session_file, std::optional<Method> method) {
  session::ReplayOptions options;
  options.method = method;
  session::Replay replay = session::openReplay(session_file, options);
  begin(std::move(replay.exploration), nullptr, std::move(replay.playback), session_file);
}

void ExplorationRunner::begin(std::unique_ptr<explore::Exploration> exploration,
                              std::unique_ptr<record::SessionWriter> writer,
                              std::unique_ptr<record::SessionPlayback> playback,
                              const std::filesystem::path& session_file) {
  // Finishes the previous recording, not closed: a new session was asked for.
  if (state_ == State::kRunning || state_ == State::kPaused) finish(State::kFinished);
  exploration_ = std::move(exploration);
  closing_started_ = false;
  writer_ = std::move(writer);
  playback_ = std::move(playback);
  session_file_ = session_file;
  session_at_resume_s_ = 0.0;
  wall_.start();
  state_ = State::kRunning;
  timer_->start(kTickInterval_ms);
}

void ExplorationRunner::recordEdit(const std::vector<std::size_t>& indices, explore::CloudEdit edit) {
  if (!recording()) return;
  std::vector<long long> numbers(indices.begin(), indices.end());
  for (long long& number : numbers) ++number;
  writer_->editContacts(numbers, edit == explore::CloudEdit::kRestore ? record::ContactEdit::kRestore
                                                                      : record::ContactEdit::kDelete);
}

double ExplorationRunner::duration_s() const {
  if (playback_) return playback_->info().duration_s;
  return exploration_ ? exploration_->duration_s() : 0.0;
}

void ExplorationRunner::pause() {
  if (state_ != State::kRunning) return;
  timer_->stop();
  state_ = State::kPaused;
  emit stateChanged();
}

void ExplorationRunner::resume() {
  if (state_ != State::kPaused) return;
  session_at_resume_s_ = exploration_->elapsed_s();
  wall_.restart();
  state_ = State::kRunning;
  timer_->start(kTickInterval_ms);
  emit stateChanged();
}

void ExplorationRunner::stop() {
  if (state_ == State::kRunning || state_ == State::kPaused) end();
}

void ExplorationRunner::end() {
  if (!closing_started_) {
    closing_started_ = true;
    try {
      exploration_->close();  // the simulated operator's closing touches, which move the contacts
    } catch (const std::exception& e) {
      finish(State::kFailed);
      emit failed(QString::fromStdString(e.what()));
      return;
    }
    if (exploration_->closingRunning()) {
      // A live operator's closing touches: the session runs on while they are made.
      if (state_ == State::kPaused) resume();
      emit advanced();
      return;
    }
  }
  finish(State::kFinished);
}

void ExplorationRunner::skipTouch() {
  if (auto* live = dynamic_cast<explore::LiveExploration*>(exploration_.get())) live->skipTouch();
}

void ExplorationRunner::setSpeed(double factor) {
  if (exploration_) session_at_resume_s_ = exploration_->elapsed_s();
  wall_.restart();
  speed_ = factor;
}

void ExplorationRunner::tick() {
  if (!exploration_ || state_ != State::kRunning) return;
  QElapsedTimer budget;
  budget.start();
  const double target_s = session_at_resume_s_ + speed_ * static_cast<double>(wall_.elapsed()) * 1e-3;
  try {
    while ((speed_ <= 0.0 || exploration_->elapsed_s() < target_s) && budget.elapsed() < kStepBudget_ms) {
      if ((closing_started_ && !exploration_->closingRunning()) || !exploration_->step()) {
        emit advanced();
        end();
        return;
      }
    }
  } catch (const std::exception& e) {
    // The recorder stopped acquisition (a full disk, an I/O error); what it acknowledged stays.
    finish(State::kFailed);
    emit advanced();
    emit failed(QString::fromStdString(e.what()));
    return;
  }
  emit advanced();
}

void ExplorationRunner::finish(State state) {
  timer_->stop();
  state_ = state;
  if (writer_ && state == State::kFinished) {
    try {
      writer_->finish();
    } catch (const std::exception& e) {
      state_ = State::kFailed;
      emit failed(QString::fromStdString(e.what()));
      return;
    }
  }
  emit finished();
}

}  // namespace hx::gui

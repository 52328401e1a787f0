// SPDX-License-Identifier: MIT
#include "status_panel.h"

#include <QFileInfo>
#include <QRegularExpression>

#include <algorithm>

#include "exploration_runner.h"
#include "explore/contact_cloud.h"
#include "ui_status_panel.h"

namespace hx::gui {

namespace {

QString stateName(ExplorationRunner::State state) {
  switch (state) {
    case ExplorationRunner::State::kIdle:
      return QObject::tr("idle");
    case ExplorationRunner::State::kRunning:
      return QObject::tr("running");
    case ExplorationRunner::State::kPaused:
      return QObject::tr("paused");
    case ExplorationRunner::State::kFinished:
      return QObject::tr("finished");
    case ExplorationRunner::State::kFailed:
      return QObject::tr("stopped by an error");
  }
  return {};
}
}  // namespace

StatusPanel::StatusPanel(QWidget* parent) : QWidget(parent), ui_(std::make_unique<Ui::StatusPanel>()) {
  ui_->setupUi(this);
  for (QLabel* value : findChildren<QLabel*>(QRegularExpression("^status_"))) {
    rows_[value->objectName().mid(QString("status_").size())] = value;
  }
}

StatusPanel::~StatusPanel() = default;

void StatusPanel::set(const QString& key, const QString& text) { rows_.at(key)->setText(text); }

void StatusPanel::show(const ExplorationRunner& runner, const explore::ContactCloud& cloud,
                       const QString& source) {
  set("source", source);
  set("contacts", tr("%1 shown, %2 deleted").arg(cloud.keptCount()).arg(cloud.size() - cloud.keptCount()));
  const explore::Exploration* exploration = runner.exploration();
  if (exploration == nullptr) {
    for (const char* key : {"glove", "cameras", "tracker", "rejected", "time", "recording", "person"})
      set(key, "-");
    return;
  }
  // Who explores, in simulation: the pipeline has only the model.
  const explore::ExplorationTruth* truth = exploration->truth();
  const bool robot_explores = exploration->robotHand() != nullptr;
  ui_->title_person->setText(robot_explores ? tr("Robot") : tr("Person"));
  ui_->title_glove->setText(robot_explores ? tr("Encoders") : tr("Glove"));
  if (truth && truth->robot) {
    const explore::ExplorationTruth::Robot& robot = *truth->robot;
    set("person", robot.wrist == "band"
                      ? tr("%1, encoders of %2 deg, its band's mount %3 mm and %4 deg from its drawing")
                            .arg(QFileInfo(QString::fromStdString(robot.urdf)).fileName())
                            .arg(robot.encoder_step_deg)
                            .arg(robot.band_mount_offset_mm, 0, 'f', 2)
                            .arg(robot.band_mount_offset_deg, 0, 'f', 2)
                      : tr("%1, encoders of %2 deg, its wrist pose given by the arm")
                            .arg(QFileInfo(QString::fromStdString(robot.urdf)).fileName())
                            .arg(robot.encoder_step_deg));
  } else if (truth) {
    const explore::ExplorationTruth::Person& person = truth->person;
    set("person", person.spec.isIdeal()
                      ? tr("the hand model itself (ideal)")
                      : tr("bones %1 % RMS from the model's, band %2 mm and %3 deg from where it is assumed")
                            .arg(person.bone_scale_rms_pct, 0, 'f', 1)
                            .arg(person.band_offset_mm, 0, 'f', 1)
                            .arg(person.band_offset_deg, 0, 'f', 1));
  } else if (robot_explores) {
    const explore::WristSourceCounters* wrist = exploration->wristStreamCounters();
    set("person", wrist == nullptr
                      ? tr("live: %1, its encoders; the band on its wrist")
                            .arg(QString::fromStdString(exploration->name()))
                      : tr("live: %1; %2 wrist poses from the arm, %3 malformed lines dropped%4")
                            .arg(QString::fromStdString(exploration->name()))
                            .arg(wrist->poses)
                            .arg(wrist->malformed)
                            .arg(wrist->last_problem.empty()
                                     ? QString()
                                     : tr(" (last: %1)").arg(QString::fromStdString(wrist->last_problem))));
  } else {
    set("person", tr("- (live: the operator)"));
  }
  const explore::ExplorationSession& session = exploration->session();
  const explore::SessionCounters& counters = session.counters();
  const double elapsed_s = exploration->elapsed_s();
  const auto rate = [elapsed_s](long long count) {
    return elapsed_s > 0.0 ? static_cast<double>(count) / elapsed_s : 0.0;
  };
  set(
      "glove",
      tr("%1 samples, %2 Hz, %3 flagged")
              .arg(counters.glove_samples)
              .arg(rate(counters.glove_samples), 0, 'f', 1)
              .arg(session.gloveFaults().samples_with_faults) +
          [&] {
            // A live glove's stream: records it could not read, resyncs, reconnections.
            const glove::SourceCounters* stream = exploration->gloveStreamCounters();
            return stream == nullptr
                       ? QString()
                       : tr("; %1 malformed, %2 resyncs, %3 disconnects, %4 refused")
                                 .arg(stream->malformed)
                                 .arg(stream->resyncs)
                                 .arg(stream->disconnects)
                                 .arg(stream->refused) +
                             (stream->last_problem.empty()
                                  ? QString()
                                  : tr(" (last: %1)").arg(QString::fromStdString(stream->last_problem)));
          }());
  const vision::FrameCounters& frames = exploration->frameCounters();
  QString cameras = tr("%1 frames, %2 Hz, %3 lost the band")
                        .arg(counters.frames)
                        .arg(rate(counters.frames), 0, 'f', 1)
                        .arg(counters.frames_lost);
  if (frames.rejected() > 0 || frames.dropped > 0) {
    cameras += tr("; rejected %1 (black %2, saturated %3, wrong size %4, missing %5, out of order %6, "
                  "unsynchronised %7), dropped %8")
                   .arg(frames.rejected())
                   .arg(frames.black)
                   .arg(frames.saturated)
                   .arg(frames.wrong_size)
                   .arg(frames.missing_image)
                   .arg(frames.out_of_order)
                   .arg(frames.unsynchronised)
                   .arg(frames.dropped);
  }
  // The band's colours, once the session learned them in this light.
  const std::vector<vision::ColourChange>& colour_changes = exploration->pipeline().colourChanges();
  const auto learned = std::find_if(
      colour_changes.rbegin(), colour_changes.rend(),
      [](const vision::ColourChange& c) { return c.kind == vision::ColourChange::Kind::kLearned; });
  if (learned != colour_changes.rend()) {
    cameras += tr("; the band's colours learned at %1 s, adapted %2 times since")
                   .arg(learned->time.seconds(), 0, 'f', 1)
                   .arg(std::distance(colour_changes.rbegin(), learned));
  }
  set("cameras", cameras);
  const vision::TrackResult& track = exploration->lastTrack();
  set("tracker", tr("%1, quality %2").arg(vision::statusName(track.status)).arg(track.quality, 0, 'f', 2));
  set("rejected",
      tr("%1: %2 lost band, %3 stale pose, %4 invalid joint")
          .arg(counters.rejected_lost_band + counters.rejected_stale_pose + counters.rejected_invalid_joint)
          .arg(counters.rejected_lost_band)
          .arg(counters.rejected_stale_pose)
          .arg(counters.rejected_invalid_joint));
  set("time", tr("%1 of %2 s, %3")
                  .arg(elapsed_s, 0, 'f', 1)
                  .arg(runner.duration_s(), 0, 'f', 0)
                  .arg(stateName(runner.state())));
  if (runner.sessionFile().empty()) {
    set("recording", tr("not recorded"));
  } else {
    const QString file = QString::fromStdString(runner.sessionFile().string());
    rows_.at("recording")->setToolTip(file);
    set("recording",
        runner.replaying()
            ? tr("replaying %1").arg(QFileInfo(file).fileName())
            : tr("%1, %2 MB")
                  .arg(QFileInfo(file).fileName())
                  .arg(QFileInfo(file + "-wal").size() / 1e6 + QFileInfo(file).size() / 1e6, 0, 'f', 1));
  }
}

}  // namespace hx::gui

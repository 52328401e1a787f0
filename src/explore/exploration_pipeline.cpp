// SPDX-License-Identifier: MIT
#include "explore/exploration_pipeline.h"

#include <string>
#include <utility>

namespace hx::explore {

namespace {

vision::TrackerOptions trackerOptions(const PipelineOptions& options) {
  vision::TrackerOptions tracker;
  tracker.method = options.method;
  if (options.tracker_seed) tracker.seed = *options.tracker_seed;
  return options.soft_blob_centres ? tracker : vision::withLabelledCentres(tracker);
}

SessionOptions sessionOptions(const PipelineOptions& options) {
  SessionOptions session;
  session.method = options.method;
  session.T_world_left = options.T_world_left;
  session.T_band_wrist = options.T_band_wrist;
  session.hand_calibration = options.hand_calibration;
  return session;
}

/// Whether a replayed frame's kept regions hold everything the tracker read of it.
bool keeps(const vision::FrameRead& kept, const vision::FrameRegions& read) {
  const auto inside = [](const cv::Rect& region, const cv::Rect& kept_region) {
    return region.area() == 0 || (region & kept_region) == region;
  };
  return inside(read.left, kept.regions.left) && inside(read.right, kept.regions.right);
}

}  // namespace

ExplorationPipeline::ExplorationPipeline(const hand::HandModel& model,
                                         const glove::GloveCalibration& calibration, vision::BandSpec band,
                                         vision::StereoRig rig, const PipelineOptions& options,
                                         ExplorationRecorder* recorder)
    : options_(options),
      calibration_(calibration),
      band_(std::move(band)),
      rig_(std::move(rig)),
      frame_validator_(cv::Size(rig_.left.width, rig_.left.height)),
      tracker_(band_, rig_, trackerOptions(options_)),
      session_(model, calibration_, sessionOptions(options_)),
      recorder_(recorder) {
  if (options_.learn_band_colours) colour_keeper_.emplace(band_, rig_, options_.band_colours_learned);
}

void ExplorationPipeline::addGloveSample(const glove::GloveSample& sample) {
  if (recorder_) recorder_->gloveSample(sample);
  session_.addGloveSample(sample);
}

std::size_t ExplorationPipeline::addFrame(vision::StereoFrame frame) {
  const std::size_t contacts_before = session_.contacts().size();
  last_frame_ = std::move(frame);
  const vision::FrameFault fault = frame_validator_.validate(last_frame_);
  std::optional<vision::FrameRead> read;  // what a recording must keep to replay the frame
  if (fault == vision::FrameFault::kNone) {
    const auto& [left_levels, right_levels] = frame_validator_.lastLevels();
    read = vision::FrameRead{{}, left_levels, right_levels};
  }
  if (fault == vision::FrameFault::kNone && options_.band_pose_from_truth) {
    last_track_ = vision::TrackResult{};
    last_track_.time = last_frame_.time;
    if (last_frame_.T_left_band_true && last_frame_.band_visible_true.value_or(false)) {
      last_track_.status = vision::TrackingStatus::kTracking;
      last_track_.T_left_band = last_frame_.T_left_band_true;
      last_track_.quality = 1.0;
    } else {
      last_track_.why_lost = "the true band is out of view";
    }
  } else if (fault == vision::FrameFault::kNone) {
    last_track_ = tracker_.track(last_frame_);
    read->regions = tracker_.lastRead();
    if (last_frame_.kept && !keeps(*last_frame_.kept, read->regions))
      frame_validator_.countBeyondKept(last_frame_.index);
  } else {
    last_track_ = vision::TrackResult{};
    last_track_.time = last_frame_.time;
    last_track_.why_lost = std::string("frame rejected: ") + vision::frameFaultName(fault);
  }
  // Recorded once tracked, so that a recording can keep what the tracker read; its contacts
  // count only once the frame is on disk, as before.
  if (recorder_) recorder_->frame(last_frame_, read);
  if (colour_keeper_ && fault == vision::FrameFault::kNone && !options_.band_pose_from_truth) {
    if (std::optional<vision::ColourChange> change =
            colour_keeper_->see(last_frame_, last_track_, read->regions)) {
      tracker_.setColours(change->learned.colours);
      if (recorder_) recorder_->bandColours(*change);
      colour_changes_.push_back(std::move(*change));
    }
  }
  session_.addTrackResult(last_track_);
  if (recorder_) recorder_->contactsAdded(session_.contacts(), contacts_before);
  return contacts_before;
}

std::size_t ExplorationPipeline::addWristPose(Timestamp time, const Transform3& T_world_wrist) {
  const std::size_t contacts_before = session_.contacts().size();
  // No picture, but the session's time moves on with the poses.
  last_frame_ = vision::StereoFrame{};
  last_frame_.time = time;
  last_track_ = vision::TrackResult{};
  last_track_.time = time;
  last_track_.status = vision::TrackingStatus::kTracking;
  last_track_.T_left_band = options_.T_world_left.inverse() * T_world_wrist * options_.T_band_wrist.inverse();
  last_track_.quality = 1.0;
  if (recorder_) recorder_->wristPose({time, T_world_wrist});
  session_.addTrackResult(last_track_);
  if (recorder_) recorder_->contactsAdded(session_.contacts(), contacts_before);
  return contacts_before;
}

}  // namespace hx::explore

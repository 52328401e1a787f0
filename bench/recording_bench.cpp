// SPDX-License-Identifier: MIT
// Recording a session's frames: a frame written and committed (as a live session does, with
// its full sync) for `roi` beside `full` frames, as the share of one core a 30 Hz session spends
// on it; and the image formats compared on the same band regions and whole images: PNG, FFV1
// (a lossless video stream) and the roi frames' own (src/record/frame_codec.h).
#include <benchmark/benchmark.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/data_paths.h"
#include "record/frame_codec.h"
#include "record/session_file.h"
#include "sim/simulated_exploration.h"

namespace {

using hx::record::FrameStorage;

// What the pipeline handed its recorder: each frame with what was read of it.
struct Tape final : hx::explore::ExplorationRecorder {
  void calibrationPoses(const std::vector<hx::glove::PoseRecording>&) override {}
  void calibrationTouches(const std::vector<hx::calibration::Touch>&) override {}
  void closingTouches(const std::vector<hx::calibration::Touch>&) override {}
  void worldOnSheet(const std::string&, const hx::Transform3&) override {}
  void gloveSample(const hx::glove::GloveSample&) override {}
  void frame(const hx::vision::StereoFrame& frame,
             const std::optional<hx::vision::FrameRead>& read) override {
    frames.push_back(frame);
    reads.push_back(read);
  }
  void wristPose(const hx::explore::WristPose&) override {}
  void bandColours(const hx::vision::ColourChange&) override {}
  void contactsAdded(const std::vector<hx::explore::ContactPoint>&, std::size_t) override {}
  std::vector<hx::vision::StereoFrame> frames;
  std::vector<std::optional<hx::vision::FrameRead>> reads;
};

// Ten seconds of the grid at the `lab` profile (30 Hz, noise sd 2.5), calibrated from the
// held poses (the touches would only cost time here).
const Tape& labFrames() {
  static const Tape tape = [] {
    std::string text = hx::readFile(hx::modelFile("scenarios/grid.yaml"));
    const auto replace = [&text](const std::string& from, const std::string& to) {
      const std::size_t at = text.find(from);
      if (at != std::string::npos) text.replace(at, from.size(), to);
    };
    replace("noise: {profile: paper}", "noise: {profile: lab}");
    replace("calibration: {method: touch", "calibration: {method: poses");
    Tape recorded;
    hx::sim::SimulatedExploration exploration(hx::sim::parseScenario(text, "grid at the lab profile"),
                                              hx::Method::kBest, std::nullopt, &recorded);
    while (exploration.elapsed_s() < 10.0 && exploration.step()) {
    }
    return recorded;
  }();
  return tape;
}

const std::filesystem::path& benchFolder() {
  static const std::filesystem::path folder = [] {
    std::filesystem::path made = std::filesystem::temp_directory_path() / "hx-bench-recording";
    std::filesystem::remove_all(made);
    std::filesystem::create_directories(made);
    return made;
  }();
  return folder;
}

// One frame written and committed per iteration, the tape played round and round with its
// times moved on so that roi's whole frame each second comes as it would.
void recordFrames(benchmark::State& state, FrameStorage frames) {
  const Tape& tape = labFrames();
  hx::record::SessionConfig config;
  config.scenario_name = "grid";
  config.tool_version = "bench";
  config.frames = frames;
  const std::filesystem::path file =
      benchFolder() / (std::string(hx::record::frameStorageName(frames)) + ".hxs");
  std::filesystem::remove(file);
  const std::vector<hx::explore::ContactPoint> no_contacts;
  {
    hx::record::SessionWriter writer(file, config);
    const hx::Duration lap =
        tape.frames.back().time - tape.frames.front().time + std::chrono::milliseconds(33);
    std::size_t i = 0;
    long long laps = 0;
    for (auto _ : state) {
      hx::vision::StereoFrame frame = tape.frames[i];
      frame.time = frame.time + laps * lap;
      writer.frame(frame, tape.reads[i]);
      writer.contactsAdded(no_contacts, 0);  // the commit, with its sync
      if (++i == tape.frames.size()) {
        i = 0;
        ++laps;
      }
    }
    writer.finish();
  }
  const auto bytes = static_cast<double>(hx::record::readSessionInfo(file).file_bytes);
  state.counters["MB_per_min_30Hz"] = bytes / 1e6 / static_cast<double>(state.iterations()) * 30.0 * 60.0;
  // The share of a core: 30 frames a second times the CPU time of one.
  state.counters["core_share_30Hz"] =
      benchmark::Counter(static_cast<double>(state.iterations()) / 30.0,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  std::filesystem::remove(file);
}

void recordRoiFrames(benchmark::State& state) { recordFrames(state, FrameStorage::kRoi); }
void recordFullFrames(benchmark::State& state) { recordFrames(state, FrameStorage::kFull); }

// The images the formats are compared on: the band regions the tracker read (with roi's
// margin), or whole left images.
std::vector<cv::Mat> images(bool regions) {
  std::vector<cv::Mat> out;
  const Tape& tape = labFrames();
  for (std::size_t i = 0; i < tape.frames.size() && out.size() < 60; ++i) {
    const cv::Mat& left = tape.frames[i].left;
    if (!regions) {
      out.push_back(left);
      continue;
    }
    if (!tape.reads[i] || tape.reads[i]->regions.left.area() == 0) continue;
    const cv::Rect read = tape.reads[i]->regions.left;
    if (read.size() == left.size()) continue;
    const cv::Rect grown = cv::Rect(read.x - 16, read.y - 16, read.width + 32, read.height + 32) &
                           cv::Rect(cv::Point(0, 0), left.size());
    out.push_back(left(grown));
  }
  return out;
}

enum class Format { kPng, kFrameImage, kFfv1 };

void encode(benchmark::State& state, Format format, bool regions) {
  const std::vector<cv::Mat> set = images(regions);
  double raw = 0.0, packed = 0.0;
  std::size_t i = 0;
  std::optional<cv::VideoWriter> video;
  const std::filesystem::path video_file = benchFolder() / "whole.mkv";
  if (format == Format::kFfv1) {
    video.emplace(video_file.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('F', 'F', 'V', '1'), 30.0,
                  set.front().size());
    if (!video->isOpened()) {
      state.SkipWithError("OpenCV cannot write FFV1 here");
      return;
    }
  }
  for (auto _ : state) {
    const cv::Mat& image = set[i++ % set.size()];
    raw += static_cast<double>(image.total() * 3);
    if (format == Format::kFfv1) {
      video->write(image);
    } else if (format == Format::kPng) {
      std::vector<unsigned char> bytes;
      cv::imencode(".png", image, bytes, {cv::IMWRITE_PNG_COMPRESSION, 1});
      packed += static_cast<double>(bytes.size());
    } else {
      packed += static_cast<double>(hx::record::encodeFrameImage(image).size());
    }
  }
  if (video) {
    video->release();
    packed = static_cast<double>(std::filesystem::file_size(video_file));
    std::filesystem::remove(video_file);
  }
  state.counters["size_of_raw"] = raw > 0.0 ? packed / raw : 0.0;
}

void regionAsPng(benchmark::State& state) { encode(state, Format::kPng, true); }
void regionAsFrameImage(benchmark::State& state) { encode(state, Format::kFrameImage, true); }
void wholeAsPng(benchmark::State& state) { encode(state, Format::kPng, false); }
void wholeAsFrameImage(benchmark::State& state) { encode(state, Format::kFrameImage, false); }
void wholeAsFfv1Stream(benchmark::State& state) { encode(state, Format::kFfv1, false); }

BENCHMARK(recordRoiFrames)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(recordFullFrames)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(regionAsPng)->Unit(benchmark::kMillisecond);
BENCHMARK(regionAsFrameImage)->Unit(benchmark::kMillisecond);
BENCHMARK(wholeAsPng)->Unit(benchmark::kMillisecond);
BENCHMARK(wholeAsFrameImage)->Unit(benchmark::kMillisecond);
BENCHMARK(wholeAsFfv1Stream)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

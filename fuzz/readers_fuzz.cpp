// SPDX-License-Identifier: MIT
// One libFuzzer target per file reader: HX_FUZZ_READER names it (fuzz/CMakeLists.txt).
#include <exception>

#include "calibration/hand_calibration_file.h"
#include "core/data_paths.h"
#include "fuzz_input.h"
#include "glove/calibration.h"
#include "glove/glove_profile.h"
#include "hand/hand_sidecar.h"
#include "hand/human_hand.h"
#include "inventor/coin.h"
#include "inventor/hand_graph.h"
#include "io/point_cloud_io.h"
#include "record/session_file.h"
#include "sim/scenario.h"
#include "vision/band_spec.h"
#include "vision/calibration_sheet.h"
#include "vision/image_files.h"
#include "vision/stereo_rig.h"

namespace {

const hx::hand::HumanHand& hand() {
  static const hx::hand::HumanHand human = hx::hand::makeHumanHand({});
  return human;
}

const hx::glove::GloveProfile& profile() {
  static const hx::glove::GloveProfile paper =
      hx::glove::readGloveProfile(hx::glove::gloveProfilePath("paper-23"), hand().model);
  return paper;
}

void read(const std::uint8_t* data, std::size_t size) {
  using hx::fuzz::inputFile;
  const std::string reader = HX_FUZZ_READER;
  if (reader == "ply" || reader == "pcd") {
    hx::io::readPointCloud(inputFile(data, size, "." + reader));
  } else if (reader == "scenario") {
    hx::sim::readScenario(inputFile(data, size, ".yaml"));
  } else if (reader == "band-spec") {
    hx::vision::readBandSpec(inputFile(data, size, ".yaml"));
  } else if (reader == "calibration-sheet") {
    hx::vision::readCalibrationSheet(inputFile(data, size, ".yaml"));
  } else if (reader == "stereo-calibration") {
    hx::vision::readStereoCalibration(inputFile(data, size, ".yaml"));
  } else if (reader == "ros-camera-info") {
    hx::vision::readRosCameraInfo(inputFile(data, size, ".yaml"));
  } else if (reader == "glove-profile") {
    hx::glove::readGloveProfile(inputFile(data, size, ".yaml"), hand().model);
  } else if (reader == "glove-calibration") {
    hx::glove::readCalibration(inputFile(data, size, ".yaml"), profile());
  } else if (reader == "hand-calibration") {
    hx::calibration::readHandCalibration(inputFile(data, size, ".yaml"), profile(), hand().model);
  } else if (reader == "hand-sidecar") {
    hx::hand::readHandSidecar(inputFile(data, size, ".joints.yaml"));
  } else if (reader == "inventor") {
    // Coin's own parser (a system library, not instrumented: a crash inside it still stops
    // the run), then ours, which reads the hand model out of the graph.
    const auto root =
        hx::inventor::readInventorText(std::string(reinterpret_cast<const char*>(data), size), "fuzz.iv");
    static const hx::hand::HandSidecar sidecar =
        hx::hand::readHandSidecar(hx::modelFile("hand/hand.joints.yaml"));
    hx::inventor::handModelFromGraph(root.get(), sidecar, "fuzz.iv");
  } else if (reader == "image-list") {
    hx::vision::findImages(inputFile(data, size, ".txt").string());
  } else if (reader == "session") {
    const std::filesystem::path file = inputFile(data, size, ".hxs");
    for (const char* journal : {"-wal", "-shm", "-journal"}) std::filesystem::remove(file.string() + journal);
    hx::record::readSessionInfo(file);
    hx::record::readContacts(file);
    hx::record::SessionPlayback playback(file);
    playback.calibrationPoses();
    playback.calibrationTouches();
    while (playback.next()) {
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    read(data, size);
  } catch (const std::exception&) {
    // A clear error is the right answer to bad input.
  }
  return 0;
}

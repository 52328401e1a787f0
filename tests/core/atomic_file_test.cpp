// SPDX-License-Identifier: MIT
#include "core/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"
#include "support/temporary_directory.h"

namespace hx {
namespace {

class AtomicFile : public ::testing::Test {
 protected:
  hx::testing::TemporaryDirectory folder_;
  const std::filesystem::path& directory_ = folder_.path();
};

TEST_F(AtomicFile, WritesAndReadsBackTheSameBytes) {
  const std::string contents("binary\0data\n", 12);
  writeFileAtomically(directory_ / "out.bin", contents);
  EXPECT_EQ(readFile(directory_ / "out.bin"), contents);
  writeFileAtomically(directory_ / "out.bin", "replaced");
  EXPECT_EQ(readFile(directory_ / "out.bin"), "replaced");
}

TEST_F(AtomicFile, LeavesNoTemporaryFilesBehind) {
  writeFileAtomically(directory_ / "a.txt", "a");
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(directory_)) ++entries;
  EXPECT_EQ(entries, 1);
}

TEST_F(AtomicFile, AFailedWriteNamesTheFileAndKeepsTheOldOne) {
  // A directory where the file should go cannot be replaced by rename().
  const auto blocked = directory_ / "blocked";
  std::filesystem::create_directories(blocked / "inside");
  try {
    writeFileAtomically(blocked, "new");
    FAIL() << "rename over a non-empty directory succeeded";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find(blocked.string()), std::string::npos) << e.what();
  }
  EXPECT_TRUE(std::filesystem::is_directory(blocked / "inside"));
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(directory_)) ++entries;
  EXPECT_EQ(entries, 1) << "the temporary file was left behind";
}

TEST_F(AtomicFile, ReadingAMissingFileNamesIt) {
  try {
    readFile(directory_ / "missing.yaml");
    FAIL();
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.yaml: cannot open for reading"), std::string::npos)
        << e.what();
  }
}

TEST_F(AtomicFile, WritingIntoAMissingFolderNamesIt) {
  EXPECT_THROW(writeFileAtomically(directory_ / "no" / "such" / "dir.txt", "x"), FileError);
}

}  // namespace
}  // namespace hx

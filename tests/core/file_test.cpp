#include "psd/core/file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "psd/core/error.hpp"
#include "test_util.hpp"

namespace psd {

TEST(SafeFileStem, LabelsCannotLeaveTheOutputFolder) {
  // a mode label becomes part of an output file name (progress_infogail_<label>.csv)
  EXPECT_EQ(safe_file_stem("../x"), "___x");
  EXPECT_EQ(safe_file_stem("/etc/passwd"), "_etc_passwd");
  EXPECT_EQ(safe_file_stem(".hidden"), "_hidden");
  EXPECT_EQ(safe_file_stem("red-target_2"), "red-target_2");
  EXPECT_EQ(safe_file_stem(""), "_");
  EXPECT_EQ(safe_file_stem("a b\tc"), "a_b_c");
}

TEST(WriteFileAtomic, AWriteThatFailsHalfWayLeavesThePreviousFileIntact) {
  const auto dir = std::filesystem::temp_directory_path() / ("psd_atomic_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "checkpoint.json").string();
  const std::string good(10000, 'a'), next(10000, 'b');
  write_file_atomic(path, good);
  {
    const test::FileSizeLimit limit(4096);  // the new content stops after 4 KiB
    try {
      write_file_atomic(path, next);
      ADD_FAILURE() << "a write past the file size limit succeeded";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("write failed"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(read_file(path), good) << "the previous file was damaged";
  // no temporary file is left behind
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) entries += e.path().filename() != "checkpoint.json";
  EXPECT_EQ(entries, 0);
  // and with the limit gone the next write replaces the file whole
  write_file_atomic(path, next);
  EXPECT_EQ(read_file(path), next);
  std::filesystem::remove_all(dir);
}

TEST(WriteFileAtomic, AMissingFolderIsAnInputErrorNamingThePath) {
  EXPECT_THROW(write_file_atomic("/nonexistent-psd-folder/x.csv", "x"), InputError);
}

}  // namespace psd

#include "psd/core/file.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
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
    } catch (const OutputError& e) {  // not the user's input: the CLI's exit status 3
      EXPECT_EQ(e.file(), path);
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

TEST(WriteFileAtomic, AMissingFolderIsAnOutputErrorNamingThePath) {
  try {
    write_file_atomic("/nonexistent-psd-folder/x.csv", "x");
    ADD_FAILURE() << "a write into a missing folder succeeded";
  } catch (const OutputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent-psd-folder/x.csv");
  }
}

TEST(WriteFileAtomic, RemovesTheTemporaryFileOfAKilledWrite) {
  const auto dir = std::filesystem::temp_directory_path() / ("psd_stale_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "table.csv").string();
  // a child process that exits at once: its pid then runs no process, as a write killed half way leaves it
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ::waitpid(child, nullptr, 0);
  const std::string stale = path + ".tmp." + std::to_string(child);
  const std::string live = path + ".tmp." + std::to_string(::getppid());  // a running process's: a concurrent write
  const std::string other = (dir / "other.csv.tmp.1").string();           // another file's
  for (const auto& p : {stale, live, other}) std::ofstream(p) << "half";
  write_file_atomic(path, "whole");
  EXPECT_FALSE(std::filesystem::exists(stale));
  EXPECT_TRUE(std::filesystem::exists(live));
  EXPECT_TRUE(std::filesystem::exists(other));
  EXPECT_EQ(read_file(path), "whole");
  // a bare file name is in the working folder
  EXPECT_EQ(path_in("", "demos.csv"), "demos.csv");
  EXPECT_EQ(path_in("data", "demos.csv"), "data/demos.csv");
  std::filesystem::remove_all(dir);
}

}  // namespace psd

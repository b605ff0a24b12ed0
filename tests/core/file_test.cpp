#include "psd/core/file.hpp"

#include <gtest/gtest.h>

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

}  // namespace psd

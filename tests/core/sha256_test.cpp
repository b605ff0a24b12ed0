#include "psd/core/sha256.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "psd/core/error.hpp"
#include "psd/core/version.hpp"

namespace psd {

// The test vectors of FIPS 180-4's examples (NIST CSRC, "SHA256.pdf") and
// the empty message.
TEST(Sha256, KnownDigests) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, PiecesGiveTheDigestOfTheWhole) {
  // every split point around the 55 / 56 / 64 byte padding boundaries
  std::string text;
  for (int i = 0; i < 200; ++i) text += static_cast<char>('a' + i % 26);
  for (std::size_t n : {0u, 1u, 55u, 56u, 57u, 63u, 64u, 65u, 119u, 120u, 128u, 200u}) {
    const std::string whole = sha256_hex(std::string_view(text).substr(0, n));
    for (std::size_t cut = 0; cut <= n; cut += 7) {
      Sha256 s;
      s.update(std::string_view(text).substr(0, cut));
      s.update(std::string_view(text).substr(cut, n - cut));
      EXPECT_EQ(s.hex(), whole) << "length " << n << ", cut at " << cut;
    }
  }
}

TEST(Sha256, FilesAsTheirBytes) {
  const std::string path = (std::filesystem::temp_directory_path() / ("psd_sha_" + std::to_string(::getpid()))).string();
  std::string bytes(200000, '\0');
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>(i * 131 % 251);
  std::ofstream(path, std::ios::binary) << bytes;
  EXPECT_EQ(sha256_file(path), sha256_hex(bytes));
  std::filesystem::remove(path);
  EXPECT_THROW(sha256_file(path), InputError);
}

TEST(Version, TheBuildHasAFingerprint) {
  EXPECT_STREQ(version(), "0.1.0");
  const std::string f = build_fingerprint();
  EXPECT_EQ(f.size(), 64u);
  EXPECT_EQ(f.find_first_not_of("0123456789abcdef"), std::string::npos) << f;
  EXPECT_GT(build_fingerprint_files(), 100);  // src/, include/ and cmake/
}

}  // namespace psd

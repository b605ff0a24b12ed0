#pragma once
// SHA-256 (FIPS 180-4) of bytes and of files: the digests that config.json
// records for every data file a run reads, and that the experiments' unit
// cache keys on.
#include <cstdint>
#include <string>
#include <string_view>

namespace psd {

// Incremental SHA-256: update() any number of times, then hex() once.
// O(bytes) time, O(1) memory.
class Sha256 {
 public:
  Sha256();
  void update(std::string_view bytes);
  // the digest as 64 lowercase hex digits; the object is finished after it
  std::string hex();

 private:
  void block(const unsigned char* p);
  std::uint32_t h_[8];
  unsigned char buffer_[64];
  std::size_t buffered_ = 0;
  std::uint64_t length_ = 0;  // bytes hashed so far
  bool finished_ = false;
};

// The SHA-256 of `bytes` as 64 lowercase hex digits.
std::string sha256_hex(std::string_view bytes);

// The SHA-256 of the file at `path`, read in blocks; InputError
// "PATH:0:0: cannot read file" when it cannot be opened.
std::string sha256_file(const std::string& path);

}  // namespace psd

#include "unit_cache.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <filesystem>

#include "psd/core/file.hpp"

namespace psd::experiments {

std::string hash_hex(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return fmt::format("{:016x}", h);
}

std::string cached_unit(const std::string& dir, const std::string& key_text, const std::function<std::string()>& compute) {
  if (dir.empty()) return compute();
  const std::string path = dir + "/" + hash_hex(key_text) + ".unit";
  // layout: the key's length in decimal, a newline, the key, then the unit's bytes
  const std::string header = fmt::format("{}\n{}", key_text.size(), key_text);
  if (std::filesystem::exists(path)) {
    const std::string stored = read_file(path);
    if (stored.compare(0, header.size(), header) == 0) return stored.substr(header.size());
  }
  std::string bytes = compute();
  std::filesystem::create_directories(dir);
  write_file_atomic(path, header + bytes);
  return bytes;
}

}  // namespace psd::experiments

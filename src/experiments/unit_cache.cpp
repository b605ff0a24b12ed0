#include "unit_cache.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "psd/core/file.hpp"
#include "psd/core/sha256.hpp"

namespace psd::experiments {

namespace {

// layout: the key's length in decimal, a newline, the key, the fingerprint's
// length, a newline, the fingerprint, then the unit's bytes
std::string key_header(const std::string& key_text) { return fmt::format("{}\n{}", key_text.size(), key_text); }
std::string fingerprint_header(const std::string& fingerprint) { return fmt::format("{}\n{}", fingerprint.size(), fingerprint); }

// The fingerprint and bytes of a stored unit after its key header; false when the layout is broken.
bool split_stored(const std::string& stored, std::size_t at, std::string& fingerprint, std::size_t& bytes_at) {
  const std::size_t newline = stored.find('\n', at);
  if (newline == std::string::npos || newline == at || newline - at > 6) return false;
  const std::string length = stored.substr(at, newline - at);
  if (length.find_first_not_of("0123456789") != std::string::npos) return false;
  const std::size_t n = std::stoul(length);
  if (newline + 1 + n > stored.size()) return false;
  fingerprint = stored.substr(newline + 1, n);
  bytes_at = newline + 1 + n;
  return true;
}

}  // namespace

std::string cached_unit(const UnitCache& cache, const std::string& key_text, const std::function<std::string()>& compute,
                        UnitCacheCounts* counts) {
  const auto computed = [&] {
    std::string bytes = compute();
    if (counts) ++counts->computed;
    return bytes;
  };
  if (cache.dir.empty()) return computed();
  const std::string path = cache.dir + "/" + sha256_hex(key_text) + ".unit";
  const std::string header = key_header(key_text);
  if (std::filesystem::exists(path)) {
    const std::string stored = read_file(path);
    std::string fingerprint;
    std::size_t bytes_at = 0;
    if (stored.compare(0, header.size(), header) == 0 && split_stored(stored, header.size(), fingerprint, bytes_at)) {
      if (fingerprint == cache.fingerprint) {
        if (counts) ++counts->reused;
        return stored.substr(bytes_at);
      }
      if (cache.reuse_other_builds) {
        if (counts) ++counts->reused_other_build;
        return stored.substr(bytes_at);
      }
    }
  }
  std::string bytes = computed();
  std::filesystem::create_directories(cache.dir);
  write_file_atomic(path, header + fingerprint_header(cache.fingerprint) + bytes);
  return bytes;
}

}  // namespace psd::experiments

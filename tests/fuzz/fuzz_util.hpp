#pragma once
// Shared pieces of psd's libFuzzer targets: the exceptions that count as a
// clean refusal of bad input, and a scratch file for readers that take paths.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "psd/core/error.hpp"

namespace psd::fuzz {

// Runs f; InputError and InvalidArgument are the refusals a reader may give.
// Anything else escapes, and libFuzzer reports it as a finding.
template <class F>
void refusal_allowed(const F& f) {
  try {
    f();
  } catch (const InputError&) {
  } catch (const InvalidArgument&) {
  }
}

// A per-process folder in /dev/shm (or the temporary folder) for the files
// that readers given a path need; `name` is the file's name in it.
inline std::string scratch_path(const std::string& name) {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path base = std::filesystem::exists("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path();
    std::filesystem::path d = base / ("psd_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return (dir / name).string();
}

inline std::string write_scratch(const std::string& name, const std::string& bytes) {
  const std::string path = scratch_path(name);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  return path;
}

// The bytes split at their first NUL (or in the middle when there is none).
inline std::pair<std::string, std::string> split_at_nul(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const std::size_t cut = bytes.find('\0');
  if (cut == std::string::npos) return {bytes.substr(0, size / 2), bytes.substr(size / 2)};
  return {bytes.substr(0, cut), bytes.substr(cut + 1)};
}

}  // namespace psd::fuzz

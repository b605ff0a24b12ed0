#pragma once
// What a result records of the code that made it (config.json, the unit
// cache's keys).

namespace psd {

// psd's version, "0.1.0".
const char* version();

// A SHA-256 (64 hex digits) over the library's sources (src/, include/ and
// the CMake files), the compiler, the build type and the flags, computed at
// build time (cmake/fingerprint.cmake): any edit of the code or the build
// gives another fingerprint. Equal fingerprints: the same code built the
// same way.
const char* build_fingerprint();

// How many files the fingerprint covers.
int build_fingerprint_files();

}  // namespace psd

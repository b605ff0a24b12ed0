#pragma once
// Internal: finished work units kept on disk under a key, so that a rerun or
// another reading of psd study reads them instead of training again.
#include <atomic>
#include <functional>
#include <string>

namespace psd::experiments {

// Where units are kept and which build's units may be read.
struct UnitCache {
  std::string dir;          // the folder of <sha256 of the key>.unit files; empty: no cache, every unit computed
  std::string fingerprint;  // of the code that computes the units (psd::build_fingerprint())
  // read units that a build with another fingerprint computed (an explicit
  // choice, counted and recorded); otherwise such a unit is computed again
  bool reuse_other_builds = false;
};

// What the cache did during a run.
struct UnitCacheCounts {
  std::atomic<int> computed{0};            // computed (and stored when there is a folder)
  std::atomic<int> reused{0};              // read, computed by this build
  std::atomic<int> reused_other_build{0};  // read, computed by another build (reuse_other_builds)
};

// The unit's bytes from dir/<sha256(key_text)>.unit when that file holds the
// same key and either this build's fingerprint or (reuse_other_builds) any;
// otherwise compute(), stored there (temp + rename) with this build's
// fingerprint, and returned. The file holds the key's text and the
// fingerprint before the bytes. counts, when given, counts what happened.
std::string cached_unit(const UnitCache& cache, const std::string& key_text, const std::function<std::string()>& compute,
                        UnitCacheCounts* counts = nullptr);

}  // namespace psd::experiments

#pragma once
// Internal: finished work units kept on disk under a key, so that a rerun or
// another reading of psd study reads them instead of training again.
#include <functional>
#include <string>

namespace psd::experiments {

// The unit's bytes from dir/<key>.unit when that file exists; otherwise
// compute(), stored there (temp + rename) and returned. dir empty: compute()
// alone. The file holds the key's text before the bytes, and a file whose
// key text differs (a hash collision) is recomputed and replaced.
std::string cached_unit(const std::string& dir, const std::string& key_text, const std::function<std::string()>& compute);

// 64-bit FNV-1a of `bytes` as 16 hex digits.
std::string hash_hex(const std::string& bytes);

}  // namespace psd::experiments

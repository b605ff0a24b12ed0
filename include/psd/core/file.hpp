#pragma once
// Whole-file writes that readers never see half done, and whole-file reads.
#include <string>

namespace psd {

// Writes content to path.tmp.<pid> and renames it onto path, so readers never
// see a half-written file. Throws InputError naming the path on failure.
void write_file_atomic(const std::string& path, const std::string& content);

// `text` (a label, a mode name) made safe as part of a file name: every
// character outside [A-Za-z0-9_-] becomes '_' (so no '/', no "..", no
// hidden file); an empty text becomes "_".
std::string safe_file_stem(const std::string& text);

// The whole content of a file; InputError "PATH:0:0: cannot read file" when it
// cannot be opened.
std::string read_file(const std::string& path);

}  // namespace psd
